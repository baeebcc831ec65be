// The chained variant's waits (solver/src/common/tile_chain.h): every tile of a run of tiled
// passes waits for exactly the tiles that last touched its particles, found here by looking
// back pass by pass instead of tracking each particle's last writer; and a schedule that
// follows the waits in any order touches every particle in the passes' order.
#include <gtest/gtest.h>

#include <algorithm>
#include <random>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

#include "common/tile_chain.h"
#include "drape/coloring.h"
#include "drape/mesh.h"
#include "drape/plan.h"
#include "test_helpers.h"

namespace drape {
namespace {

PassPlan tiled_plan(const ClothModel& m, int tile_size) {
    return make_plan(m, color_constraints(m), SolveMode::Tiled, 0.0f, tile_size);
}

std::vector<int> tiled_run(const PassPlan& p) {
    std::vector<int> run;
    for (const Pass& pass : p.passes)
        if (pass.tiled()) run.push_back(pass.tiling);
    return run;
}

// Per tiling, each particle's tile (-1: none).
std::vector<std::vector<int>> tile_of(const PassPlan& p, int np) {
    std::vector<std::vector<int>> out;
    for (const Tiling& t : p.tilings) {
        std::vector<int> of(static_cast<size_t>(np), -1);
        for (int tile = 0; tile < t.num_tiles(); ++tile)
            for (int e = t.particles.offsets[tile]; e < t.particles.offsets[tile + 1]; ++e) of[t.particles.entries[e]] = tile;
        out.push_back(of);
    }
    return out;
}

// The waits of pass j (of a run repeated) and `tile`, looking back pass by pass.
std::set<int32_t> looked_back(const PassPlan& p, const std::vector<int>& run, const std::vector<std::vector<int>>& of,
                              int j, int tile) {
    std::set<int32_t> out;
    const Tiling& t = p.tilings[run[j % run.size()]];
    for (int e = t.particles.offsets[tile]; e < t.particles.offsets[tile + 1]; ++e)
        for (int back = 1; back <= j; ++back) {
            const int other = of[run[(j - back) % run.size()]][t.particles.entries[e]];
            if (other < 0) continue;
            out.insert(pack_wait(TileWait{back, other}));
            break;
        }
    return out;
}

void expect_waits_look_back(const ClothModel& m, int tile_size) {
    const PassPlan p = tiled_plan(m, tile_size);
    const std::vector<int> run = tiled_run(p);
    if (run.size() < 2) return;  // one tiled pass (a small mesh in one tile): nothing to chain
    const TileChain chain = make_tile_chain(p, run, m.num_particles());
    const auto of = tile_of(p, m.num_particles());
    const std::string what = m.name + " tile " + std::to_string(tile_size);
    for (int period = 0; period < 2; ++period) {
        const Csr& w = chain.waits[period];
        ASSERT_EQ(w.offsets.size(), static_cast<size_t>(chain.period_blocks()) + 1) << what;
        for (int q = 0; q < chain.passes(); ++q)
            for (int tile = 0; tile < p.tilings[run[q]].num_tiles(); ++tile) {
                const int b = chain.blocks[q] + tile;
                const std::set<int32_t> got(w.entries.begin() + w.offsets[b], w.entries.begin() + w.offsets[b + 1]);
                EXPECT_EQ(got, looked_back(p, run, of, period * chain.passes() + q, tile))
                    << what << " period " << period << " pass " << q << " tile " << tile;
            }
    }
}

TEST(TileChain, EveryTileWaitsForTheLastTilesOfItsParticles) {
    const ClothModel grid = test::grid(40, 33);
    ASSERT_GE(tiled_run(tiled_plan(grid, 7)).size(), 2u);
    for (int t : {kMinTileSize, 7, 16}) expect_waits_look_back(grid, t);
    for (const char* dir : {"/meshes", "/meshes/stress"})
        for (const std::string& path : list_mesh_files(std::string(DRAPE_ASSETS_DIR) + dir)) {
            Result<ClothModel> r = load_obj_cloth(path, MeshOptions{}, nullptr);
            ASSERT_TRUE(r.ok()) << path << ": " << r.error();
            expect_waits_look_back(r.value(), 4);
        }
}

// Three periods run in a random order that follows the waits (a tile runs only once every tile
// it waits for has run): every particle is touched in the order of the passes.
TEST(TileChain, AnyScheduleThatFollowsTheWaitsKeepsEachParticlesOrder) {
    const ClothModel m = test::grid(30, 30);
    const PassPlan p = tiled_plan(m, 8);
    const std::vector<int> run = tiled_run(p);
    const TileChain chain = make_tile_chain(p, run, m.num_particles());
    const int periods = 3, blocks = periods * chain.period_blocks();
    std::vector<char> done(static_cast<size_t>(blocks), 0);
    std::vector<int> last(static_cast<size_t>(m.num_particles()), -1);  // pass index of its last touch
    std::mt19937 rng(7);
    for (int ran = 0; ran < blocks; ++ran) {
        std::vector<int> ready;
        for (int g = 0; g < blocks && ready.size() < 64; ++g) {
            if (done[g]) continue;
            const int period = g / chain.period_blocks(), r = g % chain.period_blocks();
            const int q = static_cast<int>(std::upper_bound(chain.blocks.begin(), chain.blocks.end(), r) - chain.blocks.begin()) - 1;
            const Csr& w = chain.waits[period == 0 ? 0 : 1];
            bool ok = true;
            for (int e = w.offsets[r]; e < w.offsets[r + 1] && ok; ++e) {
                const TileWait tw = unpack_wait(w.entries[e]);
                const int j = period * chain.passes() + q - tw.back;
                ok = done[(j / chain.passes()) * chain.period_blocks() + chain.blocks[j % chain.passes()] + tw.tile] != 0;
            }
            if (ok) ready.push_back(g);
        }
        ASSERT_FALSE(ready.empty()) << "no tile can run: the waits form a cycle";
        const int g = ready[std::uniform_int_distribution<size_t>(0, ready.size() - 1)(rng)];
        const int period = g / chain.period_blocks(), r = g % chain.period_blocks();
        const int q = static_cast<int>(std::upper_bound(chain.blocks.begin(), chain.blocks.end(), r) - chain.blocks.begin()) - 1;
        const int j = period * chain.passes() + q;
        const Tiling& t = p.tilings[run[q]];
        const int tile = r - chain.blocks[q];
        for (int e = t.particles.offsets[tile]; e < t.particles.offsets[tile + 1]; ++e) {
            int& l = last[t.particles.entries[e]];
            ASSERT_LT(l, j) << "particle " << t.particles.entries[e] << " touched out of order";
            l = j;
        }
        done[g] = 1;
    }
}

TEST(TileChain, RefusesWhatItCannotChain) {
    const ClothModel m = test::grid(12, 12);
    const PassPlan p = tiled_plan(m, 4);
    EXPECT_THROW(make_tile_chain(p, {}, m.num_particles()), std::invalid_argument);
    EXPECT_THROW(make_tile_chain(p, {0, static_cast<int>(p.tilings.size())}, m.num_particles()), std::invalid_argument);
    EXPECT_THROW(make_tile_chain(p, {0, 1}, 3), std::invalid_argument);  // particles beyond the cloth
    EXPECT_EQ(unpack_wait(pack_wait(TileWait{3, 12345})).back, 3);
    EXPECT_EQ(unpack_wait(pack_wait(TileWait{3, 12345})).tile, 12345);
}

}  // namespace
}  // namespace drape
