// Taking a simulation's frames away: an OBJ sequence (one file per exported frame, named so that
// Blender's and Houdini's sequence imports find them, and the colliders in one more file) and a
// USD stage (one .usda text file: the cloth as a Mesh with time-sampled points, normals and
// extent; the sphere, the ground and every collider as prims). `drape run` and the viewer's export both write through FrameExporter.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "drape/model.h"
#include "drape/params.h"
#include "drape/result.h"

namespace drape {

/// Where a run's frames go.
struct ExportSpec {
    std::string obj_dir;   ///< "" = none; else frame f goes to <obj_dir>/obj_frame_name(f)
    std::string usd_path;  ///< "" = none; else a .usda stage
    int every = 1;         ///< frames every, 2 every, ... are exported (>= 1)
    /// True when anything is exported.
    bool any() const { return !obj_dir.empty() || !usd_path.empty(); }
};

/// Checks an export before anything runs, creating nothing: `every` >= 1; the OBJ folder and the
/// USD stage's folder exist or can be made (check_output_folder); the USD path ends in .usda and
/// can be written. Fails with one line naming the option's value.
Status check_export(const ExportSpec& spec);

/// The OBJ file of frame `frame` in a sequence: cloth_0042.obj (at least 4 digits, as Houdini's
/// $F4 and Blender's #### write them; more when the frame needs them).
std::string obj_frame_name(long long frame);

/// The file of an OBJ export's folder that holds the scene's solids (scene_surfaces: the sphere,
/// the ground and every collider), one OBJ object ("o Box_2") each, written once: they do not move.
constexpr const char* kObjSolidsFile = "colliders.obj";

/// Writes one Wavefront OBJ atomically: `comment` as a # line, then positions (v), vertex
/// normals (vn) and the triangles (f a//a b//b c//c), floats in their shortest exact form.
Status write_obj(const std::string& path, const ClothModel& model, const std::vector<Vec3>& x,
                 const std::vector<Vec3>& normals, const std::string& comment);

/// Writes the exported frames of one cloth as they are simulated.
class FrameExporter {
public:
    /// Opens the outputs: makes the OBJ folder (and writes kObjSolidsFile into it when the scene
    /// has a sphere, ground or collider) and the stage's, starts the USD stage in a temporary
    /// file beside its target. `params` gives the frame rate and the colliders.
    static Result<std::unique_ptr<FrameExporter>> open(const ExportSpec& spec, const ClothModel& model,
                                                       const SimParams& params);
    /// Without finish() the temporary stage is removed (OBJ files already written stay).
    ~FrameExporter();
    /// Not copyable.
    FrameExporter(const FrameExporter&) = delete;
    /// Not copyable.
    FrameExporter& operator=(const FrameExporter&) = delete;

    /// True for the frames the spec exports (multiples of every, from it on).
    bool wants(long long frame) const { return frame >= spec_.every && frame % spec_.every == 0; }
    /// Writes frame `frame` (increasing from call to call) with positions `x`.
    Status write(long long frame, const std::vector<Vec3>& x);
    /// Completes the USD stage (start and end time = the first and last frame written) and
    /// renames it into place.
    Status finish();
    /// Frames written so far.
    int frames_written() const { return frames_; }
    /// The first and last frame written (0 when none).
    long long first_frame() const { return first_; }
    /// The last frame written (0 when none).
    long long last_frame() const { return last_; }

private:
    struct Usd;  ///< the stage being written (usd_export.cpp)
    FrameExporter(const ExportSpec& spec, const ClothModel& model, const SimParams& params);
    ExportSpec spec_;
    ClothModel model_;  ///< the cloth's triangles, rest positions and name (no constraints)
    SimParams params_;
    std::unique_ptr<Usd> usd_;
    int frames_ = 0;
    long long first_ = 0;
    long long last_ = 0;
};

/// Frames per second of a frame step: 1 / frame_dt, rounded to a whole number when within
/// 1e-4 of one (float 1/60 is 59.9999976 frames per second; the files say 60).
double frames_per_second(float frame_dt);

}  // namespace drape
