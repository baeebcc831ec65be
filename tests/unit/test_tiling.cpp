// The tiled mode's plan: tiles of the rest shape, the shifted tiling, the rest, and check_plan
// catching every way a tiled pass can be wrong.
#include <gtest/gtest.h>

#include <algorithm>
#include <set>
#include <string>
#include <vector>

#include "drape/mesh.h"
#include "drape/plan.h"
#include "test_helpers.h"

namespace drape {
namespace {

PassPlan tiled_plan(const ClothModel& m, int tile_size) {
    return make_plan(m, color_constraints(m), SolveMode::Tiled, 0.0f, tile_size);
}

std::vector<ClothModel> asset_models() {
    std::vector<ClothModel> out;
    for (const char* dir : {"/meshes", "/meshes/stress"})
        for (const std::string& path : list_mesh_files(std::string(DRAPE_ASSETS_DIR) + dir)) {
            Result<ClothModel> r = load_obj_cloth(path, MeshOptions{}, nullptr);
            EXPECT_TRUE(r.ok()) << path << ": " << r.error();
            if (r.ok()) out.push_back(r.take());
        }
    EXPECT_GE(out.size(), 10u) << "the asset meshes and stress meshes";
    return out;
}

// The passes of a tiled plan by kind.
struct Kinds {
    std::vector<const Pass*> tiled, colored, jacobi;
};
Kinds kinds(const PassPlan& p) {
    Kinds k;
    for (const Pass& pass : p.passes) (pass.tiled() ? k.tiled : pass.independent ? k.colored : k.jacobi).push_back(&pass);
    return k;
}

TEST(Tiling, EveryGridAndTileSizeGivesAValidPlan) {
    for (const ClothModel& m : {test::grid(12, 9), test::grid(1, 1), test::grid(40, 3), test::grid(33, 47)})
        for (int t : {kMinTileSize, 5, 8, 16, 31, kMaxTileSize}) {
            const PassPlan p = tiled_plan(m, t);
            EXPECT_EQ(check_plan(m, p), "") << m.name << " tile " << t;
            EXPECT_EQ(p.tile_size, t);
        }
}

TEST(Tiling, EveryAssetAndStressMeshGivesAValidPlan) {
    for (const ClothModel& m : asset_models())
        for (int t : {kMinTileSize, 16, kMaxTileSize}) EXPECT_EQ(check_plan(m, tiled_plan(m, t)), "") << m.name << " " << t;
}

// On a grid the first tiling's tiles are squares of t x t particles. A constraint goes to the
// tiling it prefers (the shifted one for stretch, the first for the others) when both ends are
// in one of its squares (shifted by t / 2 along both axes for the second), else to the other
// when they are in one of its squares, else to the third, the clusters: counted here from the
// grid's indices, independently of the plan's geometry.
TEST(Tiling, GridTilesAreSquaresOfParticles) {
    const int nx = 50, ny = 37, t = 8;
    const ClothModel m = test::grid(nx, ny);
    const PassPlan p = tiled_plan(m, t);
    const int cols = nx + 1;
    auto cell = [&](int q, int shift) { return std::make_pair((q / cols + shift) / t, (q % cols + shift) / t); };
    long long expect[3] = {0, 0, 0};
    for (const DistanceConstraint& c : m.constraints) {
        const bool in[2] = {cell(c.a, 0) == cell(c.b, 0), cell(c.a, t / 2) == cell(c.b, t / 2)};
        const int pref = c.type == ConstraintType::Stretch ? 1 : 0;
        ++expect[in[pref] ? pref : in[1 - pref] ? 1 - pref : 2];
    }
    const Kinds k = kinds(p);
    ASSERT_EQ(k.tiled.size(), 3u);
    EXPECT_TRUE(k.jacobi.empty()) << "no hubs on a grid";
    EXPECT_TRUE(k.colored.empty()) << "every cluster fits a tile";
    for (int g = 0; g < 3; ++g) EXPECT_EQ(k.tiled[g]->size(), expect[g]) << "tiling " << g;
    const Tiling& first = p.tilings[k.tiled[0]->tiling];
    EXPECT_TRUE(first.covers_all);
    EXPECT_EQ(first.num_tiles(), ((nx + t) / t) * ((ny + t) / t));
    for (int tile = 0; tile < first.num_tiles(); ++tile) {
        std::set<std::pair<int, int>> cells;
        for (int e = first.particles.offsets[tile]; e < first.particles.offsets[tile + 1]; ++e)
            cells.insert(cell(first.particles.entries[e], 0));
        EXPECT_EQ(cells.size(), 1u) << "tile " << tile << " is one square";
    }
    // What is left on a grid: the two diagonals of each cell where a border of one tiling
    // crosses a border of the other, a cluster each (they share no particle); a tile of
    // clusters holds at most the 4 shear classes.
    const Tiling& clusters = p.tilings[k.tiled[2]->tiling];
    EXPECT_LE(clusters.num_segments(), 4 * clusters.num_tiles());
    for (int tile = 0; tile < clusters.num_tiles(); ++tile)
        EXPECT_EQ(clusters.particles.offsets[tile + 1] - clusters.particles.offsets[tile],
                  2 * (clusters.tile_end(tile) - clusters.tile_begin(tile)))
            << "clusters of one constraint each";
    for (int i = k.tiled[2]->begin; i < k.tiled[2]->end; ++i) EXPECT_EQ(p.constraints[i].type, ConstraintType::Shear);
    EXPECT_LT(expect[2], m.num_constraints() / 50);
    EXPECT_GT(expect[2], 0);
}

// A constraint inside no tile of the first two tilings and in a cluster too large for a tile
// is solved in a colored pass: a long edge chain across the whole cloth.
TEST(Tiling, ClustersTooLargeForATileAreColored) {
    ClothModel m = test::grid(60, 60);
    const int cols = 61;
    for (int i = 0; i + 30 < cols * cols; i += 30)  // long springs, chained end to end
        m.constraints.push_back(DistanceConstraint{i, i + 30, 0.3f, ConstraintType::Shear});
    const PassPlan p = tiled_plan(m, kMinTileSize);
    EXPECT_EQ(check_plan(m, p), "");
    int springs = 0;
    for (const Pass& pass : p.passes)
        for (int i = pass.begin; i < pass.end; ++i)
            if (p.constraints[i].rest > 0.1f) {
                EXPECT_TRUE(pass.independent) << "a long spring in a tile";
                ++springs;
            }
    EXPECT_EQ(springs, (cols * cols - 31) / 30 + 1);
}

// Within a tile every particle sees its updates in the coloring mode's order: of two of a
// tile's constraints that meet at a particle, the one of the earlier class (pass of the colored
// plan) is in an earlier segment; a segment never holds two that meet; and a tile has no more
// segments than the classes it holds (fewer where the order allows: the clusters, whose
// constraints meet nowhere, in one).
TEST(Tiling, TilesSolveInTheColoringsOrderInNoMoreSegmentsThanClasses) {
    std::vector<ClothModel> models = asset_models();
    models.push_back(test::grid(30, 30));
    int segments = 0, classes = 0;
    for (const ClothModel& m : models) {
        const Coloring c = color_constraints(m);
        const PassPlan colored = make_plan(m, c, SolveMode::Coloring, 0.0f);
        std::vector<int> pass_of(m.constraints.size());  // model constraint -> coloring's pass
        for (size_t i = 0; i < colored.order.size(); ++i) pass_of[colored.order[i]] = colored.pass_of[i];
        const PassPlan p = make_plan(m, c, SolveMode::Tiled, 0.0f, 16);
        for (const Tiling& t : p.tilings)
            for (int tile = 0; tile < t.num_tiles(); ++tile) {
                std::vector<std::vector<std::pair<int, int>>> seen(m.positions.size());  // (segment, class)
                std::set<int> held;
                for (int s = t.tile_segments[tile]; s < t.tile_segments[tile + 1]; ++s, ++segments)
                    for (int i = t.segment_begin[s]; i < t.segment_begin[s + 1]; ++i) {
                        const int cls = pass_of[p.order[i]];
                        held.insert(cls);
                        for (int q : {p.constraints[i].a, p.constraints[i].b}) seen[q].emplace_back(s, cls);
                    }
                classes += static_cast<int>(held.size());
                EXPECT_LE(t.tile_segments[tile + 1] - t.tile_segments[tile], static_cast<int>(held.size())) << m.name;
                for (const auto& updates : seen)
                    for (size_t k = 1; k < updates.size(); ++k) {
                        ASSERT_LT(updates[k - 1].first, updates[k].first) << m.name << ": two in a segment meet";
                        ASSERT_LT(updates[k - 1].second, updates[k].second) << m.name << ": not the coloring's order";
                    }
            }
    }
    EXPECT_GT(segments, 1000);
    EXPECT_LT(segments, classes);  // some tiles take fewer segments than classes
}

TEST(Tiling, AGridTileNeedsTheGridsFourColorsPerType) {
    // A whole tile inside a grid: in the first tiling 4 bending and 4 shear classes, in the
    // shifted one (which stretch prefers) 4 stretch classes.
    const ClothModel m = test::grid(30, 30);
    const PassPlan p = tiled_plan(m, 16);
    for (int g = 0; g < 2; ++g) {
        const Tiling& t = p.tilings[g];
        const int tile = t.num_tiles() / 2 + 1;  // (the middle row's second tile: a whole one)
        int colors[kNumConstraintTypes] = {0, 0, 0};
        for (int s = t.tile_segments[tile]; s < t.tile_segments[tile + 1]; ++s)
            ++colors[static_cast<int>(p.constraints[t.segment_begin[s]].type)];
        for (ConstraintType type : {ConstraintType::Bending, ConstraintType::Shear, ConstraintType::Stretch}) {
            if ((type == ConstraintType::Stretch) == (g == 1)) {
                EXPECT_EQ(colors[static_cast<int>(type)], 4) << "tiling " << g << " " << to_string(type);
            }
        }
    }
}

TEST(Tiling, HubsGoToTheJacobiPassFirst) {
    bool found = false;
    for (const ClothModel& m : asset_models()) {
        if (max_valence(m) <= kMaxGaussSeidelValence) continue;
        found = true;
        const PassPlan p = tiled_plan(m, 16);
        ASSERT_FALSE(p.passes.empty());
        EXPECT_TRUE(p.passes[0].jacobi()) << m.name;
        std::vector<int> valence(m.positions.size(), 0);
        for (const DistanceConstraint& c : m.constraints) { ++valence[c.a]; ++valence[c.b]; }
        for (const Pass& pass : p.passes)
            for (int i = pass.begin; i < pass.end; ++i) {
                const bool hub = std::max(valence[p.constraints[i].a], valence[p.constraints[i].b]) > kMaxGaussSeidelValence;
                EXPECT_EQ(hub, pass.jacobi()) << m.name << " constraint " << i;
            }
    }
    EXPECT_TRUE(found) << "a stress mesh has a hub";
}

TEST(Tiling, ADenseCellIsSplitToFit) {
    // A quarter of a 90 x 90 grid squeezed into a thousandth of its size (the rest lengths,
    // and so the tile's width, stay): about 2,000 particles in one cell of 4 x 4.
    ClothModel m = test::grid(89, 89);
    for (Vec3& x : m.positions)
        if (x.x < 0.0f && x.z < 0.0f) x = Vec3{x.x * 0.001f, x.y, x.z * 0.001f};
    const PassPlan p = tiled_plan(m, kMinTileSize);
    EXPECT_EQ(check_plan(m, p), "");
    for (const Tiling& t : p.tilings)
        for (int tile = 0; tile < t.num_tiles(); ++tile)
            EXPECT_LE(t.particles.offsets[tile + 1] - t.particles.offsets[tile], 2 * kMinTileSize * kMinTileSize);
}

TEST(Tiling, CoincidentParticlesAreCutIntoTilesThatFit) {
    ClothModel m = test::grid(20, 20);
    for (Vec3& x : m.positions) x = Vec3{0.0f, 1.0f, 0.0f};  // rest shape collapsed to a point
    const PassPlan p = tiled_plan(m, kMinTileSize);
    EXPECT_EQ(check_plan(m, p), "");
    for (int tile = 0; tile < p.tilings[0].num_tiles(); ++tile)
        EXPECT_LE(p.tilings[0].particles.offsets[tile + 1] - p.tilings[0].particles.offsets[tile],
                  2 * kMinTileSize * kMinTileSize);
}

TEST(Tiling, TileColorsNameEachConstraintsTileAndColor) {
    const ClothModel m = test::grid(20, 20);
    const PassPlan p = tiled_plan(m, 8);
    std::vector<int> tile, color;
    tile_colors(p, &tile, &color);
    ASSERT_EQ(tile.size(), p.order.size());
    for (const Pass& pass : p.passes)
        for (int i = pass.begin; i < pass.end; ++i) {
            EXPECT_EQ(tile[i] >= 0, pass.tiled());
            if (!pass.tiled()) continue;
            const Tiling& t = p.tilings[pass.tiling];
            EXPECT_GE(i, t.tile_begin(tile[i]));
            EXPECT_LT(i, t.tile_end(tile[i]));
            EXPECT_LT(color[i], t.tile_segments[tile[i] + 1] - t.tile_segments[tile[i]]);
        }
}

TEST(Tiling, RefusesATileSizeOutOfRange) {
    const ClothModel m = test::grid(8, 8);
    EXPECT_THROW(tiled_plan(m, kMinTileSize - 1), std::invalid_argument);
    EXPECT_THROW(tiled_plan(m, kMaxTileSize + 1), std::invalid_argument);
    EXPECT_NO_THROW(make_plan(m, color_constraints(m), SolveMode::Hybrid, 0.01f, 0));  // not used outside tiled
}

// check_plan must catch every broken tiled pass.
class BrokenTiling : public ::testing::Test {
protected:
    ClothModel m = test::grid(20, 20);
    PassPlan p = tiled_plan(m, 8);
    Tiling& first() { return p.tilings[0]; }
    void expect_caught(const std::string& what) {
        const std::string err = check_plan(m, p);
        EXPECT_NE(err.find(what), std::string::npos) << "got '" << err << "', wanted '" << what << "'";
    }
};

TEST_F(BrokenTiling, TheIntactPlanPasses) { EXPECT_EQ(check_plan(m, p), ""); }

TEST_F(BrokenTiling, TwoTilesSharingAParticle) {
    Csr& parts = first().particles;
    parts.entries[parts.offsets[1]] = parts.entries[0];  // tile 1's first particle is tile 0's
    expect_caught("share particle");
}

TEST_F(BrokenTiling, AColorTouchingAParticleTwice) {
    // Swap a constraint of tile 0's first color with one of its second color that shares a
    // particle with another constraint of the first.
    const Tiling& t = first();
    const int s0 = t.segment_begin[0], s1 = t.segment_begin[1], s2 = t.segment_begin[2];
    auto meet = [](const DistanceConstraint& x, const DistanceConstraint& y) {
        return x.a == y.a || x.a == y.b || x.b == y.a || x.b == y.b;
    };
    bool swapped = false;
    for (int j = s1; j < s2 && !swapped; ++j)
        for (int k = s0 + 1; k < s1 && !swapped; ++k)
            if (meet(p.constraints[k], p.constraints[j])) {
                std::swap(p.constraints[s0], p.constraints[j]);
                std::swap(p.order[s0], p.order[j]);
                swapped = true;
            }
    ASSERT_TRUE(swapped);
    expect_caught("twice");
}

TEST_F(BrokenTiling, AConstraintOutsideItsTile) {
    // Drop tile 1's last particle from its list, in the shifted tiling (which need not hold
    // every particle): its constraints there reach outside the tile.
    Csr& parts = p.tilings[1].particles;
    parts.entries.erase(parts.entries.begin() + parts.offsets[2] - 1);
    for (size_t k = 2; k < parts.offsets.size(); ++k) --parts.offsets[k];
    expect_caught("outside it");
}

TEST_F(BrokenTiling, ACoveringTilingMissingAParticle) {
    // The shifted tiling holds only the particles near the first one's borders.
    p.tilings[1].covers_all = true;
    expect_caught("is in no tile");
}

TEST_F(BrokenTiling, SegmentsNotCoveringThePass) {
    first().segment_begin.back() -= 1;
    expect_caught("segments are not a partition");
}

TEST_F(BrokenTiling, AnEmptySegment) {
    Tiling& t = first();
    t.segment_begin.insert(t.segment_begin.begin() + 1, t.segment_begin[1]);
    for (size_t k = 1; k < t.tile_segments.size(); ++k) ++t.tile_segments[k];
    expect_caught("is empty");
}

TEST_F(BrokenTiling, ATilingNoPassUses) {
    p.tilings.push_back(p.tilings[0]);
    expect_caught("used by 0 passes");
}

TEST_F(BrokenTiling, TilesOutOfOrderWithinAPass) {
    std::swap(first().tile_segments[1], first().tile_segments[2]);
    expect_caught("tile segments are not a partition");
}

}  // namespace
}  // namespace drape

namespace drape {
namespace {

// A 20 x 20 particle grid of 0.25 m cells whose right half lies `gap` m further along x (its
// rest positions only: the constraints keep their rest lengths), every coordinate exact.
ClothModel split_grid(float gap) {
    GridSpec s;
    s.nx = s.ny = 19;
    s.spacing = 0.25f;
    Result<ClothModel> made = build_grid(s);
    EXPECT_TRUE(made.ok()) << made.error();
    ClothModel m = made.take();
    for (int i = 0; i < m.num_particles(); ++i) {
        const int col = i % 20, row = i / 20;
        m.positions[i] = Vec3{col * 0.25f + (col >= 10 ? gap : 0.0f), 0.0f, row * 0.25f};
    }
    return m;
}

// The cells are counted into place where their box is small and sorted where it is sparse (a
// piece far from the rest): both give the same tiles in the same order.
TEST(Tiling, FarApartPiecesTileAsNearOnes) {
    const ClothModel near = split_grid(16.0f), far = split_grid(1048576.0f);  // 8 cells, 2^19 cells
    ASSERT_EQ(near.num_particles(), 400);
    for (int tile : {kMinTileSize, 8}) {
        const PassPlan a = tiled_plan(near, tile), b = tiled_plan(far, tile);
        EXPECT_EQ(check_plan(near, a), "");
        EXPECT_EQ(check_plan(far, b), "");
        EXPECT_EQ(a.order, b.order) << tile;
        ASSERT_EQ(a.tilings.size(), b.tilings.size());
        for (size_t g = 0; g < a.tilings.size(); ++g) {
            EXPECT_EQ(a.tilings[g].particles.entries, b.tilings[g].particles.entries) << tile << " " << g;
            EXPECT_EQ(a.tilings[g].particles.offsets, b.tilings[g].particles.offsets) << tile << " " << g;
            EXPECT_EQ(a.tilings[g].segment_begin, b.tilings[g].segment_begin) << tile << " " << g;
        }
        EXPECT_GT(a.tilings[0].num_tiles(), 2);  // both pieces cut into tiles
    }
}

}  // namespace
}  // namespace drape
