// Long-range attachments (tethers; Kim, Chentanez and Mueller-Fischer 2012, "Long Range
// Attachments - A Method to Simulate Inextensible Clothing in Computer Games"): every particle
// that can reach a pin keeps within its rest distance of its nearest pin. The pin has inverse
// mass 0, so only the particle moves, and every particle is independent of every other: one
// loop over particles, no coloring, the same bits on any thread count and on the GPU.
//
// The rest distance is geodesic: the shortest path from the pin over the rest shape's
// constraint graph (Dijkstra over rest lengths), not the straight line. On a flat cloth both
// agree; on a disc pinned at two corners, or a cloth whose rest shape is curved or folded, the
// straight line is shorter than the cloth between the two points, and a tether of that length
// would pull the cloth tighter than its rest shape allows (a disc's rim would be dragged across
// its middle). The graph distance is never shorter than the cloth's own rest distance along any
// path, so a tether never asks for more than the constraints themselves do.
//
// A tether made on a cloth that is already stretched (tethers switched on live, a pin added by
// Ctrl+click) starts as long as its particle's distance to the pin
// and tightens as the particle comes closer, down to the rest distance: it never pulls a
// particle in by more than the cloth's own motion brought it, so no such action snaps the
// cloth toward its pins (a position jump in one substep is a velocity, energy the user did
// not give). On a cloth at rest the reach is the rest distance from the start.
#pragma once

#include <cstdint>
#include <utility>
#include <vector>

#include "drape/math.h"
#include "drape/model.h"

namespace drape {

/// The constraint graph the tethers' Dijkstra runs on: per particle its arcs sorted by
/// neighbour, (neighbour, rest length), a pair joined by several constraints at its shortest.
/// A row need not follow the one before it: a repair appends the rows it makes again.
struct TetherGraph {
    std::vector<int32_t> begin;                    ///< per particle: its first arc in `edges`
    std::vector<int32_t> end;                      ///< per particle: one past its last arc
    std::vector<std::pair<int32_t, float>> edges;  ///< the rows' arcs (and rows left behind)
};

/// Each particle's tether: the pin it is bound to and how far from it it may go.
struct Tethers {
    std::vector<int32_t> pin;  ///< per particle: its nearest pin, -1 for none (a pin, or no pin reachable)
    std::vector<float> rest;   ///< per particle: geodesic rest distance to the pin times 1 + kTetherSlack (m)
    /// Per particle: how far from its pin it may be now (m), >= rest: the rest distance, or
    /// longer where the tether was made on a stretched cloth (tether_reach); the Tether stage
    /// shortens it toward rest as the particle comes closer (tether_position).
    std::vector<float> reach;
    int count = 0;             ///< particles with a tether
    /// The Dijkstra's labels, kept so a tear can repair the tethers rather than build them
    /// again (repair_tethers): per particle its geodesic distance to its pin (m, -1 where no pin
    /// is reachable) and that pin (a pin: itself, or a pin at distance 0 with a smaller index).
    std::vector<double> dist;
    std::vector<int32_t> from;
    /// The graph the labels were settled on, kept so a tear's repair patches the rows of the
    /// particles it changed instead of making the whole cloth's again (empty: made anew).
    TetherGraph graph;
};

/// The tethers of `num_particles` particles with inverse masses `inv_mass` (pins: 0) over the
/// graph of `constraints` and their rest lengths: a multi-source Dijkstra from every pin, ties
/// broken deterministically (the smaller distance, then the smaller pin index, then the
/// smaller particle index first), so the result depends on neither the constraints' order nor
/// the plan. Rest distances are the geodesic ones times (1 + kTetherSlack), reaches equal
/// to them (tether_reach makes them fit a state). Host only (tethers.cpp).
Tethers build_tethers(int num_particles, const std::vector<DistanceConstraint>& constraints,
                      const std::vector<float>& inv_mass);

/// The tethers of a torn cloth from those of the cloth before the tear, equal to build_tethers
/// on the torn cloth (same pins, rests, labels and count; reaches equal to rests): `old` built
/// on the old cloth with the pins the torn one carries, `source` per particle of the torn cloth
/// its old particle (old ones keep their index, copies are appended), `changed` the particles
/// whose constraints the tear changed (moved, duplicated, dropped or re-pointed). Labels are
/// carried to the copies, the ones no longer held up by an unchanged path from their pin are
/// cleared, and a Dijkstra from the changed particles and the cleared ones' edge settles them:
/// the work is that of the particles whose pin or distance may change, not of the cloth. The
/// graph of `old` is patched in place (its rows of the changed particles made again): move
/// `old` in where it is not needed after.
Tethers repair_tethers(Tethers old, const std::vector<int>& source, const std::vector<int>& changed,
                       const std::vector<DistanceConstraint>& constraints, const std::vector<float>& inv_mass);

/// Whether tethers built from the inverse masses `built_w` still stand for the cloth torn from
/// one with inverse masses `w` into particles from `source` (per torn particle its old one) with
/// inverse masses `torn_w`: the pins are the ones they were built for, and every torn particle
/// is a pin exactly where its source was one (a pin's copies are pins). Then repair_tethers may
/// carry them to the torn cloth; else they are built anew.
bool tethers_outlast_tear(const std::vector<float>& built_w, const std::vector<float>& w,
                          const std::vector<float>& torn_w, const std::vector<int>& source);

/// Sets every tether's reach to its rest distance or, where longer, its particle's current
/// distance to its pin in `x`: a tether made now pulls nothing in. Host, every backend.
void tether_reach(Tethers& t, const std::vector<Vec3>& x);

/// A reach handed over with a state (ParticleState::tether_reach), kept by a solver's set_state
/// until its tethers are next fitted, with the inverse masses of that state.
struct HandedReach {
    std::vector<float> reach;  ///< per particle; empty: none handed over
    std::vector<float> w;      ///< the inverse masses it was taken with

    /// Keeps a state's reach (`state_reach`, with the state's inverse masses) where it has one
    /// per particle of `n`, else none; true when it kept one (the reach is then to be fitted).
    bool keep(const std::vector<float>& state_reach, const std::vector<float>& state_w, size_t n) {
        *this = HandedReach{};
        if (state_reach.size() != n) return false;
        reach = state_reach;
        w = state_w;
        return true;
    }
    /// True while one waits to be fitted; `out` gets it where it still stands for the pins of
    /// `now_w` (a state read before the next step hands it on).
    bool pending(const std::vector<float>& now_w, std::vector<float>& out) const;
};

/// Fits the reach of `t`, built from the inverse masses `built_w`: the handed-over one where it
/// was taken with the same pins (the run goes on with the bits it had), else tether_reach's
/// fit to `x`. Uses `handed` up.
void settle_reach(Tethers& t, const std::vector<Vec3>& x, const std::vector<float>& built_w, HandedReach& handed);

/// True when the set of pinned particles (inverse mass 0) differs between `a` and `b`.
bool pins_differ(const std::vector<float>& a, const std::vector<float>& b);

/// The tether, unilateral: a particle at `x` farther than `reach` from its pin at `pin` moves
/// onto the sphere of that radius about the pin, along the line to the pin. Within it, it stays
/// exactly where it is, and a reach longer than `rest` tightens to the particle's distance (not
/// below `rest`), so slack taken at creation is given back as the cloth comes in.
DRAPE_HD Vec3 tether_position(Vec3 x, Vec3 pin, float rest, float& reach) {
    const Vec3 d = x - pin;
    const float len = length(d);
    if (len > reach) return pin + d * (reach / len);  // len > reach >= 0: a positive divisor
    if (reach > rest) reach = len > rest ? len : rest;
    return x;
}

}  // namespace drape
