#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstring>

#include "export_usd.h"
#include "float_text.h"

namespace drape {

namespace {

// Room left after "startTimeCode = " / "endTimeCode = " for the number patched in at finish().
constexpr int kTimeCodeWidth = 20;
// The renderer's cloth front colour (app/render/renderer.h).
constexpr const char* kClothColor = "(0.2, 0.45, 0.85)";

std::string points_text(const std::vector<Vec3>& v) {
    std::string out = "[";
    out.reserve(v.size() * 36 + 2);
    for (size_t i = 0; i < v.size(); ++i) {
        out += i ? ", (" : "(";
        append_vec3(out, v[i], ", ");
        out += ')';
    }
    return out + "]";
}

std::string header(const ClothModel& model, const SimParams& params) {
    const double fps = frames_per_second(params.frame_dt);
    char rate[64];
    std::snprintf(rate, sizeof rate, "%.17g", fps);
    std::string h = "#usda 1.0\n(\n    defaultPrim = \"World\"\n";
    h += "    doc = \"drape: " + model.name + ", " + std::to_string(params.substeps) + " substeps per frame\"\n";
    h += std::string("    framesPerSecond = ") + rate + "\n    metersPerUnit = 1\n";
    h += std::string("    timeCodesPerSecond = ") + rate + "\n    upAxis = \"Y\"\n";
    return h;
}

std::string topology(const ClothModel& model) {
    std::string t = "        int[] faceVertexCounts = [";
    for (size_t i = 0; i < model.triangles.size(); ++i) t += i ? ", 3" : "3";
    t += "]\n        int[] faceVertexIndices = [";
    for (size_t i = 0; i < model.triangles.size(); ++i)
        for (int k = 0; k < 3; ++k) t += (i || k ? ", " : "") + std::to_string(model.triangles[i].v[k]);
    return t + "]\n";
}

}  // namespace

FrameExporter::Usd::Usd(const std::string& path, const ClothModel& m, const SimParams& p)
    : file(path), model(m), params(p) {
    if (!file.ok()) return;
    normals = std::tmpfile();  // add_frame() and finish() fail without it
    file.write(header(model, params));
    const std::string blank(kTimeCodeWidth, ' ');
    file.write("    startTimeCode = ");
    start_at = std::ftell(file.stream());
    file.write(blank + "\n    endTimeCode = ");
    end_at = std::ftell(file.stream());
    file.write(blank + "\n)\n\n");
    file.write("def Xform \"World\"\n{\n    def Mesh \"Cloth\"\n    {\n        uniform bool doubleSided = 1\n");
    file.write(topology(model));
    file.write("        uniform token orientation = \"rightHanded\"\n");
    file.write("        color3f[] primvars:displayColor = [" + std::string(kClothColor) + "]\n");
    file.write("        uniform token subdivisionScheme = \"none\"\n");
    file.write("        point3f[] points.timeSamples = {\n");
}

FrameExporter::Usd::~Usd() {
    if (normals) std::fclose(normals);
}

Status FrameExporter::Usd::add_frame(long long frame, const std::vector<Vec3>& x, const std::vector<Vec3>& n) {
    if (!normals) return Status::failure("cannot write a temporary file for the USD normals");
    const std::string key = "            " + std::to_string(frame) + ": ";
    file.write(key + points_text(x) + ",\n");
    const std::string nt = key + points_text(n) + ",\n";
    if (std::fwrite(nt.data(), 1, nt.size(), normals) != nt.size())
        return Status::failure("cannot write a temporary file for the USD normals: " + std::string(std::strerror(errno)));
    Vec3 lo = x.empty() ? Vec3{} : x[0], hi = lo;
    for (const Vec3& p : x) {
        lo = Vec3{std::min(lo.x, p.x), std::min(lo.y, p.y), std::min(lo.z, p.z)};
        hi = Vec3{std::max(hi.x, p.x), std::max(hi.y, p.y), std::max(hi.z, p.z)};
    }
    extents += key + points_text({lo, hi}) + ",\n";
    return file.ok() ? Status::success() : Status::failure(file.error());
}

Status FrameExporter::Usd::finish(long long first, long long last) {
    if (!normals) return Status::failure("cannot write a temporary file for the USD normals");
    file.write("        }\n        normal3f[] normals (\n            interpolation = \"vertex\"\n        )\n");
    file.write("        normal3f[] normals.timeSamples = {\n");
    std::rewind(normals);
    char buf[1 << 16];
    for (size_t got; (got = std::fread(buf, 1, sizeof buf, normals)) > 0;) file.write(buf, got);
    file.write("        }\n        float3[] extent.timeSamples = {\n" + extents + "        }\n    }\n");
    file.write(usd_solids(model, params) + "}\n");
    if (file.ok()) {  // the time range, into the blanks left for it
        std::fseek(file.stream(), start_at, SEEK_SET);
        file.write(std::to_string(first));
        std::fseek(file.stream(), end_at, SEEK_SET);
        file.write(std::to_string(last));
    }
    return file.commit();
}

}  // namespace drape
