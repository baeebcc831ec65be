// Colliders: analytic distances, the mesh SDF against exact distances, bad input refused with
// clear messages (open and non-manifold meshes: test_collider_winding.cpp), and cloth draped
// over each kind with no particle ending inside.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "drape/collider_io.h"
#include "drape/collision.h"
#include "drape/metrics.h"
#include "drape/simulation.h"
#include "test_helpers.h"

namespace drape {
namespace {

const std::string kDir = DRAPE_COLLIDER_DIR;

// A unit cube [0, 1]^3 as six outward quads (OBJ-style 0-based indices).
std::vector<Vec3> cube_vertices() {
    return {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}, {0, 0, 1}, {1, 0, 1}, {1, 1, 1}, {0, 1, 1}};
}
std::vector<std::vector<int>> cube_faces() {
    return {{0, 3, 2, 1}, {4, 5, 6, 7}, {0, 1, 5, 4}, {2, 3, 7, 6}, {0, 4, 7, 3}, {1, 2, 6, 5}};
}

std::string write_temp(const std::string& name, const std::string& text) {
    const std::string path = (std::filesystem::temp_directory_path() / name).string();
    std::ofstream(path) << text;
    return path;
}

TEST(Colliders, AnalyticDistances) {
    const Collider s = sphere_collider(Vec3{0, 1, 0}, 0.5f);
    EXPECT_NEAR(collider_distance(s, Vec3{0, 2, 0}), 0.5f, 1e-6f);
    EXPECT_NEAR(collider_distance(s, Vec3{0, 1, 0}), -0.5f, 1e-6f);
    const Collider b = box_collider(Vec3{0, 0, 0}, Vec3{1, 0.5f, 0.25f});
    EXPECT_NEAR(collider_distance(b, Vec3{2, 0, 0}), 1.0f, 1e-6f);
    EXPECT_NEAR(collider_distance(b, Vec3{0, 0, 0}), -0.25f, 1e-6f);  // nearest face: z
    EXPECT_NEAR(collider_distance(b, Vec3{2, 1.5f, 0}), std::sqrt(2.0f), 1e-6f);  // off an edge
    // Turned 90 degrees about y, its long axis runs along z.
    const Collider r = box_collider(Vec3{0, 0, 0}, Vec3{1, 0.5f, 0.25f}, Vec3{0, 90, 0});
    EXPECT_NEAR(collider_distance(r, Vec3{0, 0, 2}), 1.0f, 1e-5f);
    EXPECT_NEAR(collider_distance(r, Vec3{2, 0, 0}), 1.75f, 1e-5f);
    const Collider c = capsule_collider(Vec3{0, 0, 0}, Vec3{0, 2, 0}, 0.25f);
    EXPECT_NEAR(collider_distance(c, Vec3{1, 1, 0}), 0.75f, 1e-6f);
    EXPECT_NEAR(collider_distance(c, Vec3{0, 3, 0}), 0.75f, 1e-6f);  // beyond an end: the cap
    EXPECT_NEAR(collider_distance(c, Vec3{0, 1, 0}), -0.25f, 1e-6f);
}

TEST(Colliders, MeshSdfMatchesTheExactDistance) {
    ColliderMeshOptions o;
    o.cell = 0.05f;
    auto m = build_collider_mesh(cube_vertices(), cube_faces(), o);
    ASSERT_TRUE(m.ok()) << m.error();
    const MeshDistance exact(m.value());
    EXPECT_TRUE(exact.inside(Vec3{0.5f, 0.5f, 0.5f}));
    EXPECT_FALSE(exact.inside(Vec3{1.5f, 0.5f, 0.5f}));
    EXPECT_NEAR(exact.signed_distance(Vec3{0.5f, 0.5f, 0.5f}), -0.5f, 1e-6f);
    EXPECT_NEAR(exact.signed_distance(Vec3{1.1f, 0.5f, 0.5f}), 0.1f, 1e-6f);
    const Collider c = mesh_collider(std::make_shared<const ColliderMesh>(m.take()), Vec3{0, 2, 0});
    // Away from edges the distance is linear, so the trilinear SDF is exact up to rounding.
    EXPECT_NEAR(collider_distance(c, Vec3{0.5f, 3.07f, 0.5f}), 0.07f, 1e-5f);
    EXPECT_NEAR(collider_distance(c, Vec3{0.5f, 2.9f, 0.43f}), -0.1f, 1e-5f);
    // Outside the padded grid nothing is touched.
    EXPECT_GT(collider_distance(c, Vec3{0.5f, 5.0f, 0.5f}), 1e20f);
}

TEST(Colliders, GeneratedAssetsAreClosedAndLoad) {
    for (const char* name : {"table.obj", "torus.obj"}) {
        std::vector<std::string> warnings;
        auto m = load_obj_collider(kDir + "/" + name, {}, &warnings);
        ASSERT_TRUE(m.ok()) << m.error();
        EXPECT_TRUE(warnings.empty()) << warnings.front();
        EXPECT_EQ(m.value().name, name);
        EXPECT_GT(m.value().sdf.nx, 10);
    }
    auto torus = load_obj_collider(kDir + "/torus.obj");
    const MeshDistance exact(torus.value());
    EXPECT_FALSE(exact.inside(Vec3{0.0f, 0.12f, 0.0f}));  // the hole
    EXPECT_TRUE(exact.inside(Vec3{0.35f, 0.12f, 0.0f}));  // the ring
}

TEST(Colliders, OpenMeshIsAcceptedAndReported) {
    std::vector<std::vector<int>> faces = cube_faces();
    faces.pop_back();
    std::vector<std::string> warnings;
    ColliderMeshOptions coarse;
    coarse.cell = 0.1f;
    auto m = build_collider_mesh(cube_vertices(), faces, coarse, &warnings);
    ASSERT_TRUE(m.ok()) << m.error();
    ASSERT_EQ(warnings.size(), 1u);
    EXPECT_NE(warnings[0].find("4 open edges"), std::string::npos) << warnings[0];
}

TEST(Colliders, DegenerateFacesAreNamedInWarnings) {
    std::vector<Vec3> v = cube_vertices();
    std::vector<std::vector<int>> faces = cube_faces();
    faces.push_back({0, 0, 1});  // a repeated vertex: dropped
    std::vector<std::string> warnings;
    ColliderMeshOptions coarse;
    coarse.cell = 0.1f;
    auto m = build_collider_mesh(v, faces, coarse, &warnings);
    ASSERT_TRUE(m.ok()) << m.error();
    ASSERT_EQ(warnings.size(), 1u);
    EXPECT_EQ(warnings[0], "1 degenerate faces (a repeated vertex) dropped");
    // A zero-area sliver splitting an edge keeps the surface closed but is left out of the SDF.
    v.push_back(Vec3{0.5f, 0, 0});  // on edge 0-1
    faces = {{0, 3, 2, 1}, {4, 5, 6, 7}, {0, 8, 5, 4}, {8, 1, 5}, {2, 3, 7, 6}, {0, 4, 7, 3}, {1, 2, 6, 5}};
    faces[0] = {0, 3, 2, 1, 8};  // the bottom now runs through the new vertex
    warnings.clear();
    auto s = build_collider_mesh(v, faces, coarse, &warnings);
    ASSERT_TRUE(s.ok()) << s.error();
    ASSERT_FALSE(warnings.empty());
    EXPECT_NE(warnings.back().find("degenerate faces (zero area) ignored"), std::string::npos) << warnings.back();
}

TEST(Colliders, BadObjFilesGetOneClearMessage) {
    const std::string nan = write_temp("drape_collider_nan.obj", "v 0 0 0\nv 1 0 0\nv nan 1 0\nf 1 2 3\n");
    auto a = load_obj_collider(nan);
    ASSERT_FALSE(a.ok());
    EXPECT_EQ(a.error(), nan + ": line 3: coordinate 'nan' is not a finite number");
    // One triangle is a thin sheet now: accepted, and what it is reported under the file's name.
    const std::string open = write_temp("drape_collider_open.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n");
    std::vector<std::string> warnings;
    auto b = load_obj_collider(open, {}, &warnings);
    ASSERT_TRUE(b.ok()) << b.error();
    ASSERT_EQ(warnings.size(), 1u);
    EXPECT_EQ(warnings[0].rfind(open + ": 1 piece (0 closed, 1 open: 1 thin sheets", 0), 0u) << warnings[0];
    const std::string flat = write_temp("drape_collider_flat.obj", "v 0 0 0\nv 1 0 0\nv 2 0 0\nf 1 2 3\n");
    auto z = load_obj_collider(flat);
    ASSERT_FALSE(z.ok());
    EXPECT_EQ(z.error(), flat + ": every face has zero area");
    const std::string none = write_temp("drape_collider_none.obj", "v 0 0 0\nv 1 0 0\nv 2 0 0\n");
    auto e = load_obj_collider(none);
    ASSERT_FALSE(e.ok());
    EXPECT_NE(e.error().find("no triangles or polygons"), std::string::npos) << e.error();
    auto c = load_obj_collider(kDir + "/missing.obj");
    ASSERT_FALSE(c.ok());
    EXPECT_NE(c.error().find("no such file"), std::string::npos);
}

TEST(Colliders, SdfTooLargeIsRefusedWithItsSize) {
    ColliderMeshOptions o;
    o.cell = 0.001f;  // 1 mm over a 1 m cube: ~1007^3 nodes, 3.8 GiB
    auto m = build_collider_mesh(cube_vertices(), cube_faces(), o);
    ASSERT_FALSE(m.ok());
    EXPECT_NE(m.error().find("would need 3.8 GiB (1007 x 1007 x 1007 nodes"), std::string::npos) << m.error();
    EXPECT_NE(m.error().find("above the 256.0 MiB limit"), std::string::npos) << m.error();
}

TEST(Colliders, InvalidCollidersAreRefusedByTheParameters) {
    SimParams p;
    p.colliders.push_back(sphere_collider(Vec3{}, 0.0f));
    EXPECT_EQ(validate_params(p), "collider 1: the sphere radius must be finite and > 0 (at most 1000 m)");
    p.colliders[0] = box_collider(Vec3{}, Vec3{1, -1, 1});
    EXPECT_EQ(validate_params(p), "collider 1: the box half extents must be finite and > 0 (at most 1000 m)");
    p.colliders[0] = capsule_collider(Vec3{}, Vec3{NAN, 0, 0}, 0.1f);
    EXPECT_EQ(validate_params(p), "collider 1: the capsule ends must be finite and within +-1000 m");
    // Beyond the scene's bounds (kMaxSceneExtent), as for the sphere of the parameters.
    p.colliders[0] = sphere_collider(Vec3{0, 1e30f, 0}, 1.0f);
    EXPECT_EQ(validate_params(p), "collider 1: the sphere centre must be finite and within +-1000 m");
    p.colliders[0] = box_collider(Vec3{}, Vec3{1, 1, 1e20f});
    EXPECT_NE(validate_params(p).find("half extents"), std::string::npos);
    p.colliders[0] = box_collider(Vec3{}, Vec3{1000, 1000, 1000}, Vec3{0, 1e6f, 0});
    EXPECT_EQ(validate_params(p), "") << "the largest box, any finite rotation";
    p.colliders[0] = capsule_collider(Vec3{-1000, 0, 0}, Vec3{1000, 0, 0}, 1001.0f);
    EXPECT_EQ(validate_params(p), "collider 1: the capsule radius must be finite and > 0 (at most 1000 m)");
    p.colliders[0] = mesh_collider(nullptr);
    EXPECT_EQ(validate_params(p), "collider 1: a mesh collider needs a mesh");
    p.colliders.assign(65, sphere_collider(Vec3{}, 1.0f));
    EXPECT_EQ(validate_params(p), "at most 64 colliders");
}

// Depth of the deepest particle inside collider c (0 if none), measured exactly: analytic
// shapes by their formula, meshes against the triangles (not the SDF the solver uses).
double deepest(const Collider& c, const std::vector<Vec3>& x) {
    double worst = 0.0;
    std::unique_ptr<MeshDistance> exact;
    if (c.type == ColliderType::Mesh) exact = std::make_unique<MeshDistance>(*c.mesh);
    for (const Vec3& p : x) {
        const double d = exact ? exact->signed_distance(p - c.center) : collider_distance(c, p);
        worst = std::max(worst, -d);
    }
    return worst;
}

// A cloth dropped over the colliders of `p`; checked after 150 frames (2.5 s).
void drape_and_check(const SimParams& p, float side, int n, float height) {
    GridSpec g;
    g.nx = g.ny = n;
    g.spacing = side / static_cast<float>(n);
    g.height = height;
    auto s = test::sim(build_grid(g).take(), "omp", SolveMode::Hybrid, 0, p);
    ASSERT_TRUE(s->step(150).ok());
    const std::vector<Vec3> x = s->positions();
    const PositionStats st = position_stats(x, p);
    EXPECT_GE(st.min_y, 0.0);
    for (size_t k = 0; k < p.colliders.size(); ++k) {
        SCOPED_TRACE(std::string("collider ") + std::to_string(k) + " " + to_string(p.colliders[k].type));
        EXPECT_EQ(deepest(p.colliders[k], x), 0.0);
    }
    // It rests on them: something is held above the ground.
    EXPECT_GT(st.mean_y, 0.05);
}

TEST(Colliders, NoParticleEndsInsideAnalyticColliders) {
    SimParams p;
    p.sphere = false;
    p.colliders.push_back(box_collider(Vec3{-0.3f, 0.3f, 0.0f}, Vec3{0.2f, 0.3f, 0.2f}, Vec3{0, 20, 0}));
    p.colliders.push_back(capsule_collider(Vec3{0.2f, 0.4f, -0.4f}, Vec3{0.4f, 0.4f, 0.4f}, 0.1f));
    p.colliders.push_back(sphere_collider(Vec3{0.0f, 0.2f, 0.5f}, 0.2f));
    drape_and_check(p, 1.6f, 40, 0.8f);
}

TEST(Colliders, NoParticleEndsInsideTheTable) {
    auto table = load_obj_collider(kDir + "/table.obj");
    ASSERT_TRUE(table.ok()) << table.error();
    SimParams p;
    p.sphere = false;
    p.colliders.push_back(mesh_collider(std::make_shared<const ColliderMesh>(table.take())));
    drape_and_check(p, 1.4f, 40, 1.0f);
}

TEST(Colliders, NoParticleEndsInsideTheTorus) {
    auto torus = load_obj_collider(kDir + "/torus.obj");
    ASSERT_TRUE(torus.ok()) << torus.error();
    SimParams p;
    p.sphere = false;
    p.colliders.push_back(mesh_collider(std::make_shared<const ColliderMesh>(torus.take()), Vec3{0, 0.1f, 0}));
    drape_and_check(p, 1.2f, 40, 0.6f);
}

}  // namespace
}  // namespace drape
