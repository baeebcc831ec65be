// Any collider mesh: inside by the generalized winding number against ray parity on the closed
// assets, and the right answers on open, non-manifold, flipped and sheet surfaces, which are
// accepted and reported rather than refused.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>

#include "drape/collider_io.h"
#include "drape/collision.h"
#include "drape/metrics.h"
#include "drape/simulation.h"
#include "test_helpers.h"
#include "winding_number.h"

namespace drape {
namespace {

const std::string kColliderDir = DRAPE_COLLIDER_DIR;
using Faces = std::vector<std::vector<int>>;

// A box [lo, hi] as six outward quads, its vertices appended to `v` (faces index into `v`).
Faces box(std::vector<Vec3>& v, Vec3 lo, Vec3 hi) {
    const int o = static_cast<int>(v.size());
    for (int k = 0; k < 8; ++k)
        v.push_back(Vec3{(k == 1 || k == 2 || k == 5 || k == 6) ? hi.x : lo.x, (k == 2 || k == 3 || k == 6 || k == 7) ? hi.y : lo.y,
                         k >= 4 ? hi.z : lo.z});
    Faces f = {{0, 3, 2, 1}, {4, 5, 6, 7}, {0, 1, 5, 4}, {2, 3, 7, 6}, {0, 4, 7, 3}, {1, 2, 6, 5}};
    for (auto& q : f)
        for (int& i : q) i += o;
    return f;  // 0: z-, 1: z+, 2: y-, 3: y+ (the top), 4: x-, 5: x+
}

// A horizontal square sheet of side `side` centred on (0, y, 0), one quad.
Faces sheet(std::vector<Vec3>& v, float y, float side) {
    const int o = static_cast<int>(v.size());
    const float h = side * 0.5f;
    v.insert(v.end(), {{-h, y, -h}, {h, y, -h}, {h, y, h}, {-h, y, h}});
    return {{o, o + 3, o + 2, o + 1}};
}

ColliderMesh build(const std::vector<Vec3>& v, const Faces& f, std::vector<std::string>* warnings, float cell = 0.05f) {
    ColliderMeshOptions o;
    o.cell = cell;
    auto m = build_collider_mesh(v, f, o, warnings);
    EXPECT_TRUE(m.ok()) << m.error();
    return m.ok() ? m.take() : ColliderMesh{};
}

bool has(const std::vector<std::string>& warnings, const std::string& part) {
    for (const std::string& w : warnings)
        if (w.find(part) != std::string::npos) return true;
    return false;
}

// Deterministic points in [lo, hi] (a 64-bit LCG).
struct Points {
    uint64_t s = 12345;
    float u() {
        s = s * 6364136223846793005ULL + 1442695040888963407ULL;
        return static_cast<float>((s >> 11) * (1.0 / 9007199254740992.0));
    }
    Vec3 in(Vec3 lo, Vec3 hi) { return Vec3{lo.x + (hi.x - lo.x) * u(), lo.y + (hi.y - lo.y) * u(), lo.z + (hi.z - lo.z) * u()}; }
};

TEST(ColliderWinding, SolidAngleOfAFaceOfACubeIsASixth) {
    // From the centre of a unit cube each face (two triangles) subtends 4 pi / 6.
    const D3 p{0.5, 0.5, 0.5};
    const double w = (triangle_solid_angle(p, {0, 0, 1}, {1, 0, 1}, {1, 1, 1}) +
                      triangle_solid_angle(p, {0, 0, 1}, {1, 1, 1}, {0, 1, 1})) / (4.0 * M_PI);
    EXPECT_NEAR(w, 1.0 / 6.0, 1e-12);
    EXPECT_NEAR(triangle_solid_angle(p, {0, 0, 1}, {1, 1, 1}, {1, 0, 1}), -triangle_solid_angle(p, {0, 0, 1}, {1, 0, 1}, {1, 1, 1}), 1e-15);
}

TEST(ColliderWinding, AgreesWithRayParityOnEveryClosedAsset) {
    for (const char* name : {"table.obj", "torus.obj", "rocks.obj"}) {
        SCOPED_TRACE(name);
        auto m = load_obj_collider(kColliderDir + "/" + name);
        ASSERT_TRUE(m.ok()) << m.error();
        const MeshDistance q(m.value());
        const Vec3 pad{0.1f, 0.1f, 0.1f};
        Points pts;
        int in = 0, out = 0, differ = 0, approx_off = 0;
        for (int i = 0; i < 20000; ++i) {
            const Vec3 p = pts.in(m.value().min - pad, m.value().max + pad);
            if (q.distance(p) < 1e-4f) continue;  // on the surface either answer is right
            const bool parity = q.inside_by_ray_parity(p);
            (parity ? in : out) += 1;
            differ += q.inside(p) != parity ? 1 : 0;
            // The inside test holds while the approximation is off by less than 0.5 (w is 0 or 1
            // here); half that is asked (the torus measured 0.071 at most, docs/BENCHMARKS.md).
            if (i % 10 == 0) approx_off += std::fabs(q.winding_number(p) - q.exact_winding_number(p)) > 0.25 ? 1 : 0;
        }
        EXPECT_EQ(differ, 0);
        EXPECT_EQ(approx_off, 0) << "the hierarchical winding number strays from the exact sum";
        EXPECT_GT(in, 500);
        EXPECT_GT(out, 500);
    }
}

TEST(ColliderWinding, FastAndExactWindingBuildTheSameSdf) {
    for (const char* name : {"torus.obj", "rocks.obj"}) {
        ColliderMeshOptions o;
        o.cell = 0.03f;
        auto fast = load_obj_collider(kColliderDir + "/" + name, o);
        o.exact_winding = true;
        auto exact = load_obj_collider(kColliderDir + "/" + name, o);
        ASSERT_TRUE(fast.ok() && exact.ok());
        EXPECT_EQ(fast.value().sdf.values, exact.value().sdf.values) << name;
    }
}

TEST(ColliderWinding, OpenBoxIsInsideNearItsCentre) {
    std::vector<Vec3> v;
    Faces f = box(v, Vec3{0, 0, 0}, Vec3{1, 1, 1});
    f.erase(f.begin() + 3);  // no top
    std::vector<std::string> warnings;
    const ColliderMesh m = build(v, f, &warnings);
    EXPECT_TRUE(has(warnings, "1 piece (0 closed, 1 open: 0 thin sheets, two-sided, and 1 closed across their holes)"))
        << (warnings.empty() ? "" : warnings[0]);
    EXPECT_TRUE(has(warnings, "4 open edges"));
    const MeshDistance q(m);
    EXPECT_TRUE(q.inside(Vec3{0.5f, 0.5f, 0.5f}));
    EXPECT_TRUE(q.inside(Vec3{0.5f, 0.2f, 0.5f}));
    EXPECT_NEAR(q.exact_winding_number(Vec3{0.5f, 0.5f, 0.5f}), 5.0 / 6.0, 1e-9);
    EXPECT_FALSE(q.inside(Vec3{0.5f, 1.3f, 0.5f}));  // above the opening
    EXPECT_FALSE(q.inside(Vec3{1.3f, 0.5f, 0.5f}));
    const Collider c = mesh_collider(std::make_shared<const ColliderMesh>(m));
    EXPECT_LT(collider_distance(c, Vec3{0.5f, 0.5f, 0.5f}), -0.3f);
    EXPECT_NEAR(collider_distance(c, Vec3{1.1f, 0.5f, 0.5f}), 0.1f, 1e-5f);
}

TEST(ColliderWinding, CubesSharingAnEdgeAreTwoClosedPieces) {
    std::vector<Vec3> v;
    Faces f = box(v, Vec3{0, 0, 0}, Vec3{1, 1, 1});
    const Faces g = box(v, Vec3{1, 1, 0}, Vec3{2, 2, 1});  // touches the first along x = y = 1
    f.insert(f.end(), g.begin(), g.end());
    std::vector<std::string> warnings;
    const ColliderMesh m = build(v, f, &warnings);
    ASSERT_EQ(warnings.size(), 1u);
    EXPECT_EQ(warnings[0],
              "2 pieces (2 closed, 0 open), 0 open edges, 1 non-manifold edges, 0 faces turned to match their piece; "
              "inside is where the generalized winding number reaches 0.5");
    const MeshDistance q(m);
    EXPECT_TRUE(q.inside(Vec3{0.5f, 0.5f, 0.5f}));
    EXPECT_TRUE(q.inside(Vec3{1.5f, 1.5f, 0.5f}));
    EXPECT_FALSE(q.inside(Vec3{1.5f, 0.5f, 0.5f}));
    EXPECT_FALSE(q.inside(Vec3{0.5f, 1.5f, 0.5f}));
}

TEST(ColliderWinding, OverlappingPiecesMakeTheirUnion) {
    // Where two closed cubes overlap every ray crosses the surface twice (parity: outside);
    // the winding number is 2 there, inside.
    std::vector<Vec3> v;
    Faces f = box(v, Vec3{0, 0, 0}, Vec3{1, 1, 1});
    const Faces g = box(v, Vec3{0.5f, 0.5f, 0.5f}, Vec3{1.5f, 1.5f, 1.5f});
    f.insert(f.end(), g.begin(), g.end());
    const ColliderMesh m = build(v, f, nullptr);
    const MeshDistance q(m);
    const Vec3 both{0.75f, 0.7f, 0.8f};
    EXPECT_NEAR(q.exact_winding_number(both), 2.0, 1e-9);
    EXPECT_TRUE(q.inside(both));
    EXPECT_FALSE(q.inside_by_ray_parity(both));
    const Collider c = mesh_collider(std::make_shared<const ColliderMesh>(m));
    EXPECT_LT(collider_distance(c, both), 0.0f);
    EXPECT_LT(collider_distance(c, Vec3{0.25f, 0.25f, 0.25f}), 0.0f);
    EXPECT_GT(collider_distance(c, Vec3{1.25f, 0.25f, 0.25f}), 0.0f);
}

TEST(ColliderWinding, RocksAreReportedNotRefused) {
    std::vector<std::string> warnings;
    auto m = load_obj_collider(kColliderDir + "/rocks.obj", {}, &warnings);
    ASSERT_TRUE(m.ok()) << m.error();
    ASSERT_EQ(warnings.size(), 1u);
    EXPECT_NE(warnings[0].find("rocks.obj: 3 pieces (3 closed, 0 open), 0 open edges, 2 non-manifold edges"),
              std::string::npos)
        << warnings[0];
}

TEST(ColliderWinding, FlippedFacesAreTurnedOutward) {
    std::vector<Vec3> v;
    Faces f = box(v, Vec3{0, 0, 0}, Vec3{1, 1, 1});
    for (size_t k : {0u, 3u}) std::reverse(f[k].begin(), f[k].end());  // two faces wound the other way
    std::vector<std::string> warnings;
    const ColliderMesh m = build(v, f, &warnings);
    EXPECT_TRUE(has(warnings, "4 faces turned to match their piece")) << (warnings.empty() ? "" : warnings[0]);
    const Collider c = mesh_collider(std::make_shared<const ColliderMesh>(m));
    for (Vec3 p : {Vec3{0.5f, 0.5f, 0.1f}, Vec3{0.5f, 0.9f, 0.5f}, Vec3{0.5f, 0.5f, 0.5f}})
        EXPECT_LT(collider_distance(c, p), -0.05f) << p.x << " " << p.y << " " << p.z;
    EXPECT_NEAR(collider_distance(c, Vec3{0.5f, 1.1f, 0.5f}), 0.1f, 1e-5f);
    // Every face inward: turned, the same field as the outward cube.
    std::vector<Vec3> w;
    Faces inward = box(w, Vec3{0, 0, 0}, Vec3{1, 1, 1});
    for (auto& q : inward) std::reverse(q.begin(), q.end());
    warnings.clear();
    const ColliderMesh turned = build(w, inward, &warnings);
    EXPECT_TRUE(has(warnings, "12 faces turned"));
    std::vector<Vec3> u;
    const Faces outward = box(u, Vec3{0, 0, 0}, Vec3{1, 1, 1});
    const ColliderMesh plain = build(u, outward, nullptr);
    ASSERT_EQ(turned.sdf.values.size(), plain.sdf.values.size());
    for (size_t n = 0; n < plain.sdf.values.size(); ++n)
        ASSERT_NEAR(turned.sdf.values[n], plain.sdf.values[n], 1e-6f) << "node " << n;
}

TEST(ColliderWinding, AnOpenSheetIsTwoSided) {
    std::vector<Vec3> v;
    const Faces f = sheet(v, 0.0f, 1.0f);
    std::vector<std::string> warnings;
    const ColliderMesh m = build(v, f, &warnings);
    EXPECT_TRUE(has(warnings, "1 thin sheets, two-sided")) << (warnings.empty() ? "" : warnings[0]);
    const Collider c = mesh_collider(std::make_shared<const ColliderMesh>(m));
    const float shell = kSheetShellCells * m.sdf.cell;
    EXPECT_NEAR(collider_distance(c, Vec3{0.1f, 0.1f, 0.2f}), 0.1f - shell, 1e-5f);
    EXPECT_NEAR(collider_distance(c, Vec3{0.1f, -0.1f, 0.2f}), 0.1f - shell, 1e-5f);
}

// A 0.6 m cloth dropped from 0.25 m above the mesh's sheet at `top` (a 1.2 m square): after 90
// frames no particle over the sheet is below it and the cloth rests on it.
void rests_on_sheet(const ColliderMesh& mesh, float top, SolveMode mode) {
    SimParams p;
    p.sphere = false;
    p.colliders.push_back(mesh_collider(std::make_shared<const ColliderMesh>(mesh)));
    GridSpec g;
    g.nx = g.ny = 20;
    g.spacing = 0.03f;
    g.height = top + 0.25f;
    auto s = test::sim(build_grid(g).take(), "serial", mode, 0, p);
    ASSERT_TRUE(s->step(90).ok());
    const std::vector<Vec3> x = s->positions();
    double lowest = 1e9;
    for (const Vec3& q : x) {
        ASSERT_TRUE(std::isfinite(q.x) && std::isfinite(q.y) && std::isfinite(q.z));
        if (std::fabs(q.x) < 0.6f && std::fabs(q.z) < 0.6f) lowest = std::min(lowest, static_cast<double>(q.y));
    }
    EXPECT_GT(lowest, top) << to_string(mode);
    EXPECT_LT(lowest, top + 0.1) << to_string(mode) << ": it fell onto the sheet";
}

TEST(ColliderWinding, ClothRestsOnAHorizontalSheetInEveryMode) {
    std::vector<Vec3> v;
    const ColliderMesh m = build(v, sheet(v, 0.4f, 1.2f), nullptr, 0.0f);
    for (SolveMode mode : test::kAllModes) rests_on_sheet(m, 0.4f, mode);
}

TEST(ColliderWinding, ClothRestsOnASheetMidwayBetweenNodes) {
    // A closed block below a sheet (a mesh mixing closed and open pieces): the grid starts at
    // the block, so the sheet lies halfway between two node planes, where the trilinear
    // unsigned distance bottoms out at half a cell.
    std::vector<Vec3> v;
    Faces f = box(v, Vec3{-0.1f, 0.0f, -0.1f}, Vec3{0.1f, 0.2f, 0.1f});
    const float cell = 0.04f, top = 0.4f + 0.5f * cell;
    const Faces s = sheet(v, top, 1.2f);
    f.insert(f.end(), s.begin(), s.end());
    std::vector<std::string> warnings;
    const ColliderMesh m = build(v, f, &warnings, cell);
    EXPECT_TRUE(has(warnings, "2 pieces (1 closed, 1 open: 1 thin sheets")) << (warnings.empty() ? "" : warnings[0]);
    rests_on_sheet(m, top, SolveMode::Hybrid);
}

}  // namespace
}  // namespace drape
