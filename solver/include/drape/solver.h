// drape solver interface.
//
// Design
// ------
// A cloth is a constraint graph (model.h): particles with inverse masses and distance
// constraints between pairs of them. One frame is `substeps` repetitions of
//
//     integrate   v += g dt; p = x; x += v dt      (pinned particles, w = 0, stay put)
//                 then the colliders resolved before the solve (the scene's sphere and
//                 ground, drape/scene_colliders.h): blend toward p by the friction, project out
//     solve       the passes of the PassPlan, in order
//     contacts    when on: self-collision (spatial hash, collision.h) and the colliders
//     velocity    back onto those colliders where the solve pulled a particle through
//                 it, then v = (x - p) / dt
//
// followed by vertex normals for rendering. XPBD with one iteration per substep: the
// multiplier starts at 0 every substep, so dlambda = -C / (w_a + w_b + alpha / dt^2) and no
// lambda needs to be stored.
//
// The hard part is solving constraints in parallel. Two constraints that share a particle
// race when both move it. The PassPlan (plan.h) is the answer, and it is data, not code:
//   - an independent pass holds one color of the greedy coloring (coloring.h); no two of
//     its constraints share a particle, so every thread may write its two particles
//     directly: a parallel Gauss-Seidel pass, deterministic for any thread count;
//   - a dependent (Jacobi) pass computes every constraint's correction from the same
//     positions; every particle i takes a rate r_i = omega / b_i (b_i bounds how much its
//     constraints overlap), every constraint scales its correction by min(r_a, r_b) for both
//     ends, then every particle *gathers* its scaled moves in a fixed order (a CSR adjacency,
//     ascending) and adds their sum (constraint_math.h, above JacobiTerm). No float atomics
//     anywhere, so the sum, and the result, does not depend on threads or scheduling.
// Jacobi, coloring and hybrid are three plans; switching mode swaps the plan and keeps the
// particles' state. The per-constraint and per-particle formulas live once, in
// src/common/constraint_math.h, which every backend includes (CUDA as __device__ code).
//
// Where the substep is: src/common/stage_plan.cpp. make_stage_plan() turns the plan and the
// parameters into the list above as data (StageOp: the stage's kind, its range of
// constraints, and where a CPU team needs barriers), and every backend walks that one list;
// a new stage is one StageKind, one line there and one case in each executor. The velocity
// update of a substep is folded into the next substep's integrate (one sweep over the
// particles instead of two) and the frame's last one runs before the normals: the list says
// so once (StageOp::fold_velocity).
//
// Backends are executors of the list, siblings behind this interface. `serial` and `omp` are
// one CPU executor (src/cpu/cpu_solver.cpp) over the vector kernels (src/cpu/cpu_kernels.h:
// Google Highway, the SIMD target picked at run time, 16 or 8 constraints of one color per
// instruction), on one thread or on a team of OpenMP threads: one parallel region per frame,
// a barrier only where the list puts one, passes too small to share run by one thread, and by
// default a thread count picked frame by frame from measured times, so a busy machine does
// not stall it. `cuda` (src/cuda/cuda_frame.cpp) walks the list into launches, issued one
// by one or as a CUDA graph (SolverOptions::cuda_variant). The kernels do every float
// operation of the scalar formulas in the same order, so every backend, SIMD target, thread
// count and variant gives the bits of the plain loops of the definition, which live on as the
// test oracle (tests/oracle/reference_solver.h).
//
// create_solver() returns a solver or an error message (e.g. no CUDA device), never throws
// for an unavailable backend. The solver knows nothing of windows or GL: where a renderer
// wants vertices on the GPU it hands the solver a device pointer to write to.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "drape/model.h"
#include "drape/params.h"
#include "drape/plan.h"
#include "drape/result.h"

namespace drape {

/// Stages of a frame, for timing (in the order they run in a substep).
enum class Stage {
    Integrate = 0,     ///< integrate + collisions
    SolveColored = 1,  ///< all independent passes
    SolveJacobi = 2,   ///< all dependent passes
    Velocity = 3,      ///< v = (x - p) / dt
    Normals = 4,       ///< vertex normals, once per frame
    Collision = 5,     ///< self-collision and colliders, after the passes (before velocity)
    Forces = 6,        ///< the air and the drag's attachment after integrate, the tethers after the passes (when on)
    Count = 7,
};
/// Name of a stage ("integrate", "colored", "jacobi", "velocity", "normals", "collision", "forces").
const char* to_string(Stage s);

/// Milliseconds spent per stage over the last step() call (0 where a backend fuses stages:
/// then the fused time is reported under the first of them and `fused` says so).
struct StageTimes {
    double ms[static_cast<int>(Stage::Count)] = {};  ///< per stage
    double total_ms = 0.0;  ///< wall time of the whole step() call
    bool fused = false;     ///< stages were not timed separately
};

/// The state that moves across backends.
struct ParticleState {
    std::vector<Vec3> x;         ///< positions
    std::vector<Vec3> v;         ///< velocities
    std::vector<float> inv_mass;  ///< current inverse masses (pins and drags included)
    /// Per particle: how far its tether may reach now (common/tethers.h, Tethers::reach), where
    /// the solver's tethers stand for these pins; empty otherwise. A solver given a state with it
    /// (a backend switch, a restore) takes it for tethers of the same pins, so the run goes on
    /// with the bits it had; without it (or with other pins) the reach is fitted to the positions.
    std::vector<float> tether_reach;
};

/// What drives the cloth from outside in the next step(), set between steps: the air's
/// velocity (used where SimParams::air is on) and the mouse drag's attachment.
struct FrameInputs {
    Vec3 wind{0.0f, 0.0f, 0.0f};  ///< air velocity (m/s) over the whole step
    int attached = -1;            ///< particle pulled toward `anchor` (SimParams::drag_compliance); -1 none
    Vec3 target{0.0f, 0.0f, 0.0f};  ///< where the drag goes (m): the mouse's point
    /// Where the attachment pulls at the start of the next step (m). Each substep it moves
    /// toward `target` by at most SimParams::drag_speed times the substep (drag_anchor_step),
    /// and the solver keeps it moving between steps; anchor = target pulls at the target at once.
    Vec3 anchor{0.0f, 0.0f, 0.0f};
    /// Time at the start of the next step()'s first frame (s since the start): where moving
    /// colliders are (collider_pose). step() moves it on by its frames.
    double time = 0.0;
};

/// What the backend is and where it runs.
struct BackendInfo {
    std::string name;    ///< "serial", "omp" or "cuda"
    std::string device;  ///< CPU model or GPU name
    int threads = 1;     ///< CPU threads used (GPU: multiprocessors)
};

/// How the cuda backend issues a frame (docs/CUDA_NOTES.md has the measurements). All run the
/// same launches in the same order, so all give the same bits.
enum class CudaVariant {
    Auto,      ///< chosen at load(): GraphPdl for small cloths on sm_90, else Graph
    Launch,    ///< every stage launched from the host, CUDA events between stages (per-stage times)
    Graph,     ///< the frame's launches captured once per plan and parameters, one graph launch a frame
    GraphPdl,  ///< the graph with programmatic dependent launches (sm_90): launch gaps overlap
};
/// "auto", "launch", "graph", "graph-pdl": the names --cuda-variant takes.
const char* to_string(CudaVariant v);
/// Every variant's name, in that order.
const std::vector<std::string>& cuda_variant_names();
/// The variant of a to_string() name; fails naming the choices.
Result<CudaVariant> parse_cuda_variant(const std::string& name);

/// A CPU backend's own particle arrays (model order, one Vec3 per particle), for reading and
/// writing in place between steps: what the Python module's positions / velocities views are.
/// x and v are what every step starts from, so writes to them are seen by the next step. They
/// stay where they are for the solver's life (load() of a cloth of the same size, set_state()
/// and the checkpoints copy into them), so a view taken once stays valid.
struct HostArrays {
    Vec3* x = nullptr;              ///< positions (m)
    Vec3* v = nullptr;              ///< velocities (m/s)
    const Vec3* normals = nullptr;  ///< vertex normals as of the last step (or set_state)
    int n = 0;                      ///< particles
};

/// A GPU backend's particle arrays in device memory, for sharing without a copy (DLPack,
/// __cuda_array_interface__). Positions and velocities are float4 per particle (x y z, then the
/// inverse mass for positions, 0 for velocities), normals 3 floats. The solver's work on `stream`
/// is finished when step() returns; writes by others must be finished before the next step().
/// The buffers stay where they are for the solver's life, as HostArrays'.
struct DeviceArrays {
    float* x = nullptr;              ///< positions: 4 floats per particle
    float* v = nullptr;              ///< velocities: 4 floats per particle
    const float* normals = nullptr;  ///< vertex normals: 3 floats per particle
    int n = 0;                       ///< particles
    int device = -1;                 ///< CUDA device ordinal
    void* stream = nullptr;          ///< the cudaStream_t the solver runs on
};

/// Options for creating a solver.
struct SolverOptions {
    /// omp: threads to use; 0 = automatic: up to all cores, fewer while measured frames say
    /// fewer are faster (a busy machine).
    int threads = 0;
    int device = 0;  ///< cuda: device ordinal
    CudaVariant cuda_variant = CudaVariant::Auto;  ///< cuda: how frames are issued (others ignore it)
};

/// A solver backend: owns the particle state of one cloth and advances it.
class Solver {
public:
    virtual ~Solver() = default;

    /// Name, device and thread count.
    virtual BackendInfo info() const = 0;
    /// Takes the topology and plan, sets x to the model's start positions, v to 0, masses to the model's.
    virtual void load(const ClothModel& model, const PassPlan& plan, const SimParams& params) = 0;
    /// Takes a torn cloth (tearing): what load() then set_state(state) leave, the state carried
    /// to the new particles. `source` per particle its particle before the tear (old ones keep
    /// their index), `changed` the particles whose constraints the tear changed: a backend may
    /// carry what the tear left alone (the CPU ones repair the tethers, repair_tethers) instead
    /// of making it anew, with the same bits.
    virtual void load_torn(const ClothModel& model, const PassPlan& plan, const SimParams& params,
                           const ParticleState& state, const std::vector<int>& source,
                           const std::vector<int>& changed) {
        (void)source;
        (void)changed;
        load(model, plan, params);
        set_state(state);
    }
    /// Replaces the pass plan (same model); the particle state is kept.
    virtual void set_plan(const PassPlan& plan) = 0;
    /// Replaces the parameters; the particle state is kept.
    virtual void set_params(const SimParams& params) = 0;
    /// Advances `frames` frames (each: all substeps, then normals). Returns when done.
    virtual void step(int frames) = 0;
    /// Copies the particle state out.
    virtual ParticleState get_state() const = 0;
    /// Replaces the particle state (sizes must match the loaded model).
    virtual void set_state(const ParticleState& state) = 0;
    /// Copies the current positions out.
    virtual void get_positions(std::vector<Vec3>& out) const = 0;
    /// Copies the current vertex normals (as of the last step) out.
    virtual void get_normals(std::vector<Vec3>& out) const = 0;
    /// Sets one particle's position and inverse mass now (pin, unpin, drag); velocity is zeroed.
    virtual void set_particle(int index, Vec3 position, float inv_mass) = 0;
    /// Replaces the inputs of the next steps (kept until replaced; load() clears them). An
    /// attached index out of range throws std::out_of_range.
    virtual void set_inputs(const FrameInputs& inputs) = 0;
    /// False when any position or velocity is NaN or infinite.
    virtual bool finite() const = 0;
    /// Copies the particle state (positions, velocities, masses, normals) aside inside the
    /// solver, without leaving its device; Simulation takes one before every frame.
    virtual void save_checkpoint() = 0;
    /// Returns to the state of the last save_checkpoint() (none yet: nothing changes).
    virtual void restore_checkpoint() = 0;
    /// Per-stage times of the last step().
    virtual StageTimes stage_times() const = 0;
    /// GPU backends: writes positions and normals interleaved (x y z nx ny nz, floats) into
    /// device memory at `device_ptr` (e.g. a mapped GL buffer) and returns true. CPU backends
    /// return false: the caller uploads from get_positions()/get_normals() instead.
    virtual bool write_vertices_to_device(void* device_ptr) { (void)device_ptr; return false; }
    /// CPU backends: their particle arrays (HostArrays). Others: all null.
    virtual HostArrays host_arrays() { return {}; }
    /// GPU backends: their device arrays (DeviceArrays). Others: all null.
    virtual DeviceArrays device_arrays() { return {}; }
};

/// Every backend drape knows, whether built here or not: "serial", "omp", "cuda".
const std::vector<std::string>& backend_names();
/// Backends compiled into this build, in preference order ("cuda" first where built).
std::vector<std::string> compiled_backends();
/// Backends that can run here now (cuda only with a usable device).
std::vector<std::string> available_backends();
/// "cuda" where usable, else "omp" (with `reason` saying why cuda is not used).
std::string auto_backend(std::string* reason = nullptr);
/// Creates "serial", "omp" or "cuda"; fails with a clear message (unknown name, not compiled
/// in, no usable device).
Result<std::unique_ptr<Solver>> create_solver(const std::string& backend,
                                              const SolverOptions& options = {});

}  // namespace drape
