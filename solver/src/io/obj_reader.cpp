// Reading OBJ files: tinyobjloader parses; this file adds the checks it leaves out.
#include <algorithm>
#include <cctype>
#include <cfloat>
#include <charconv>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <system_error>

#include <tiny_obj_loader.h>

#include "drape/mesh.h"

namespace drape {
namespace {

namespace fs = std::filesystem;

// Largest polygon tinyobjloader reads intact (its per-face corner count is an unsigned char).
constexpr int kMaxFaceCorners = 255;

bool is_space(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\v' || c == '\f'; }

// Parses one token as a finite float (locale-independent). The loader itself would turn
// "nan", "inf", "1e999" or junk into 0 or inf without telling anyone.
bool finite_float_token(const char* begin, const char* end) {
    if (begin < end && *begin == '+') ++begin;  // from_chars rejects a leading '+'
    double value = 0.0;
    auto [ptr, ec] = std::from_chars(begin, end, value);
    if (ec != std::errc() || ptr != end) return false;
    return std::isfinite(value) && std::fabs(value) <= static_cast<double>(FLT_MAX);
}

// Scans the raw text: every "v" line must hold at least three finite numbers, and no "f" line
// more corners than the loader keeps. Returns "" or the message naming the first bad line. Also reports whether the text holds anything but blanks
// and comments, and how many vertex lines it has.
std::string scan_vertices(const std::string& text, bool* has_content, long long* vertex_lines) {
    *has_content = false;
    *vertex_lines = 0;
    long long line_no = 0;
    size_t pos = 0;
    while (pos < text.size()) {
        size_t eol = text.find('\n', pos);
        if (eol == std::string::npos) eol = text.size();
        ++line_no;
        const char* p = text.data() + pos;
        const char* end = text.data() + eol;
        pos = eol + 1;
        while (p < end && is_space(*p)) ++p;
        if (p == end || *p == '#') continue;
        *has_content = true;
        if (end - p >= 2 && p[0] == 'f' && is_space(p[1])) {
            // tinyobjloader stores a face's corner count in one byte: a larger polygon would
            // silently lose corners.
            int corners = 0;
            for (const char* q = p + 1; q < end && *q != '#';) {
                while (q < end && is_space(*q)) ++q;
                if (q == end || *q == '#') break;
                ++corners;
                while (q < end && !is_space(*q) && *q != '#') ++q;
            }
            if (corners > kMaxFaceCorners)
                return "line " + std::to_string(line_no) + ": a face with " + std::to_string(corners) +
                       " corners (at most " + std::to_string(kMaxFaceCorners) + ")";
            continue;
        }
        if (!(end - p >= 2 && p[0] == 'v' && is_space(p[1]))) continue;
        ++*vertex_lines;
        p += 2;
        for (int k = 0; k < 3; ++k) {
            while (p < end && is_space(*p)) ++p;
            const char* tok = p;
            while (p < end && !is_space(*p) && *p != '#') ++p;
            if (tok == p)
                return "line " + std::to_string(line_no) + ": a vertex needs three coordinates";
            if (!finite_float_token(tok, p))
                return "line " + std::to_string(line_no) + ": coordinate '" + std::string(tok, p) +
                       "' is not a finite number";
        }
    }
    return "";
}

// tinyobjloader's warnings come as newline-separated text; index problems are errors here and
// are reported by our own check, so only the rest is passed on.
void forward_warnings(const std::string& warn, const std::string& path, std::vector<std::string>* out) {
    if (!out) return;
    std::istringstream lines(warn);
    std::string line;
    while (std::getline(lines, line)) {
        if (line.empty() || line.find("Vertex indices out of bounds") != std::string::npos) continue;
        out->push_back(path + ": " + line);
    }
}

}  // namespace

Result<PolygonMesh> read_obj(const std::string& path, std::vector<std::string>* warnings) {
    using R = Result<PolygonMesh>;
    std::error_code ec;
    const fs::file_status st = fs::status(path, ec);
    if (ec || !fs::exists(st)) return R::failure(path + ": no such file");
    if (fs::is_directory(st)) return R::failure(path + ": is a directory, not an OBJ file");

    std::ifstream in(path, std::ios::binary);
    if (!in) return R::failure(path + ": cannot be opened for reading");
    std::ostringstream buffer;
    buffer << in.rdbuf();
    if (in.bad()) return R::failure(path + ": read error");
    const std::string text = buffer.str();

    bool has_content = false;
    long long vertex_lines = 0;
    const std::string bad = scan_vertices(text, &has_content, &vertex_lines);
    if (!has_content) return R::failure(path + ": file is empty");
    if (!bad.empty()) return R::failure(path + ": " + bad);

    tinyobj::attrib_t attrib;
    std::vector<tinyobj::shape_t> shapes;
    std::vector<tinyobj::material_t> materials;
    std::string warn, err;
    std::istringstream stream(text);
    // No material reader: a cloth needs no .mtl; polygons are kept so we triangulate them.
    const bool ok = tinyobj::LoadObj(&attrib, &shapes, &materials, &warn, &err, &stream, nullptr,
                                     /*triangulate=*/false);
    if (!ok) {
        std::string first = err.substr(0, err.find('\n'));
        return R::failure(path + ": " + (first.empty() ? std::string("not a valid OBJ file") : first));
    }
    forward_warnings(warn, path, warnings);

    PolygonMesh mesh;
    const size_t nv = attrib.vertices.size() / 3;
    if (static_cast<long long>(nv) != vertex_lines)
        return R::failure(path + ": read " + std::to_string(nv) + " vertices but found " +
                          std::to_string(vertex_lines) + " vertex lines");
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
                    return R::failure(path + ": face " + std::to_string(face_no) + " uses vertex " +
                                      std::to_string(static_cast<long long>(idx) + 1) + ", but the file has " +
                                      std::to_string(nv) + " vertices");
                face[k] = idx;
            }
            offset += count;
            if (count >= 3) mesh.faces.push_back(std::move(face));
        }
    }
    if (mesh.faces.empty()) return R::failure(path + ": no triangles or polygons (no 'f' lines with 3+ vertices)");
    return mesh;
}

Result<ClothModel> load_obj_cloth(const std::string& path, const MeshOptions& options,
                                  std::vector<std::string>* warnings) {
    Result<PolygonMesh> mesh = read_obj(path, warnings);
    if (!mesh) return Result<ClothModel>::failure(mesh.error());
    std::vector<std::string> local;
    Result<ClothModel> model = build_mesh_cloth(mesh.value(), options, &local);
    for (const std::string& w : local)
        if (warnings) warnings->push_back(path + ": " + w);
    if (!model) return Result<ClothModel>::failure(path + ": " + model.error());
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
