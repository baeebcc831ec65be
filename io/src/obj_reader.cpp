// Reading OBJ files: the file is read with limits, its text checked and cleaned (obj_text.cpp),
// and tinyobjloader parses what is left.
#include <algorithm>
#include <cctype>
#include <cmath>
#include <filesystem>
#include <sstream>
#include <streambuf>
#include <string>
#include <system_error>

#include <tiny_obj_loader.h>

#include "drape/mesh.h"
#include "drape/printable.h"
#include "obj_text.h"
#include "read_file.h"

namespace drape {
namespace {

namespace fs = std::filesystem;

// An input stream over a string without copying it (tinyobjloader reads an std::istream).
class ViewBuffer : public std::streambuf {
public:
    explicit ViewBuffer(const std::string& s) {
        char* p = const_cast<char*>(s.data());  // only read: no put area is set
        setg(p, p, p + s.size());
    }
};

// tinyobjloader's warnings come as newline-separated text: passed on, made printable.
void forward_warnings(const std::string& warn, const std::string& name, std::vector<std::string>* out) {
    if (!out) return;
    std::istringstream lines(warn);
    std::string line;
    while (std::getline(lines, line))
        if (line.find_first_not_of(" .") != std::string::npos) out->push_back(name + ": " + printable(line, 200));
}

// The polygon soup of tinyobjloader's result, every index checked once more.
Result<PolygonMesh> to_polygons(const tinyobj::attrib_t& attrib, const std::vector<tinyobj::shape_t>& shapes,
                                const ObjText& clean, const std::string& name) {
    using R = Result<PolygonMesh>;
    PolygonMesh mesh;
    const size_t nv = attrib.vertices.size() / 3;
    if (static_cast<long long>(nv) != clean.vertices)
        return R::failure(name + ": read " + std::to_string(nv) + " vertices but found " +
                          std::to_string(clean.vertices) + " vertex lines");
    mesh.vertices.resize(nv);
    for (size_t i = 0; i < nv; ++i)
        mesh.vertices[i] = Vec3{attrib.vertices[3 * i], attrib.vertices[3 * i + 1], attrib.vertices[3 * i + 2]};
    long long face_no = 0;
    for (const tinyobj::shape_t& shape : shapes) {
        size_t offset = 0;
        for (const unsigned char count : shape.mesh.num_face_vertices) {
            ++face_no;
            std::vector<int> face(count);
            for (size_t k = 0; k < count; ++k) {
                const int idx = shape.mesh.indices[offset + k].vertex_index;
                if (idx < 0 || static_cast<size_t>(idx) >= nv)
                    return R::failure(name + ": face " + std::to_string(face_no) + " of the cleaned text uses vertex " +
                                      std::to_string(static_cast<long long>(idx) + 1) + ", but there are " +
                                      std::to_string(nv) + " vertices");
                face[k] = idx;
            }
            offset += count;
            mesh.faces.push_back(std::move(face));
        }
    }
    if (static_cast<long long>(mesh.faces.size()) != clean.faces)
        return R::failure(name + ": read " + std::to_string(mesh.faces.size()) + " faces but found " +
                          std::to_string(clean.faces) + " face lines");
    return mesh;
}

}  // namespace

Result<PolygonMesh> parse_obj(std::string_view raw, const std::string& name, std::vector<std::string>* warnings) {
    using R = Result<PolygonMesh>;
    ObjText clean;
    const std::string bad = clean_obj_text(raw, &clean);
    if (!bad.empty()) return R::failure(name + ": " + bad);
    if (!clean.has_content) return R::failure(name + ": file is empty");
    if (clean.short_faces > 0 && warnings)
        warnings->push_back(name + ": " + std::to_string(clean.short_faces) +
                            (clean.short_faces == 1 ? " face" : " faces") +
                            " with fewer than 3 corners skipped (the first on line " +
                            std::to_string(clean.first_short_line) + ")");
    if (clean.faces == 0) return R::failure(name + ": no triangles or polygons (no 'f' lines with 3+ vertices)");

    tinyobj::attrib_t attrib;
    std::vector<tinyobj::shape_t> shapes;
    std::vector<tinyobj::material_t> materials;
    std::string warn, err;
    ViewBuffer buffer(clean.text);
    std::istream stream(&buffer);
    // No material reader: a cloth needs no .mtl; polygons are kept so we triangulate them.
    const bool ok = tinyobj::LoadObj(&attrib, &shapes, &materials, &warn, &err, &stream, nullptr,
                                     /*triangulate=*/false);
    if (!ok) {
        const std::string first = err.substr(0, err.find('\n'));
        return R::failure(name + ": " + (first.empty() ? std::string("not a valid OBJ file") : printable(first, 200)));
    }
    forward_warnings(warn, name, warnings);
    return to_polygons(attrib, shapes, clean, name);
}

Result<PolygonMesh> read_obj(const std::string& path, std::vector<std::string>* warnings, long long max_bytes) {
    const std::string name = printable(path, 200);
    std::string raw;
    const std::string why = read_regular_file(path, max_bytes, &raw);
    if (!why.empty()) return Result<PolygonMesh>::failure(name + ": " + why);
    return parse_obj(raw, name, warnings);
}

Result<ClothModel> load_obj_cloth(const std::string& path, const MeshOptions& options,
                                  std::vector<std::string>* warnings) {
    const long long max_bytes =
        std::min(options.max_particles, kMaxParticles * 1024) * kObjBytesPerParticle;  // no overflow
    Result<PolygonMesh> mesh = read_obj(path, warnings, max_bytes);
    if (!mesh) return Result<ClothModel>::failure(mesh.error());
    std::vector<std::string> local;
    Result<ClothModel> model = build_mesh_cloth(mesh.value(), options, &local);
    const std::string name = printable(path, 200);
    for (const std::string& w : local)
        if (warnings) warnings->push_back(name + ": " + w);
    if (!model) return Result<ClothModel>::failure(name + ": " + model.error());
    model.value().name = fs::path(path).filename().string();
    return model;
}

std::vector<std::string> list_mesh_files(const std::string& dir) {
    std::vector<std::string> files;
    std::error_code ec;
    fs::directory_iterator it(dir, ec);
    if (ec) return files;
    for (const fs::directory_entry& e : it) {
        std::string ext = e.path().extension().string();
        std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
        if (ext == ".obj" && e.is_regular_file(ec)) files.push_back(e.path().string());
    }
    std::sort(files.begin(), files.end());
    return files;
}

}  // namespace drape
