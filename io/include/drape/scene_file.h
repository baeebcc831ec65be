// Scene files: a SceneDesc as JSON (comments allowed), so a scene can be kept, shared, edited
// and replayed. Every key is one entry of one table (scene_file.cpp); a key the file leaves out
// keeps the base scene's value. Keys, in file order:
//   cloth.grid [NX, NY] | cloth.mesh "file.obj" (relative to the scene file), cloth.spacing (m),
//   cloth.height (m), cloth.mesh_width (m), cloth.pins "none" | "corners" | [i, j, ...] (particle
//   indices of the built cloth), cloth.folds,
//   cloth.fold_gap (m), cloth.copies, cloth.copy_offset [x, y, z] (m), cloth.copy_turn (degrees),
//   sphere.on, sphere.center [x, y, z], sphere.radius, ground.on, colliders [...], gravity [x, y, z],
//   compliance.stretch / shear / bending (m/N), contact.friction, contact.thickness (m),
//   contact.self_collision, contact.collision_radius (m, or "auto"), step.frame_dt (s),
//   step.substeps, solve.mode, solve.backend, solve.jacobi_scale, solve.hybrid_fraction,
//   solve.tile_size.
// colliders is an array of objects, each a "type" and that type's fields (absent ones keep
// Collider's defaults): sphere center, radius; box center, half_extents, rotation (degrees about
// x, y, z); capsule a, b, radius; mesh file (an OBJ, relative to the scene file), center (where
// the file's origin goes), rotation, scale; any of them a "motion" and an "attach"
// (io/src/scene_motion.h). The key replaces the base's colliders.
#pragma once

#include <string>
#include <vector>

#include <nlohmann/json_fwd.hpp>

#include "drape/result.h"
#include "drape/scene.h"

namespace drape {

/// Largest scene file read (bytes): a complete one is under 1 kB; a larger file is not one.
constexpr long long kMaxSceneFileBytes = 1 << 20;

/// Deepest nesting of objects and arrays read in a scene file: a scene has 4 levels (the file,
/// a group such as "sphere" or the colliders list, a collider, an array such as its centre). Copying and freeing a JSON value
/// recurses per level: a 1 MB file of nested brackets overflowed the stack.
constexpr int kMaxSceneFileNesting = 16;

/// Reads a scene file's text over `base`. Fails with one line naming the key for: text that is
/// not JSON or nested deeper than kMaxSceneFileNesting, an unknown or repeated key, a value of
/// the wrong type, both cloth.grid and cloth.mesh, or a value the scene refuses (validate_scene,
/// as for the command line); what it echoes of the text is escaped and cut short. Mesh paths
/// are kept as written. `keys` (optional) receives the keys the file set.
Result<SceneDesc> parse_scene_file(const std::string& text, const SceneDesc& base = SceneDesc(),
                                   std::vector<std::string>* keys = nullptr);

/// parse_scene_file on a document already read (the Python module's dicts): the same keys,
/// checks and messages; the text's own checks (JSON syntax, repeated keys, nesting) are the
/// caller's.
Result<SceneDesc> scene_from_json(const nlohmann::json& doc, const SceneDesc& base = SceneDesc(),
                                  std::vector<std::string>* keys = nullptr);

/// A document read as every command reads a scene file given without options: over
/// SceneDesc(), and, when it names no cloth (neither cloth.grid nor cloth.mesh), over
/// default_grid(its solve.backend), at its cloth.spacing if it sets one. `note` (optional)
/// gets default_grid's note, or "" when the document names the cloth or its spacing.
Result<SceneDesc> scene_from_json_defaulted(const nlohmann::json& doc, std::string* note = nullptr);

/// load_scene_file the same way: the scene `drape run --scene FILE` runs without options.
Result<SceneDesc> load_scene_file_defaulted(const std::string& path, std::string* note = nullptr);

/// Reads the scene file at `path` (a regular file of at most kMaxSceneFileBytes) with
/// parse_scene_file; a relative cloth.mesh or collider file is taken relative to the file's
/// folder. Messages start with the path. Reads no mesh (build_cloth, load_colliders do).
Result<SceneDesc> load_scene_file(const std::string& path, const SceneDesc& base = SceneDesc(),
                                  std::vector<std::string>* keys = nullptr);

/// The scene as a scene file's text, every key written (a grid's or a mesh's cloth keys), floats
/// in their shortest exact form: parse_scene_file gives back the same scene bit for bit (a mesh
/// collider as its file: the mesh itself is read again by load_colliders; one made without a
/// file is written with an empty one, which parse_scene_file refuses). The cloth's and the
/// collider meshes' paths are written relative to `folder` when given, else absolute; a path
/// that is not UTF-8 has U+FFFD in place of its invalid bytes (JSON text holds only UTF-8).
std::string write_scene_file(const SceneDesc& scene, const std::string& folder = "");

/// Writes write_scene_file(scene, path's folder) to `path` atomically; fails when the cloth's or
/// a collider's mesh path is not UTF-8 (the file could not name it).
Status save_scene_file(const std::string& path, const SceneDesc& scene);

/// The .json files directly in `dir`, sorted by name (empty if the folder is missing).
std::vector<std::string> list_scene_files(const std::string& dir);

/// Every key a scene file may hold, in file order.
std::vector<std::string> scene_file_keys();

}  // namespace drape
