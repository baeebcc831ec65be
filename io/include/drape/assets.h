// Where drape's own assets are (cloth meshes, collider meshes, example scenes): the one lookup
// the viewer's panels and the commands use, from any working directory and from the build tree.
#pragma once

#include <string>
#include <vector>

namespace drape {

/// The subfolders an assets folder must hold to count as one: a partial copy (a build that
/// copied meshes/ and scenes/ but not colliders/) would list scenes whose colliders are missing.
const std::vector<std::string>& asset_subfolders();

/// The first of `candidates` that is a folder holding every asset_subfolders() entry; "" when
/// none is.
std::string first_asset_dir(const std::vector<std::string>& candidates);

/// Where drape looks for its assets, in order: $DRAPE_ASSETS when set; next to the executable
/// (<exe dir>/assets, which the build makes); <exe dir>/../share/drape (an install); the source
/// tree's assets/ (compiled in, for a build run from anywhere).
std::vector<std::string> asset_dir_candidates();

/// first_asset_dir(asset_dir_candidates()): drape's assets folder, or "" when none is complete.
std::string find_asset_dir();

}  // namespace drape
