// libFuzzer target: any bytes as an OBJ file, through the whole mesh path (parse, weld,
// triangulate, orient, constrain, color, plan). Beyond the sanitizers it checks what the
// loader promises: every message is one printable line of bounded length, and every accepted
// mesh is a valid model whose plans partition its constraints.
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <string_view>
#include <vector>

#include "drape/coloring.h"
#include "drape/mesh.h"
#include "drape/plan.h"

namespace {

void require(bool ok, const char* what, const std::string& detail) {
    if (ok) return;
    std::fprintf(stderr, "fuzz_obj: %s: %.300s\n", what, detail.c_str());
    std::abort();
}

// One line, no control byte, short: what a terminal may be shown.
void check_message(const std::string& m) {
    require(!m.empty() && m.size() < 400, "message empty or too long", m);
    for (unsigned char c : m) require(c >= 0x20 && c != 0x7F, "control byte in a message", m);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    using namespace drape;
    const std::string_view text(reinterpret_cast<const char*>(data), size);
    std::vector<std::string> warnings;
    Result<PolygonMesh> mesh = parse_obj(text, "fuzz.obj", &warnings);
    if (!mesh.ok()) check_message(mesh.error());
    if (mesh.ok()) {
        MeshOptions options;
        options.pins = size % 2 ? Pins::TopCorners : Pins::None;
        Result<ClothModel> model = build_mesh_cloth(mesh.value(), options, &warnings);
        if (!model.ok()) check_message(model.error());
        if (model.ok()) {
            const ClothModel& m = model.value();
            require(validate_model(m).empty(), "accepted an invalid model", validate_model(m));
            const Coloring coloring = color_constraints(m);
            for (SolveMode mode : solve_modes()) {
                const PassPlan plan = make_plan(m, coloring, mode, 0.01f);
                size_t covered = 0;
                for (const Pass& p : plan.passes) covered += static_cast<size_t>(p.end - p.begin);
                require(covered == m.constraints.size(), "a plan does not cover every constraint", to_string(mode));
            }
        }
    }
    for (const std::string& w : warnings) check_message(w);
    return 0;
}
