// Cloth from a Wavefront OBJ triangle mesh (any mesh, not only grids).
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "drape/model.h"
#include "drape/result.h"
#include "drape/cloth_spec.h"
#include "drape/tunables.h"

namespace drape {

/// How a mesh is turned into a cloth and placed in the scene.
struct MeshOptions {
    float width = 1.0f;    ///< scaled so its larger horizontal extent is this wide (m); <= 0 keeps size
    float height = 2.2f;   ///< its lowest point is placed at this y (m), centred over the origin in x-z
    bool stretch = true;   ///< one constraint per unique edge
    bool bending = true;   ///< one per interior edge, between the two opposite vertices
    /// Pins::TopCorners pins the two ends of the mesh's top edge: the highest vertices (largest
    /// y) if the mesh stands up, else, for a mesh lying flat, the edge with the smallest z (as
    /// for grids); of those, the ones with the smallest and the largest x.
    Pins pins = Pins::None;
    /// Largest vertex count accepted (after welding); times kObjBytesPerParticle, the largest
    /// file read. Only tests lower it.
    long long max_particles = kMaxParticles;
};

/// A polygon soup as read from a file: positions and faces (0-based vertex indices, >= 3 each).
struct PolygonMesh {
    std::vector<Vec3> vertices;            ///< positions as in the file
    std::vector<std::vector<int>> faces;   ///< polygons, in file order
};

/// Loads, welds, triangulates and validates an OBJ file and builds its constraints. Warnings
/// (degenerate or duplicate faces, non-manifold edges: skipped or repaired) go to `warnings`.
/// Fails with a clear message for a missing/empty/unreadable file, no triangles, non-finite
/// coordinates, out-of-range indices, more than options.max_particles vertices or a file larger
/// than options.max_particles * kObjBytesPerParticle bytes. Out of memory throws std::bad_alloc.
Result<ClothModel> load_obj_cloth(const std::string& path, const MeshOptions& options,
                                  std::vector<std::string>* warnings = nullptr);

/// Reads an OBJ file into a polygon soup (parse_obj). Only a regular file is read (a pipe, a
/// device or a directory is refused before it is opened), and at most `max_bytes` of it.
/// Fails with a message naming the file and why (missing, a symbolic link loop, unreadable...).
Result<PolygonMesh> read_obj(const std::string& path, std::vector<std::string>* warnings = nullptr,
                             long long max_bytes = kMaxParticles * kObjBytesPerParticle);

/// Parses OBJ text (tinyobjloader), checking first what the loader does not: no NUL byte,
/// every coordinate a finite float (the loader reads "nan" as 0), every face corner a well
/// formed index naming an existing vertex (the loader wraps 99999999999), at most 255 corners.
/// Lines end at LF, CRLF or CR; '#' starts a comment anywhere; a UTF-8 byte-order mark is
/// skipped; faces of 1 or 2 corners are skipped with a warning. Messages start with `name`,
/// name the line and quote what they echo from the text (printable, cut short).
Result<PolygonMesh> parse_obj(std::string_view text, const std::string& name,
                              std::vector<std::string>* warnings = nullptr);

/// The cloth of a polygon soup: welds equal positions, drops unused vertices, triangulates
/// (quads along the shorter diagonal, larger polygons as fans), skips degenerate and duplicate
/// triangles and those that would put a third triangle on an edge, orients the triangles
/// consistently, places the mesh (see MeshOptions), gives each vertex a third of its
/// triangles' area as mass (normalised to a mean of 1, like grids) and builds the constraints:
/// stretch per unique edge, then bending per interior edge, each in order of first appearance.
/// A bending pair that is already an edge or another edge's bending pair is not repeated (around
/// a valence-4 vertex two interior edges share their opposite pair; a duplicate would only
/// double that constraint's weight in Jacobi).
Result<ClothModel> build_mesh_cloth(const PolygonMesh& mesh, const MeshOptions& options,
                                    std::vector<std::string>* warnings = nullptr);

/// The .obj files directly in `dir`, sorted by name (empty if the folder is missing).
std::vector<std::string> list_mesh_files(const std::string& dir);

}  // namespace drape
