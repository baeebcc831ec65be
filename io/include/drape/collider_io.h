// Collider meshes from Wavefront OBJ files (drape_io: the solver itself reads no files).
#pragma once

#include <string>
#include <vector>

#include "drape/collision.h"
#include "drape/mesh.h"
#include "drape/result.h"

namespace drape {

/// Reads an OBJ file (read_obj: finite coordinates, indices in range, the line of any
/// problem) and builds a collider mesh from it (build_collider_mesh: closed surface, SDF
/// within its size limit). Messages start with the path; repairs go to `warnings`.
Result<ColliderMesh> load_obj_collider(const std::string& path, const ColliderMeshOptions& options = {},
                                       std::vector<std::string>* warnings = nullptr);

}  // namespace drape
