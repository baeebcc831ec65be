// libFuzzer target: any bytes as a scene file's text through parse_scene_file, over a grid base
// or a mesh base (by the input's size). Beyond the sanitizers it checks what the parser
// promises: every message is one printable line of bounded length; an accepted scene passes
// validate_scene and holds only finite numbers; the keys it reports are scene-file keys, each
// once; and the file drape writes for it reads back to the same scene, bit for bit.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "drape/scene_file.h"
#include "fuzz_checks.h"

namespace {

using drape::SceneDesc;

constexpr const char* kTarget = "fuzz_scene";

void require(bool ok, const char* what, const std::string& detail) {
    drape::fuzz::require(ok, kTarget, what, detail);
}

void check_message(const std::string& m) { drape::fuzz::check_message(kTarget, m); }

void check_finite(const SceneDesc& s) {
    const drape::SimParams& p = s.params;
    const float values[] = {s.grid.spacing,     s.grid.height,      s.mesh_width,       p.gravity.x,
                            p.gravity.y,        p.gravity.z,        p.frame_dt,         p.compliance[0],
                            p.compliance[1],    p.compliance[2],    p.jacobi_scale,     p.sphere_center.x,
                            p.sphere_center.y,  p.sphere_center.z,  p.sphere_radius,    p.thickness,
                            p.friction,         s.solve.hybrid_fraction};
    for (float v : values) require(std::isfinite(v), "accepted a non-finite number", drape::write_scene_file(s));
    require(std::isfinite(p.sdt()) && p.sdt() > 0.0f, "accepted a substep that is not a positive number",
            drape::write_scene_file(s));
}

void check_keys(const std::vector<std::string>& keys) {
    const std::vector<std::string> all = drape::scene_file_keys();
    for (size_t i = 0; i < keys.size(); ++i) {
        require(std::find(all.begin(), all.end(), keys[i]) != all.end(), "reported a key that is not one", keys[i]);
        require(std::find(keys.begin() + i + 1, keys.end(), keys[i]) == keys.end(), "reported a key twice", keys[i]);
    }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    const std::string text(reinterpret_cast<const char*>(data), size);
    SceneDesc base;
    if (size % 2) base.mesh_path = "cloth.obj";  // a grid key replaces a base's mesh
    std::vector<std::string> keys;
    drape::Result<SceneDesc> scene = drape::parse_scene_file(text, base, &keys);
    if (!scene) {
        check_message(scene.error());
        return 0;
    }
    const SceneDesc& s = scene.value();
    require(drape::validate_scene(s).empty(), "accepted an invalid scene", drape::validate_scene(s));
    check_finite(s);
    check_keys(keys);

    // What drape writes reads back as the same scene (the written text is its full description:
    // every key of its cloth, floats in their shortest exact form).
    const std::string written = drape::write_scene_file(s);
    drape::Result<SceneDesc> back = drape::parse_scene_file(written, base);
    require(back.ok(), "the written scene does not read back", back.ok() ? written : back.error());
    require(drape::write_scene_file(back.value()) == written, "the written scene reads back differently", written);
    return 0;
}
