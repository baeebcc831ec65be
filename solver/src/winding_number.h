// The generalized winding number of a triangle soup (Jacobson, Kavan and Sorkine-Hornung 2013,
// "Robust Inside-Outside Segmentation using Generalized Winding Numbers"): the signed solid
// angle the triangles subtend at a point over 4 pi. It is 1 inside and 0 outside a closed,
// outward-oriented surface, and degrades gracefully where the surface has holes, several
// pieces or overlaps, so "inside" is w >= 0.5. The fast evaluation is the hierarchical one of
// Barill, Dickson, Schmidt, Levin and Jacobson 2018 ("Fast Winding Numbers for Soups and
// Clouds"): a bounding-volume tree whose far nodes count as one dipole (their area-weighted
// normal at their area-weighted centre), summed exactly near the point.
#pragma once

#include <array>
#include <vector>

#include "dvec3.h"

namespace drape {

/// Signed solid angle of triangle abc seen from p, in steradians (Van Oosterom and Strackee
/// 1983): positive when its normal (b - a) x (c - a) points away from p.
double triangle_solid_angle(D3 p, D3 a, D3 b, D3 c);

/// Winding numbers of a fixed triangle soup (copied; zero-area triangles add nothing).
class WindingNumber {
public:
    /// Indexes the triangles; `beta` is the far-field ratio (tunables.h kWindingBeta).
    explicit WindingNumber(std::vector<std::array<D3, 3>> triangles, double beta);
    /// The exact sum over every triangle (Jacobson et al.): O(triangles) per point.
    double exact(D3 p) const;
    /// The hierarchical approximation (Barill et al.): exact within beta radii of a node.
    double fast(D3 p) const;

private:
    struct Node {
        D3 centre;         // area-weighted centroid of the node's triangles
        D3 area_normal;    // sum of the triangles' area vectors (1/2 (b - a) x (c - a))
        double radius = 0;  // farthest triangle vertex from `centre`
        int left = -1, right = -1;  // children, or -1 for a leaf
        int first = 0, count = 0;   // leaf: tri_[first .. first + count)
    };
    int build(int first, int count);
    std::vector<std::array<D3, 3>> tri_;
    std::vector<Node> nodes_;
    double beta_;
};

}  // namespace drape
