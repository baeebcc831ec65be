// The CUDA solver: the drape::Solver interface over device memory. Internal to the backend;
// the factory reaches it through cuda_backend.h.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "cuda/cuda_kernels.h"
#include "cuda/cuda_self_collision.h"
#include "cuda/cuda_util.h"
#include "drape/solver.h"

namespace drape {
namespace cuda {

/// How a frame is issued to the GPU (docs/CUDA_NOTES.md has each one's measurements).
enum class Variant {
    Launch,      ///< one launch per stage, velocity its own kernel; per-stage CUDA event timings
    Graph,       ///< the same launches captured once per plan as a CUDA graph of one frame
    GraphFold,   ///< graph, with the velocity update folded into the next substep's integrate
    GraphPdl,    ///< graph-fold with programmatic dependent launches (sm_90): launch gaps overlap
    Persistent,  ///< whole frames in one (cooperative) persistent kernel with barriers
    Cluster,     ///< whole frames in one thread-block cluster, particles in shared memory (sm_90)
    Auto,        ///< chosen by cloth size at load()
};
/// "launch", "graph", "graph-fold", "graph-pdl", "persistent", "cluster", "auto".
const char* to_string(Variant v);
/// Parses a variant name; false when unknown.
bool parse_variant(const std::string& name, Variant* out);

/// Size limit (particles) up to which Auto picks the persistent kernel.
constexpr int kAutoPersistentMaxParticles = 65536;

/// Makes `device` current on construction (first member, so the stream and events that
/// follow are created on it).
struct DeviceBinding {
    /// Selects the device; throws for an invalid ordinal.
    explicit DeviceBinding(int d) : device(d) { CUDA_CHECK(cudaSetDevice(d)); }
    int device;  ///< the ordinal
};

/// drape::Solver on one CUDA device.
class CudaSolver final : public Solver {
public:
    /// Binds `device`; `variant` (Auto = by size) and persistent grid size (0 = by size).
    CudaSolver(int device, Variant variant, int persistent_blocks);
    ~CudaSolver() override = default;

    BackendInfo info() const override;
    void load(const ClothModel& model, const PassPlan& plan, const SimParams& params) override;
    void set_plan(const PassPlan& plan) override;
    void set_params(const SimParams& params) override;
    void step(int frames) override;
    ParticleState get_state() const override;
    void set_state(const ParticleState& state) override;
    void get_positions(std::vector<Vec3>& out) const override;
    void get_normals(std::vector<Vec3>& out) const override;
    void set_particle(int index, Vec3 position, float inv_mass) override;
    bool finite() const override;
    StageTimes stage_times() const override;
    bool write_vertices_to_device(void* device_ptr) override;

    /// The variant in use (Auto resolved).
    Variant variant() const { return active_; }
    /// Blocks of the persistent kernel (when that variant is active).
    int persistent_blocks() const { return persistent_blocks_; }
    /// Self-collision list rebuilds since load() (synchronises).
    long long contact_rebuilds() const { return contacts_.rebuilds(); }

private:
    void load_unchecked(const ClothModel& model, const PassPlan& plan, const SimParams& params);
    void bind() const;
    void require_loaded(const char* what) const;
    void resolve_variant();
    void enqueue_frame(bool fold, bool timed, bool pdl);
    void step_launch(int frames);
    void step_graph(int frames);
    void step_resident(int frames);  // persistent and cluster variants: one launch for all frames
    DeviceView view() const;

    DeviceBinding binding_;
    std::string device_name_;
    int sms_ = 0;
    Variant requested_ = Variant::Auto;
    Variant active_ = Variant::Launch;
    int blocks_request_ = 0;
    int persistent_blocks_ = 1;
    ClusterConfig cluster_;

    bool loaded_ = false;
    int np_ = 0;
    int nc_ = 0;
    SimParams params_;
    SubstepConsts consts_;
    std::vector<Pass> passes_;

    Stream stream_;
    DeviceBuffer<float4> x_, prev_, v_;
    DeviceBuffer<Vec3> normals_, g_;
    DeviceBuffer<DistanceConstraint> cons_;
    DeviceBuffer<Triangle> tris_;
    std::vector<Triangle> host_tris_;  // for normals of state set from the host
    DeviceBuffer<int32_t> vt_offsets_, vt_entries_;
    std::vector<DeviceBuffer<int32_t>> adj_offsets_, adj_entries_;
    DeviceBuffer<DevicePass> device_passes_;
    mutable DeviceBuffer<int> flag_;

    GraphExec graph_;
    Variant graph_variant_ = Variant::Auto;  // what the captured graph was built for
    int major_ = 0;                          // compute capability
    Event start_, stop_;
    std::vector<Event> events_;                 // stage boundaries (Launch variant)
    std::vector<Stage> event_stage_;            // stage that starts at each event
    StageTimes times_;
    CudaContacts contacts_;                     // self-collision and colliders
    std::string variant_note_;                  // why the variant differs from the request
};

}  // namespace cuda
}  // namespace drape
