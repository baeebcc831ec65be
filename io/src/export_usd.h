// The USD stage FrameExporter writes: a .usda text layer (the format is Pixar's own, and small
// enough that a writer needs no library; the tests read it back with Pixar's usd-core). Points
// samples stream into the stage as frames come; normals samples into a temporary file that is
// appended at finish(), when the start and end times are patched into the header.
#pragma once

#include <cstdio>
#include <string>
#include <vector>

#include "drape/atomic_file.h"
#include "drape/export.h"

namespace drape {

/// The stage's solids under /World: "Sphere" and "Ground" (when on), then "Colliders", an Xform
/// holding each collider as a Sphere, Cube, Capsule or Mesh prim named by collider_name
/// (usd_colliders.cpp).
std::string usd_solids(const ClothModel& model, const SimParams& params);

/// The stage being written.
struct FrameExporter::Usd {
    /// Starts the stage for `path` (file.ok() says whether it could be opened).
    Usd(const std::string& path, const ClothModel& model, const SimParams& params);
    /// Closes the normals file.
    ~Usd();
    /// Not copyable.
    Usd(const Usd&) = delete;
    /// Not copyable.
    Usd& operator=(const Usd&) = delete;
    /// Adds one time sample of points, normals and extent.
    Status add_frame(long long frame, const std::vector<Vec3>& x, const std::vector<Vec3>& n);
    /// Closes the samples, writes the colliders, sets the time range and renames into place.
    Status finish(long long first, long long last);

    AtomicFile file;                ///< the stage (points samples streamed in)
    std::FILE* normals = nullptr;   ///< normals samples until finish()
    std::string extents;            ///< extent samples (two points a frame)
    long start_at = -1;             ///< offset of the start time's blanks in the header
    long end_at = -1;               ///< offset of the end time's blanks
    const ClothModel& model;        ///< topology (owned by the FrameExporter)
    SimParams params;               ///< frame rate and colliders
};

}  // namespace drape
