#include "common/tile_chain.h"

#include <algorithm>
#include <stdexcept>
#include <string>

namespace drape {

namespace {

void check_run(const PassPlan& plan, const std::vector<int>& tilings, int np) {
    if (tilings.empty()) throw std::invalid_argument("tile chain: no passes");
    // back is packed into the 7 bits above the tile: at most a period of passes.
    if (tilings.size() >= 128) throw std::invalid_argument("tile chain: too many passes in a period");
    for (int t : tilings) {
        if (t < 0 || t >= static_cast<int>(plan.tilings.size()))
            throw std::invalid_argument("tile chain: tiling " + std::to_string(t) + " out of range");
        const Tiling& tiling = plan.tilings[t];
        if (tiling.num_tiles() >= (1 << kTileWaitTileBits)) throw std::invalid_argument("tile chain: too many tiles");
        for (int32_t q : tiling.particles.entries)
            if (q < 0 || q >= np) throw std::invalid_argument("tile chain: particle out of range");
    }
}

}  // namespace

// The run's period twice over, each particle's last writer tracked: the first period's waits
// reach only within it, the second's are those of every later period (the pattern repeats).
TileChain make_tile_chain(const PassPlan& plan, const std::vector<int>& tilings, int np) {
    check_run(plan, tilings, np);
    TileChain chain;
    chain.tilings = tilings;
    chain.blocks.assign(1, 0);
    for (int t : tilings) chain.blocks.push_back(chain.blocks.back() + plan.tilings[t].num_tiles());
    const int passes = chain.passes();
    std::vector<int> last_pass(static_cast<size_t>(np), -1), last_tile(static_cast<size_t>(np), -1);
    std::vector<int32_t> row;
    for (int j = 0; j < 2 * passes; ++j) {
        Csr& waits = chain.waits[j < passes ? 0 : 1];
        if (waits.offsets.empty()) waits.offsets.push_back(0);
        const Tiling& tiling = plan.tilings[tilings[j % passes]];
        for (int tile = 0; tile < tiling.num_tiles(); ++tile) {
            row.clear();
            const int p0 = tiling.particles.offsets[tile], p1 = tiling.particles.offsets[tile + 1];
            for (int e = p0; e < p1; ++e) {
                const int q = tiling.particles.entries[e];
                if (last_pass[q] >= 0) row.push_back(pack_wait(TileWait{j - last_pass[q], last_tile[q]}));
            }
            std::sort(row.begin(), row.end());
            row.erase(std::unique(row.begin(), row.end()), row.end());
            waits.entries.insert(waits.entries.end(), row.begin(), row.end());
            waits.offsets.push_back(static_cast<int32_t>(waits.entries.size()));
            for (int e = p0; e < p1; ++e) {  // tiles of a pass share no particle: update at once
                last_pass[tiling.particles.entries[e]] = j;
                last_tile[tiling.particles.entries[e]] = tile;
            }
        }
    }
    return chain;
}

}  // namespace drape
