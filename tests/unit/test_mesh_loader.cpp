// The OBJ loader: constraint counts on hand-checkable meshes, repairs, placement and pins.
#include <cmath>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include <gtest/gtest.h>

#include "drape/mesh.h"
#include "mesh_test_util.h"

namespace drape {
namespace {

using drape_test::count_matching;
using drape_test::ScratchDir;

Result<ClothModel> load_text(const std::string& text, std::vector<std::string>* warnings = nullptr,
                             MeshOptions opt = {}) {
    ScratchDir dir;
    return load_obj_cloth(dir.write("m.obj", text), opt, warnings);
}

// A strip of n unit quads along x in the x-z plane, each as one OBJ quad face.
std::string strip_obj(int n) {
    std::string s;
    for (int i = 0; i <= n; ++i) s += "v " + std::to_string(i) + " 0 0\nv " + std::to_string(i) + " 0 1\n";
    for (int i = 0; i < n; ++i) {
        const int a = 2 * i + 1, b = 2 * i + 2, c = 2 * i + 4, d = 2 * i + 3;
        s += "f " + std::to_string(a) + " " + std::to_string(b) + " " + std::to_string(c) + " " +
             std::to_string(d) + "\n";
    }
    return s;
}

const char* kTwoTriangles =
    "v 0 0 0\nv 1 0 0\nv 1 0 1\nv 0 0 1\n"
    "f 1 3 2\nf 1 4 3\n";

TEST(MeshCounts, SingleTriangle) {
    auto r = load_text("v 0 0 0\nv 1 0 0\nv 0 0 1\nf 1 2 3\n");
    ASSERT_TRUE(r.ok()) << r.error();
    const ClothModel& m = r.value();
    EXPECT_EQ(m.num_particles(), 3);
    EXPECT_EQ(m.triangles.size(), 1u);
    EXPECT_EQ(m.count(ConstraintType::Stretch), 3);
    EXPECT_EQ(m.count(ConstraintType::Bending), 0);
    EXPECT_EQ(m.count(ConstraintType::Shear), 0);
}

TEST(MeshCounts, TwoTriangles) {
    auto r = load_text(kTwoTriangles);
    ASSERT_TRUE(r.ok()) << r.error();
    const ClothModel& m = r.value();
    EXPECT_EQ(m.num_particles(), 4);
    EXPECT_EQ(m.triangles.size(), 2u);
    EXPECT_EQ(m.count(ConstraintType::Stretch), 5);  // 4 sides + the shared diagonal
    ASSERT_EQ(m.count(ConstraintType::Bending), 1);  // across the diagonal
    // The bending constraint joins the two vertices opposite the diagonal 1-3 (0-based 0-2).
    for (const DistanceConstraint& c : m.constraints)
        if (c.type == ConstraintType::Bending) {
            EXPECT_EQ(std::set<int>({c.a, c.b}), std::set<int>({1, 3}));
            EXPECT_NEAR(c.rest, std::sqrt(2.0f), 1e-6f);  // width 1: the unit square stays unit
        }
}

TEST(MeshCounts, QuadIsTriangulated) {
    auto r = load_text("v 0 0 0\nv 1 0 0\nv 1 0 1\nv 0 0 1\nf 1 2 3 4\n");
    ASSERT_TRUE(r.ok()) << r.error();
    const ClothModel& m = r.value();
    EXPECT_EQ(m.num_particles(), 4);
    EXPECT_EQ(m.triangles.size(), 2u);
    EXPECT_EQ(m.count(ConstraintType::Stretch), 5);
    EXPECT_EQ(m.count(ConstraintType::Bending), 1);
}

TEST(MeshCounts, QuadSplitsAlongShorterDiagonal) {
    // A rhombus: diagonal 1-3 is 4 long, 2-4 is 1 long; the split must use 2-4 (0-based 1-3).
    auto r = load_text("v 0 0 0\nv 2 0 -0.5\nv 4 0 0\nv 2 0 0.5\nf 1 2 3 4\n");
    ASSERT_TRUE(r.ok()) << r.error();
    std::set<std::pair<int, int>> stretch;
    for (const DistanceConstraint& c : r.value().constraints)
        if (c.type == ConstraintType::Stretch) stretch.insert({std::min(c.a, c.b), std::max(c.a, c.b)});
    EXPECT_TRUE(stretch.count({1, 3}));
    EXPECT_FALSE(stretch.count({0, 2}));
}

TEST(MeshCounts, StripOfQuads) {
    for (int n : {1, 3, 7}) {
        auto r = load_text(strip_obj(n));
        ASSERT_TRUE(r.ok()) << r.error();
        const ClothModel& m = r.value();
        EXPECT_EQ(m.num_particles(), 2 * (n + 1)) << n;
        EXPECT_EQ(static_cast<int>(m.triangles.size()), 2 * n) << n;
        // n+1 rungs, 2n sides, n diagonals; interior: n-1 rungs and n diagonals.
        EXPECT_EQ(m.count(ConstraintType::Stretch), 4 * n + 1) << n;
        EXPECT_EQ(m.count(ConstraintType::Bending), 2 * n - 1) << n;
        EXPECT_EQ(validate_model(m), "");
    }
}

TEST(MeshCounts, BendingPairsAroundAValence4VertexAreNotRepeated) {
    // 3x3 vertices, the four quads split by the diagonals that miss the centre (vertex 5): the
    // centre has four edges, and opposite spokes share their bending pair.
    std::string s;
    for (int j = 0; j < 3; ++j)
        for (int i = 0; i < 3; ++i) s += "v " + std::to_string(i) + " 0 " + std::to_string(j) + "\n";
    s += "f 1 2 4\nf 2 5 4\nf 2 3 6\nf 2 6 5\nf 4 5 8\nf 4 8 7\nf 5 6 8\nf 6 9 8\n";
    auto r = load_text(s);
    ASSERT_TRUE(r.ok()) << r.error();
    const ClothModel& m = r.value();
    EXPECT_EQ(m.count(ConstraintType::Stretch), 16);
    // 8 interior edges: 4 diagonals (4 pairs) + 4 spokes (only 2 distinct pairs: 4-6 and 2-8).
    EXPECT_EQ(m.count(ConstraintType::Bending), 6);
    std::set<std::pair<int, int>> pairs;
    for (const DistanceConstraint& c : m.constraints) pairs.insert({std::min(c.a, c.b), std::max(c.a, c.b)});
    EXPECT_EQ(pairs.size(), m.constraints.size()) << "a particle pair is constrained twice";
    EXPECT_TRUE(pairs.count({3, 5}));
    EXPECT_TRUE(pairs.count({1, 7}));
}

TEST(MeshCounts, ConstraintTypesCanBeTurnedOff) {
    MeshOptions opt;
    opt.bending = false;
    auto r = load_text(strip_obj(3), nullptr, opt);
    ASSERT_TRUE(r.ok()) << r.error();
    EXPECT_EQ(r.value().count(ConstraintType::Bending), 0);
    EXPECT_EQ(r.value().count(ConstraintType::Stretch), 13);
}

TEST(MeshRepair, DuplicateVerticesAreWelded) {
    // Two triangles that share an edge only by position (separate vertex records).
    std::vector<std::string> w;
    auto r = load_text("v 0 0 0\nv 1 0 0\nv 1 0 1\nv 0 0 0\nv 1 0 1\nv 0 0 1\nf 1 3 2\nf 4 6 5\n", &w);
    ASSERT_TRUE(r.ok()) << r.error();
    EXPECT_EQ(r.value().num_particles(), 4);
    EXPECT_EQ(r.value().count(ConstraintType::Stretch), 5);
    EXPECT_EQ(r.value().count(ConstraintType::Bending), 1);
    EXPECT_EQ(count_matching(w, "2 duplicate vertices welded"), 1);
}

TEST(MeshRepair, DegenerateTrianglesAreSkipped) {
    std::vector<std::string> w;
    // Triangle 3 is collinear (zero area), triangle 4 repeats a corner.
    auto r = load_text(std::string(kTwoTriangles) + "v 2 0 0\nf 1 2 5\nf 2 2 3\n", &w);
    ASSERT_TRUE(r.ok()) << r.error();
    EXPECT_EQ(r.value().triangles.size(), 2u);
    EXPECT_EQ(r.value().num_particles(), 4);  // vertex 5 only served the skipped triangle
    EXPECT_EQ(count_matching(w, "2 degenerate"), 1);
    EXPECT_EQ(count_matching(w, "used by no triangle"), 1);
}

TEST(MeshRepair, DuplicateFacesAreSkipped) {
    std::vector<std::string> w;
    // The first triangle again, once as is and once with the opposite winding.
    auto r = load_text(std::string(kTwoTriangles) + "f 1 3 2\nf 2 3 1\n", &w);
    ASSERT_TRUE(r.ok()) << r.error();
    EXPECT_EQ(r.value().triangles.size(), 2u);
    EXPECT_EQ(r.value().count(ConstraintType::Stretch), 5);
    EXPECT_EQ(r.value().count(ConstraintType::Bending), 1);
    EXPECT_EQ(count_matching(w, "2 duplicate triangles"), 1);
}

TEST(MeshRepair, NonManifoldEdgeKeepsTwoTriangles) {
    std::vector<std::string> w;
    // A third triangle (a fin standing up) on the diagonal 1-3.
    auto r = load_text(std::string(kTwoTriangles) + "v 0.5 1 0.5\nf 1 3 5\n", &w);
    ASSERT_TRUE(r.ok()) << r.error();
    EXPECT_EQ(r.value().triangles.size(), 2u);
    EXPECT_EQ(r.value().num_particles(), 4);
    EXPECT_EQ(count_matching(w, "more than two triangles"), 1);
    EXPECT_EQ(validate_model(r.value()), "");
}

TEST(MeshRepair, WindingIsMadeConsistentAndFacesUp) {
    std::vector<std::string> w;
    // Both triangles face -y (consistent: turned over as a whole, no warning).
    auto r = load_text("v 0 0 0\nv 1 0 0\nv 1 0 1\nv 0 0 1\nf 1 2 3\nf 1 3 4\n", &w);
    ASSERT_TRUE(r.ok()) << r.error();
    EXPECT_EQ(count_matching(w, "opposite winding"), 0);
    // The second triangle walks the shared edge in the same direction as the first.
    auto r2 = load_text("v 0 0 0\nv 1 0 0\nv 1 0 1\nv 0 0 1\nf 1 2 3\nf 1 4 3\n", &w);
    ASSERT_TRUE(r2.ok()) << r2.error();
    EXPECT_EQ(count_matching(w, "opposite winding"), 1);
    for (const ClothModel* m : {&r.value(), &r2.value()})
        for (const Triangle& t : m->triangles) {
            const Vec3 n = cross(m->positions[t.v[1]] - m->positions[t.v[0]],
                                 m->positions[t.v[2]] - m->positions[t.v[0]]);
            EXPECT_GT(n.y, 0.0f);
        }
}

TEST(MeshRepair, MoebiusStripIsReportedNonOrientable) {
    // 12 quads around a loop with a half twist: no consistent winding exists.
    std::string text;
    const int n = 12;
    for (int i = 0; i < n; ++i) {
        const double t = 6.283185307179586 * i / n;
        for (double s : {-0.2, 0.2}) {
            const double r = 1.0 + s * std::cos(t / 2);
            text += "v " + std::to_string(r * std::cos(t)) + " " + std::to_string(s * std::sin(t / 2)) + " " +
                    std::to_string(r * std::sin(t)) + "\n";
        }
    }
    for (int i = 0; i < n; ++i) {
        const int a = 2 * i + 1, b = 2 * i + 2;
        const int c = i + 1 < n ? 2 * i + 4 : 1, d = i + 1 < n ? 2 * i + 3 : 2;  // the twist closes it
        text += "f " + std::to_string(a) + " " + std::to_string(b) + " " + std::to_string(c) + " " +
                std::to_string(d) + "\n";
    }
    std::vector<std::string> w;
    auto r = load_text(text, &w);
    ASSERT_TRUE(r.ok()) << r.error();
    EXPECT_EQ(r.value().triangles.size(), 2u * n);
    EXPECT_EQ(count_matching(w, "non-orientable"), 1);
    // n rungs + n diagonals inside, the single boundary loop of 2n edges: V - E + F = 0.
    EXPECT_EQ(r.value().count(ConstraintType::Stretch), 4 * n);
    EXPECT_EQ(r.value().count(ConstraintType::Bending), 2 * n);
    EXPECT_EQ(validate_model(r.value()), "");
}

TEST(MeshPlacement, ScaledCentredAndAboveTheSphere) {
    // A 4 x 2 rectangle far from the origin, tilted so it has some height.
    auto r = load_text("v 10 5 10\nv 14 5 10\nv 14 6 12\nv 10 6 12\nf 1 4 3 2\n");
    ASSERT_TRUE(r.ok()) << r.error();
    const ClothModel& m = r.value();
    const MeshOptions opt;
    float lo[3] = {1e9f, 1e9f, 1e9f}, hi[3] = {-1e9f, -1e9f, -1e9f};
    for (const Vec3& p : m.positions) {
        const float c[3] = {p.x, p.y, p.z};
        for (int k = 0; k < 3; ++k) { lo[k] = std::fmin(lo[k], c[k]); hi[k] = std::fmax(hi[k], c[k]); }
    }
    EXPECT_NEAR(hi[0] - lo[0], opt.width, 1e-6);         // larger horizontal extent (x) = width
    EXPECT_NEAR(hi[2] - lo[2], opt.width * 0.5f, 1e-6);  // aspect kept
    EXPECT_NEAR(lo[1], opt.height, 1e-6);
    EXPECT_NEAR(hi[1] - lo[1], 0.25f, 1e-6);             // uniform scale: 1 m of 4 -> 0.25
    EXPECT_NEAR(lo[0] + hi[0], 0.0f, 1e-6);
    EXPECT_NEAR(lo[2] + hi[2], 0.0f, 1e-6);
    EXPECT_STREQ(m.name.c_str(), "m.obj");
}

TEST(MeshPlacement, MassIsAreaWeightedWithMeanOne) {
    // Triangle fan: vertex 1 touches both triangles, so it carries more area than vertex 4.
    auto r = load_text(kTwoTriangles);
    ASSERT_TRUE(r.ok()) << r.error();
    double sum = 0.0;
    for (float w : r.value().inv_mass) {
        ASSERT_GT(w, 0.0f);
        sum += 1.0 / w;
    }
    EXPECT_NEAR(sum / r.value().num_particles(), 1.0, 1e-6);
    EXPECT_LT(r.value().inv_mass[0], r.value().inv_mass[1]);  // shared corner is heavier
}

TEST(MeshPins, FlatMeshPinsTheCornersOfTheSmallestZEdge) {
    MeshOptions opt;
    opt.pins = Pins::TopCorners;
    auto r = load_text(strip_obj(4), nullptr, opt);
    ASSERT_TRUE(r.ok()) << r.error();
    const ClothModel& m = r.value();
    std::vector<int> pinned;
    for (int i = 0; i < m.num_particles(); ++i)
        if (m.inv_mass[i] == 0.0f) pinned.push_back(i);
    ASSERT_EQ(pinned.size(), 2u);
    // Strip vertices: z = 0 at even file indices; the ends are x = 0 and x = 4.
    EXPECT_EQ(pinned[0], 0);
    EXPECT_EQ(pinned[1], 8);
    MeshOptions none;
    auto free_cloth = load_text(strip_obj(4), nullptr, none);
    for (float w : free_cloth.value().inv_mass) EXPECT_GT(w, 0.0f);
}

TEST(MeshPins, StandingMeshPinsItsHighestVertices) {
    MeshOptions opt;
    opt.pins = Pins::TopCorners;
    // A 2 x 1 flag in the x-y plane, split into two quads: top row y = 1 has three vertices.
    auto r = load_text("v 0 0 0\nv 1 0 0\nv 2 0 0\nv 0 1 0\nv 1 1 0\nv 2 1 0\nf 1 2 5 4\nf 2 3 6 5\n", nullptr, opt);
    ASSERT_TRUE(r.ok()) << r.error();
    const ClothModel& m = r.value();
    EXPECT_EQ(m.inv_mass[3], 0.0f);
    EXPECT_EQ(m.inv_mass[5], 0.0f);
    int pinned = 0;
    for (float w : m.inv_mass) pinned += w == 0.0f;
    EXPECT_EQ(pinned, 2);
}

TEST(MeshFiles, ListsObjFilesSorted) {
    ScratchDir dir;
    dir.write("b.obj", kTwoTriangles);
    dir.write("a.OBJ", kTwoTriangles);
    dir.write("notes.txt", "x");
    const std::vector<std::string> files = list_mesh_files(dir.path(""));
    ASSERT_EQ(files.size(), 2u);
    EXPECT_NE(files[0].find("a.OBJ"), std::string::npos);
    EXPECT_NE(files[1].find("b.obj"), std::string::npos);
    EXPECT_TRUE(list_mesh_files(dir.path("missing")).empty());
}

}  // namespace
}  // namespace drape
