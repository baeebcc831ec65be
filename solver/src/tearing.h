// Tearing: stretch constraints strained past a threshold split the cloth at one of their ends.
//
// A stretch constraint (a, b) strained past the threshold ((l - l0) / l0 > strain) splits the
// particle a along the plane through it across the constraint (normal x_b - x_a): a's
// triangles on b's side (those holding b, or whose centroid lies past the plane) go to one
// side, the others to the other, and each edge-connected group of one side around a gets its
// own copy of a. The crack so runs across the pull, as cloth tears, and the constraint no
// longer holds a's far side: the copy on b's side follows b. Where a's triangles all lie on
// one side (a corner of the cloth, a particle already split open that way), b is tried the
// same way; where neither splits, nothing happens.
//
// Every frame boundary the candidates are taken most strained first (equal strains in index
// order), and a particle splits at most once per call, its copies then wait for the next call:
// the result depends only on the positions and the model, so it is the same on every backend
// and thread count.
//
// Copies keep the position, velocity and rest position of the particle they come from and
// share its mass equally (each copy's inverse mass is k times, k the copies), so the total mass
// and the momentum are kept. Constraints at a split particle are moved onto its copies: one
// along a triangle edge is kept for every pair of copies that still share a triangle (an edge
// on the tear is on both of its sides), any other (shear, bending) for the first pair of copies
// that still share a neighbour, and dropped where none do (it spanned the tear).
#pragma once

#include <vector>

#include "drape/coloring.h"
#include "drape/model.h"

namespace drape {

/// What one tear did to a cloth.
struct TearResult {
    ClothModel model;         ///< the torn cloth (particles appended after the old ones)
    /// Per particle of the torn cloth: the old particle it comes from (old ones: themselves).
    std::vector<int> source;
    /// Per old particle: how many particles it became (1 where it did not split).
    std::vector<int> copies;
    /// Per constraint of the torn cloth: the old constraint it comes from (ascending; an edge
    /// on the cut comes twice, its first copy first).
    std::vector<int> origin;
    /// Particles of the torn cloth whose constraints the tear may have changed (ascending): the
    /// ends of every constraint at a split particle or a neighbour of one, before and after.
    /// Constraints between two others are as they were (what repair_tethers relies on).
    std::vector<int> changed;
    int splits = 0;           ///< particles split (0: nothing changed, `model` is empty)
};

/// Splits the cloth at the stretch constraints strained past `strain` at positions `x` (one
/// per particle of `model`). `strain` <= 0 tears nothing.
TearResult tear_cloth(const ClothModel& model, const std::vector<Vec3>& x, float strain);

/// Values per old particle (positions, velocities) carried to the torn cloth's particles: each
/// copy gets its source's value.
template <class T>
std::vector<T> carry(const std::vector<T>& values, const TearResult& tear) {
    std::vector<T> out(tear.source.size());
    for (size_t i = 0; i < out.size(); ++i) out[i] = values[tear.source[i]];
    return out;
}

/// The coloring of the torn cloth from the old cloth's, without coloring it again: a constraint
/// keeps its origin's color (no two of those share a particle: they shared it before the cut),
/// the second copy of an edge on the cut takes the lowest color free at both its ends, and
/// colors left empty go. Fails (empty color list) where more than 64 colors would be needed;
/// then the caller colors anew (color_constraints).
Coloring carry_coloring(const Coloring& old, const TearResult& tear);

/// The triangles per particle (vertex_triangles) of a torn cloth with triangles `tris` from
/// those of the cloth before the tear (`old`; the triangles are the same ones, in the same
/// order, re-pointed at the copies), `source` per particle its old one: a particle that did not
/// split keeps its row, a split one and its copies take the triangles of the old row that hold
/// them. Equal to vertex_triangles of the torn cloth, at the cost of a copy.
Csr torn_vertex_triangles(const Csr& old, const std::vector<Triangle>& tris, const std::vector<int>& source);

/// Inverse masses carried to the torn cloth: a particle split into k copies gives each k times
/// its inverse mass (a k-th of its mass; pinned ones stay 0).
std::vector<float> carry_inverse_masses(const std::vector<float>& inv_mass, const TearResult& tear);

}  // namespace drape
