// The CUDA solver: the drape::Solver interface over device memory. Internal to the backend;
// the factory reaches it through cuda_backend.h.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "common/stage_plan.h"
#include "cuda/cuda_kernels.h"
#include "cuda/cuda_self_collision.h"
#include "cuda/cuda_tiled.h"
#include "cuda/cuda_util.h"
#include "drape/solver.h"

namespace drape {
namespace cuda {

/// Cloth size (particles) up to which Auto overlaps launches. Measured on an H100 (hybrid,
/// docs/CUDA_NOTES.md): graph-pdl 12 % faster at 10,201 particles, 2 % at 22,801, 31 % slower
/// at 40,401 and 11 % slower at 160,801; within +-6 % at 90,601, 251,001 and 4,004,001.
constexpr int kAutoPdlMaxParticles = 25000;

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
    /// Binds `device` and chooses how frames are issued (Auto resolved at load()).
    CudaSolver(int device, CudaVariant variant);
    ~CudaSolver() override = default;

    BackendInfo info() const override;
    void load(const ClothModel& model, const PassPlan& plan, const SimParams& params) override;
    /// Takes a torn cloth as load() then set_state() would, the tethers repaired from the old
    /// cloth's (repair_tethers, as the CPU backends do) where they outlast the tear.
    void load_torn(const ClothModel& model, const PassPlan& plan, const SimParams& params, const ParticleState& state,
                   const std::vector<int>& source, const std::vector<int>& changed) override;
    void set_plan(const PassPlan& plan) override;
    void set_params(const SimParams& params) override;
    void step(int frames) override;
    ParticleState get_state() const override;
    void set_state(const ParticleState& state) override;
    void get_positions(std::vector<Vec3>& out) const override;
    void get_normals(std::vector<Vec3>& out) const override;
    void set_particle(int index, Vec3 position, float inv_mass) override;
    void set_inputs(const FrameInputs& inputs) override;
    bool finite() const override;
    void save_checkpoint() override;
    void restore_checkpoint() override;
    StageTimes stage_times() const override;
    bool write_vertices_to_device(void* device_ptr) override;
    DeviceArrays device_arrays() override;

    /// The variant in use (Auto resolved).
    CudaVariant variant() const { return active_; }
    /// Self-collision list rebuilds since load() (synchronises).
    long long contact_rebuilds() const { return contacts_.rebuilds(); }

private:
    void load_unchecked(const ClothModel& model, const PassPlan& plan, const SimParams& params);
    void bind() const;
    void require_loaded(const char* what) const;
    void resolve_variant();
    void restage();
    void upload_inputs();
    void refresh_tethers();
    double frame_time(int f) const;  // the time frame f of this step starts at (moving colliders)
    void enqueue_frame(bool timed, bool pdl);
    void enqueue_stage(const StageOp& op, int substep, const DeviceView& d, cudaStream_t st, bool pdl) const;
    void step_launch(int frames);
    void step_graph(int frames);
    DeviceView view() const;

    DeviceBinding binding_;
    std::string device_name_;
    int sms_ = 0;
    CudaVariant requested_ = CudaVariant::Auto;
    CudaVariant active_ = CudaVariant::Graph;

    bool loaded_ = false;
    int np_ = 0;
    int nc_ = 0;
    SimParams params_;
    SubstepConsts consts_;
    AirConsts air_;           // from params_.air, the substep and the cloth's rest area
    double rest_area_ = 0.0;
    int mass_units_ = 0;  // ClothModel::mass_units, for the air's mass unit
    FrameInputs inputs_;      // host copy of what inputs_dev_ holds
    std::vector<Pass> passes_;
    StagePlan stages_;  // what a frame enqueues (common/stage_plan.h)

    Stream stream_;
    DeviceBuffer<float4> x_, prev_, v_;
    DeviceBuffer<Vec3> normals_;
    DeviceBuffer<JacobiTerm> g_;
    DeviceBuffer<float> rate_;
    DeviceBuffer<float4> ck_x_, ck_v_;  // checkpoint, device to device
    DeviceBuffer<Vec3> ck_normals_;
    bool ck_valid_ = false;
    DeviceBuffer<DistanceConstraint> cons_;
    DeviceBuffer<Triangle> tris_;
    DeviceBuffer<Vec3> tri_force_;     // air scratch, per triangle
    DeviceBuffer<DashpotSum> dashpot_;  // the drag's dashpot: chunk sums, then the shift
    DeviceBuffer<float4> inputs_dev_;  // [0] wind, [1] drag target, [2] drag anchor
    std::vector<Triangle> host_tris_;  // for normals of state set from the host
    DeviceBuffer<int32_t> vt_offsets_, vt_entries_;
    std::vector<DeviceBuffer<int32_t>> adj_offsets_, adj_entries_;
    CudaTilings tilings_;  // the plan's tiled passes
    mutable DeviceBuffer<int> flag_;

    GraphExec graph_;  // one frame, captured at the first step after load / set_plan / set_params
    int major_ = 0;    // compute capability
    Event start_, stop_;
    std::vector<Event> events_;                 // stage boundaries (Launch variant)
    std::vector<Stage> event_stage_;            // stage that starts at each event
    StageTimes times_;
    CudaContacts contacts_;  // self-collision and colliders

    // Tethers (common/tethers.h), rebuilt on the host at a step when the pins changed.
    std::vector<DistanceConstraint> host_cons_;  // the plan's constraints: the tethers' graph
    std::vector<float> host_w_;    // the inverse masses as set from the host
    bool host_w_valid_ = true;     // false after a checkpoint restore: read them back first
    std::vector<float> tether_w_;  // the inverse masses the tethers were built from
    bool tethers_stale_ = true;    // a new cloth or plan
    bool reach_stale_ = true;      // tethers were off: fit the reach
    HandedReach handed_;           // a reach set with the state (set_state), for the next fit
    Tethers tethers_;              // host copy of pins and rest distances (reach: on the device)
    DeviceBuffer<int32_t> tether_pin_;
    DeviceBuffer<float> tether_rest_, tether_reach_;
};

}  // namespace cuda
}  // namespace drape
