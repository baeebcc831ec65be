// Scenes where a cloth meets itself, shared by the collision tests and the collision study:
// a cloth dropped edge-first onto the ground (it piles up in folds), two cloths falling onto
// each other, and a cloth draped over the sphere down to the ground.
#pragma once

#include <cmath>
#include <string>

#include "drape/params.h"
#include "drape/scene.h"

namespace drape {
namespace scenes {

/// An n x n grid of `spacing` cells standing upright (in the x-y plane) with its lower edge
/// at `bottom`, waved along z so it buckles into folds as it lands (with pile_params()).
inline ClothModel standing_cloth(int n, float spacing, float bottom) {
    GridSpec g;
    g.nx = g.ny = n;
    g.spacing = spacing;
    Result<ClothModel> r = build_grid(g);
    ClothModel m = r.take();
    const float half = 0.5f * spacing * static_cast<float>(n);
    for (Vec3& p : m.positions) {
        const float up = p.z + half;  // 0 .. side
        p = Vec3{p.x, bottom + up, 0.1f * std::sin(up * 9.0f) * std::cos(p.x * 5.0f)};
    }
    m.name = "standing grid";
    return m;
}

/// Ground only, and a soft cloth (bending 1e-2, shear 1e-3 m/N): a stiff one stands up or
/// falls over flat instead of crumpling into a pile.
inline SimParams pile_params(bool self_collision) {
    SimParams p;
    p.sphere = false;
    p.compliance[static_cast<int>(ConstraintType::Shear)] = 1e-3f;
    p.compliance[static_cast<int>(ConstraintType::Bending)] = 1e-2f;
    p.self_collision = self_collision;
    return p;
}

/// The same soft cloth on the sphere, with friction 0.3: at the seed's 0.01 the cloth slides
/// off the sphere within 200 frames and lies flat, so nothing would settle on it.
inline SimParams sphere_params(bool self_collision) {
    SimParams p = pile_params(self_collision);
    p.sphere = true;
    p.friction = 0.3f;
    return p;
}

/// Appends cloth b to cloth a (indices shifted): one model of two separate cloths.
inline ClothModel merge(ClothModel a, const ClothModel& b) {
    const int off = a.num_particles();
    a.positions.insert(a.positions.end(), b.positions.begin(), b.positions.end());
    a.inv_mass.insert(a.inv_mass.end(), b.inv_mass.begin(), b.inv_mass.end());
    for (DistanceConstraint c : b.constraints) {
        c.a += off;
        c.b += off;
        a.constraints.push_back(c);
    }
    for (Triangle t : b.triangles) {
        for (int& v : t.v) v += off;
        a.triangles.push_back(t);
    }
    a.name += " + " + b.name;
    return a;
}

/// Two flat n x n cloths, the upper turned 45 degrees about y, falling onto each other.
inline ClothModel two_cloths(int n, float spacing, float low, float high) {
    GridSpec g;
    g.nx = g.ny = n;
    g.spacing = spacing;
    g.height = low;
    ClothModel a = build_grid(g).take();
    g.height = high;
    ClothModel b = build_grid(g).take();
    const float c = std::sqrt(0.5f);
    for (Vec3& p : b.positions) p = Vec3{c * (p.x - p.z), p.y, c * (p.x + p.z)};
    return merge(std::move(a), b);
}

/// A cloth of `side` metres in n x n cells over the sphere, wide enough that its corners
/// fold onto the ground.
inline ClothModel sphere_drape(int n, float side) {
    GridSpec g;
    g.nx = g.ny = n;
    g.spacing = side / static_cast<float>(n);
    g.height = 2.1f;
    return build_grid(g).take();
}

/// The folded scene of the shot goldens: a 1 m cloth (40 x 40 cells) folded twice, 8 cm
/// between its three layers, soft in bending so it stays folded, dropped onto the ground.
inline SceneDesc folded_scene(bool self_collision, int n = 40) {
    SceneDesc d;
    d.grid.nx = d.grid.ny = n;
    d.grid.spacing = 1.0f / static_cast<float>(n);
    d.fold.folds = 2;
    d.fold.gap = 0.08f;
    d.params.sphere = false;
    d.params.compliance[static_cast<int>(ConstraintType::Bending)] = 1e-2f;
    d.params.self_collision = self_collision;
    return d;
}

}  // namespace scenes
}  // namespace drape
