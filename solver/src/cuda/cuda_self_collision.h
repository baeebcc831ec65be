// Contacts of the CUDA backend after the constraint passes of each substep: self-collision
// through the spatial hash and the colliders, with the same per-item functions as the CPU
// backends (common/self_collision_math.h, common/collider_math.h), so the GPU gives the
// serial backend's bits. The rebuild decision stays on the device (a flag every hash kernel
// reads), so a frame needs no host round trip and can be captured in a CUDA graph.
#pragma once

#include <memory>
#include <vector>

#include "common/collider_frames.h"
#include "common/collider_math.h"
#include "common/self_collision_math.h"
#include "cuda/cuda_kernels.h"
#include "cuda/cuda_util.h"
#include "drape/model.h"
#include "drape/params.h"

namespace drape {
namespace cuda {

/// Self-collision and collider state of one cloth on the device.
class CudaContacts {
public:
    /// Uploads the rest shape (the model's rest positions) and applies the parameters.
    void load(const ClothModel& model, const SimParams& params);
    /// New switch, radius, friction or colliders (mesh SDFs re-uploaded only when they change).
    void set_params(const SimParams& params);
    /// The particle state was replaced: rebuild the lists in the next substep.
    void invalidate();
    /// True when enqueue() launches anything.
    bool active() const { return self_on_ || num_colliders_ > 0; }
    /// Enqueues substep `substep`'s contacts on `stream` (no synchronisation).
    void enqueue(const DeviceView& d, cudaStream_t stream, int substep) const;
    /// True when colliders hold particles (a Carry stage).
    bool carries() const { return !attached_.empty(); }
    /// The particles colliders hold (as of the last set_params).
    const std::vector<ColliderAttachment>& attached() const { return attached_; }
    /// Enqueues substep `substep`'s placing of the held particles (collider_frames.h).
    void enqueue_carry(const DeviceView& d, cudaStream_t stream, int substep) const;
    /// Before each frame's launches on `stream`: the moving colliders' items of the frame that
    /// starts at time t0 (s), computed on the host and copied in (nothing without motion).
    void begin_frame(double t0, cudaStream_t stream);
    /// Hash and list rebuilds since load() (synchronises; for tests and benchmarks).
    long long rebuilds() const;

private:
    const ColliderItem* substep_items(int substep) const;  // device: substep's items

    int np_ = 0;
    float model_radius_ = 0.0f;
    bool self_on_ = false;
    SelfConsts self_;
    int scan_blocks_ = 0;

    DeviceBuffer<Vec3> rest_;
    DeviceBuffer<float4> built_, out_;
    DeviceBuffer<int32_t> cells_, bucket_of_, counts_, starts_, cursor_, entries_, list_, list_count_, block_sums_;
    DeviceBuffer<int32_t> entry_cells_;
    DeviceBuffer<float4> entry_x_;
    DeviceBuffer<int32_t> box_;        // DisplacementBox keys since the last rebuild
    mutable DeviceBuffer<int> flags_;  // [0] rebuild forced, [1] rebuilds so far

    int num_colliders_ = 0;
    float reach_ = 0.0f;
    float friction_ = 0.0f;
    float lift_ = 0.0f;  // ColliderView::lift
    DeviceBuffer<ColliderItem> items_;
    ColliderFrames frames_;                    // host: the items per substep where colliders move
    DeviceBuffer<ColliderItem> frame_items_;   // the frame's items, substep by substep (moving)
    std::vector<Vec3> start_;                  // where the particles start (attachments' choice)
    std::vector<ColliderAttachment> attached_;
    DeviceBuffer<ColliderAttachment> attached_dev_;
    DeviceBuffer<float> sdf_;
    std::vector<std::shared_ptr<const ColliderMesh>> meshes_;  // what sdf_ holds (kept alive)
};

}  // namespace cuda
}  // namespace drape
