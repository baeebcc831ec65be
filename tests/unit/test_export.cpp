// Frame export read back with a real reader: the OBJ sequence through tinyobjloader (the USD
// stage is read by Pixar's library in tests/cli/check_export.py).
#include <gtest/gtest.h>

#include <tiny_obj_loader.h>

#include <filesystem>
#include <cstring>
#include <fstream>

#include "drape/collider_io.h"
#include "drape/collider_surface.h"
#include "drape/export.h"
#include "drape/mesh.h"
#include "test_helpers.h"

namespace drape {
namespace {

namespace fs = std::filesystem;

fs::path fresh_dir(const std::string& name) {
    const fs::path d = fs::temp_directory_path() / ("drape_export_" + name + "_" + std::to_string(::getpid()));
    fs::remove_all(d);
    return d;
}

struct ObjRead {
    std::vector<Vec3> v, vn;
    std::vector<std::array<int, 3>> faces;  // vertex indices (normal indices checked equal)
};

ObjRead read_obj_file(const fs::path& path) {
    tinyobj::attrib_t attrib;
    std::vector<tinyobj::shape_t> shapes;
    std::vector<tinyobj::material_t> materials;
    std::string warn, err;
    std::ifstream in(path);
    const bool ok = tinyobj::LoadObj(&attrib, &shapes, &materials, &warn, &err, &in, nullptr, false);
    EXPECT_TRUE(ok) << path << ": " << err;
    EXPECT_EQ(warn, "") << path;
    ObjRead r;
    for (size_t i = 0; i + 2 < attrib.vertices.size(); i += 3)
        r.v.push_back(Vec3{attrib.vertices[i], attrib.vertices[i + 1], attrib.vertices[i + 2]});
    for (size_t i = 0; i + 2 < attrib.normals.size(); i += 3)
        r.vn.push_back(Vec3{attrib.normals[i], attrib.normals[i + 1], attrib.normals[i + 2]});
    for (const tinyobj::shape_t& s : shapes) {
        EXPECT_EQ(s.name, "cloth");
        size_t at = 0;
        for (unsigned char n : s.mesh.num_face_vertices) {
            EXPECT_EQ(n, 3);
            std::array<int, 3> f{};
            for (int k = 0; k < 3; ++k) {
                const tinyobj::index_t& ix = s.mesh.indices[at + k];
                EXPECT_EQ(ix.normal_index, ix.vertex_index);
                f[k] = ix.vertex_index;
            }
            at += n;
            r.faces.push_back(f);
        }
    }
    return r;
}

// tinyobjloader parses floats with its own routine, which is not always correctly rounded:
// equal up to one float step.
void expect_close(const std::vector<Vec3>& got, const std::vector<Vec3>& want, const char* what) {
    ASSERT_EQ(got.size(), want.size()) << what;
    double worst = 0.0;
    for (size_t i = 0; i < got.size(); ++i) {
        const float g[3] = {got[i].x, got[i].y, got[i].z}, w[3] = {want[i].x, want[i].y, want[i].z};
        for (int k = 0; k < 3; ++k) {
            const double ulp = std::nextafter(std::fabs(w[k]), INFINITY) - std::fabs(w[k]);
            worst = std::max(worst, std::fabs(static_cast<double>(g[k]) - w[k]) / ulp);
        }
    }
    EXPECT_LE(worst, 1.0) << what << ": off by up to " << worst << " float steps";
}

void check_sequence(ClothModel model, SolveMode mode, const std::string& name) {
    const fs::path dir = fresh_dir(name);
    ExportSpec spec;
    spec.obj_dir = (dir / "seq").string();
    spec.every = 3;
    auto sim = test::sim(model, "serial", mode);
    auto e = FrameExporter::open(spec, sim->model(), sim->params());
    ASSERT_TRUE(e.ok()) << e.error();
    std::vector<std::vector<Vec3>> states;
    for (int f = 1; f <= 10; ++f) {
        ASSERT_TRUE(sim->step(1).ok());
        if (e.value()->wants(sim->frame())) {
            ASSERT_TRUE(e.value()->write(sim->frame(), sim->positions()).ok());
            states.push_back(sim->positions());
        }
    }
    ASSERT_TRUE(e.value()->finish().ok());
    EXPECT_EQ(e.value()->frames_written(), 3);  // frames 3, 6, 9
    std::vector<std::string> files;
    for (const auto& entry : fs::directory_iterator(spec.obj_dir)) files.push_back(entry.path().filename().string());
    std::sort(files.begin(), files.end());
    // The sphere and the ground of the default parameters in one more file (ExportsCarryEveryCollider).
    ASSERT_EQ(files, (std::vector<std::string>{"cloth_0003.obj", "cloth_0006.obj", "cloth_0009.obj", kObjSolidsFile}));
    files.pop_back();
    for (size_t i = 0; i < files.size(); ++i) {
        const ObjRead r = read_obj_file(fs::path(spec.obj_dir) / files[i]);
        expect_close(r.v, states[i], "positions");
        expect_close(r.vn, cloth_normals(sim->model(), states[i]), "normals");
        ASSERT_EQ(r.faces.size(), sim->model().triangles.size());
        for (size_t t = 0; t < r.faces.size(); ++t)
            for (int k = 0; k < 3; ++k) ASSERT_EQ(r.faces[t][k], sim->model().triangles[t].v[k]);
    }
    // The normals are the solver's own, bit for bit.
    std::vector<Vec3> solver_n;
    sim->solver().get_normals(solver_n);
    const std::vector<Vec3> ours = cloth_normals(sim->model(), sim->positions());
    ASSERT_EQ(solver_n.size(), ours.size());
    EXPECT_EQ(std::memcmp(solver_n.data(), ours.data(), ours.size() * sizeof(Vec3)), 0);
    fs::remove_all(dir);
}

TEST(Export, GridObjSequenceReadsBack) { check_sequence(test::grid(12, 8), SolveMode::Hybrid, "grid"); }

TEST(Export, MeshObjSequenceReadsBack) {
    MeshOptions mo;
    mo.width = 2.0f;
    auto m = load_obj_cloth(std::string(DRAPE_ASSETS_DIR) + "/meshes/square_jitter.obj", mo);
    ASSERT_TRUE(m.ok()) << m.error();
    check_sequence(m.take(), SolveMode::Coloring, "mesh");
}

// The solids file read back by tinyobjloader: one object per solid, by name, with the positions,
// normals and triangles of scene_surfaces, every point of a shape on the collider's surface.
TEST(Export, ObjExportCarriesEveryCollider) {
    const fs::path dir = fresh_dir("solids");
    auto table = load_obj_collider(std::string(DRAPE_ASSETS_DIR) + "/colliders/table.obj");
    ASSERT_TRUE(table.ok()) << table.error();
    SimParams p;
    p.colliders = {sphere_collider(Vec3{1.0f, 0.3f, 0.1f}, 0.3f),
                   box_collider(Vec3{-0.5f, 0.2f, 0.4f}, Vec3{0.3f, 0.2f, 0.1f}, Vec3{10.0f, 30.0f, 12.5f}),
                   capsule_collider(Vec3{-1.0f, 0.2f, 0.0f}, Vec3{1.0f, 0.5f, 0.1f}, 0.07f),
                   mesh_collider(std::make_shared<const ColliderMesh>(table.take()), Vec3{0.2f, 0.0f, -0.3f},
                                 Vec3{0.0f, 45.0f, 0.0f})};
    const ClothModel cloth = test::grid(6, 6);
    ExportSpec spec;
    spec.obj_dir = (dir / "seq").string();
    auto e = FrameExporter::open(spec, cloth, p);
    ASSERT_TRUE(e.ok()) << e.error();
    ASSERT_TRUE(e.value()->finish().ok());

    tinyobj::attrib_t attrib;
    std::vector<tinyobj::shape_t> shapes;
    std::vector<tinyobj::material_t> materials;
    std::string warn, err;
    std::ifstream in(fs::path(spec.obj_dir) / kObjSolidsFile);
    ASSERT_TRUE(tinyobj::LoadObj(&attrib, &shapes, &materials, &warn, &err, &in, nullptr, false)) << err;
    const std::vector<SurfaceMesh> want = scene_surfaces(cloth, p);
    ASSERT_EQ(want.size(), 6u);
    ASSERT_EQ(shapes.size(), want.size());
    const std::vector<std::string> names = {"Sphere", "Ground", "Sphere_1", "Box_2", "Capsule_3", "Mesh_4"};
    for (size_t k = 0; k < shapes.size(); ++k) {
        EXPECT_EQ(shapes[k].name, names[k]);
        ASSERT_EQ(shapes[k].mesh.num_face_vertices.size(), want[k].triangles.size()) << names[k];
        std::vector<Vec3> got, got_n;
        for (size_t t = 0; t < want[k].triangles.size(); ++t)
            for (int c = 0; c < 3; ++c) {
                const tinyobj::index_t ix = shapes[k].mesh.indices[3 * t + static_cast<size_t>(c)];
                got.push_back(Vec3{attrib.vertices[3 * ix.vertex_index], attrib.vertices[3 * ix.vertex_index + 1],
                                   attrib.vertices[3 * ix.vertex_index + 2]});
                got_n.push_back(Vec3{attrib.normals[3 * ix.normal_index], attrib.normals[3 * ix.normal_index + 1],
                                     attrib.normals[3 * ix.normal_index + 2]});
            }
        std::vector<Vec3> corners, normals;
        for (const Triangle& t : want[k].triangles)
            for (int c = 0; c < 3; ++c) {
                corners.push_back(want[k].positions[t.v[c]]);
                normals.push_back(want[k].normals[t.v[c]]);
            }
        expect_close(got, corners, names[k].c_str());
        expect_close(got_n, normals, names[k].c_str());
    }
    // Each analytic collider's points lie on its surface, as the solver measures it.
    for (size_t k = 0; k < 3; ++k)
        for (const Vec3& x : want[2 + k].positions)
            ASSERT_NEAR(collider_distance(p.colliders[k], x), 0.0f, 1e-5f) << names[2 + k];
    for (const Vec3& x : want[1].positions) EXPECT_EQ(x.y, 0.0f);
    fs::remove_all(dir);
}

TEST(Export, FrameNamesArePadded) {
    EXPECT_EQ(obj_frame_name(7), "cloth_0007.obj");
    EXPECT_EQ(obj_frame_name(1234), "cloth_1234.obj");
    EXPECT_EQ(obj_frame_name(123456), "cloth_123456.obj");
}

TEST(Export, FrameRates) {
    EXPECT_EQ(frames_per_second(1.0f / 60.0f), 60.0);
    EXPECT_EQ(frames_per_second(0.04f), 25.0);
    EXPECT_NEAR(frames_per_second(0.0123f), 1.0 / 0.0123f, 1e-9);
}

TEST(Export, BadTargetsAreRefusedBeforeAnythingIsWritten) {
    const fs::path dir = fresh_dir("bad");
    fs::create_directories(dir);
    std::ofstream(dir / "file") << "x";
    auto refused = [](const ExportSpec& s, const std::string& needle) {
        Status st = check_export(s);
        ASSERT_FALSE(st.ok()) << needle;
        EXPECT_NE(st.error.find(needle), std::string::npos) << st.error;
    };
    ExportSpec s;
    s.every = 0;
    s.obj_dir = (dir / "a").string();
    refused(s, "--every must be >= 1");
    s = ExportSpec();
    s.obj_dir = (dir / "file").string();
    refused(s, "exists and is not a folder");
    s.obj_dir = (dir / "file" / "below").string();
    refused(s, "is not a folder");
    s = ExportSpec();
    s.usd_path = (dir / "x.usd").string();
    refused(s, "name it .usda");
    s.usd_path = (dir / "file" / "x.usda").string();
    refused(s, "is not a folder");
    s.usd_path = (dir / "file" / "deeper" / "x.usda").string();
    refused(s, "is not a folder");
    // Nothing was made by the checks.
    std::vector<std::string> left;
    for (const auto& entry : fs::directory_iterator(dir)) left.push_back(entry.path().filename().string());
    EXPECT_EQ(left, std::vector<std::string>{"file"});
    fs::remove_all(dir);
}

TEST(Export, AnUnfinishedStageLeavesNothing) {
    const fs::path dir = fresh_dir("unfinished");
    fs::create_directories(dir);
    ExportSpec spec;
    spec.usd_path = (dir / "c.usda").string();
    auto sim = test::sim(test::grid(4, 4), "serial", SolveMode::Jacobi);
    {
        auto e = FrameExporter::open(spec, sim->model(), sim->params());
        ASSERT_TRUE(e.ok()) << e.error();
        ASSERT_TRUE(sim->step(1).ok());
        ASSERT_TRUE(e.value()->write(1, sim->positions()).ok());
    }  // destroyed without finish(): an error path
    EXPECT_TRUE(fs::is_empty(dir));
    fs::remove_all(dir);
}

}  // namespace
}  // namespace drape
