// What a collider mesh's surface is made of (pieces, open and non-manifold edges, orientation)
// and the orientation repair the winding number needs: found and reported, never refused.
#pragma once

#include <string>
#include <vector>

#include "drape/math.h"
#include "drape/model.h"

namespace drape {

/// The surface's make-up, as found by orient_surface.
struct SurfaceReport {
    int components = 0;              ///< pieces joined through edges of exactly two faces
    int open_components = 0;         ///< pieces with an edge in one of their faces only
    long long open_edges = 0;        ///< edges of one face
    long long nonmanifold_edges = 0;  ///< edges of more than two faces
    long long turned_faces = 0;      ///< faces reversed to agree with their piece's outside
    long long conflicts = 0;         ///< edges no orientation agrees on (a one-sided piece)
    std::vector<int> component;      ///< per triangle: its piece (0-based)
    std::vector<char> open;          ///< per piece: 1 when open
};

/// Finds the pieces and edges of `triangles` and turns every piece to one orientation, its
/// outside (positive signed volume about its centre) away from the normals' back: a closed
/// piece ends counter-clockwise from outside whatever the input's winding.
SurfaceReport orient_surface(const std::vector<Vec3>& vertices, std::vector<Triangle>& triangles);

/// One line for the warnings list ("" for one closed, consistently oriented piece): what was
/// found and how it is treated. `sheets`: open pieces that enclose nothing (two-sided).
std::string describe_surface(const SurfaceReport& report, int sheets);

}  // namespace drape
