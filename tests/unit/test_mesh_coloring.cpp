// vizing_color (Misra-Gries): valid, and within max valence + 1 colors on simple graphs.
#include <numeric>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "drape/coloring.h"
#include "drape/mesh.h"
#include "drape/scene.h"
#include "edge_coloring.h"
#include "mesh_test_util.h"

namespace drape {
namespace {

std::vector<int> all_ids(const ClothModel& m) {
    std::vector<int> ids(m.constraints.size());
    std::iota(ids.begin(), ids.end(), 0);
    return ids;
}

void expect_vizing_bound(const ClothModel& m, const std::string& what) {
    const Coloring c = vizing_color(m, all_ids(m));
    EXPECT_EQ(check_coloring(m, c), "") << what;
    EXPECT_LE(c.num_colors, max_valence(m) + 1) << what;
    EXPECT_GE(c.num_colors, max_valence(m)) << what;
    EXPECT_EQ(c.order, "misra-gries") << what;
    const std::vector<int> s = c.sizes();
    for (size_t k = 1; k < s.size(); ++k) EXPECT_GE(s[k - 1], s[k]) << what << ": not numbered by size";
}

TEST(MeshColoring, VizingBoundOnEveryAsset) {
    std::vector<std::string> files = list_mesh_files(drape_test::asset_dir());
    files.push_back(drape_test::asset_dir() + "/stress/fan_disc.obj");
    for (const std::string& path : files) {
        Result<ClothModel> m = load_obj_cloth(path, MeshOptions{});
        ASSERT_TRUE(m.ok()) << m.error();
        expect_vizing_bound(m.value(), path);
    }
}

TEST(MeshColoring, VizingBoundOnGrids) {
    for (int n : {1, 2, 5, 17}) {
        GridSpec g;
        g.nx = n;
        g.ny = n + 1;
        Result<ClothModel> m = build_grid(g);
        ASSERT_TRUE(m.ok()) << m.error();
        expect_vizing_bound(m.value(), "grid " + std::to_string(n));
    }
}

TEST(MeshColoring, OddCycleNeedsThreeColors) {
    // A triangle of constraints: max valence 2, but an odd cycle needs 3 = valence + 1.
    ClothModel m;
    m.positions = {Vec3{0, 0, 0}, Vec3{1, 0, 0}, Vec3{0, 0, 1}};
    m.inv_mass = {1, 1, 1};
    m.constraints = {{0, 1, 1.0f, ConstraintType::Stretch}, {1, 2, 1.4f, ConstraintType::Stretch},
                     {2, 0, 1.0f, ConstraintType::Stretch}};
    const Coloring c = vizing_color(m, all_ids(m));
    EXPECT_EQ(c.num_colors, 3);
    EXPECT_EQ(check_coloring(m, c), "");
}

TEST(MeshColoring, RepeatedPairsStillGetAValidColoring) {
    ClothModel m;
    m.positions = {Vec3{0, 0, 0}, Vec3{1, 0, 0}, Vec3{0, 0, 1}};
    m.inv_mass = {1, 1, 1};
    m.constraints = {{0, 1, 1.0f, ConstraintType::Stretch}, {0, 1, 1.0f, ConstraintType::Bending},
                     {1, 2, 1.4f, ConstraintType::Stretch}};
    const Coloring c = vizing_color(m, all_ids(m));
    EXPECT_EQ(check_coloring(m, c), "");
    EXPECT_EQ(c.order, "misra-gries+first-fit");
    // A subset leaves the rest uncolored.
    const Coloring part = vizing_color(m, {2});
    EXPECT_EQ(part.color[0], -1);
    EXPECT_EQ(part.color[2], 0);
    EXPECT_EQ(part.num_colors, 1);
}

}  // namespace
}  // namespace drape
