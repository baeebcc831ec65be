// Simulation: the backend-independent owner of a cloth run. Holds the model, coloring, pass
// plan and parameters; drives one Solver; switches mode (new plan, same state) and backend
// (state moved across); implements pin / drag on top of Solver::set_particle. The CLI, the
// viewer and the screenshot tests all go through this class.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "drape/coloring.h"
#include "drape/model.h"
#include "drape/params.h"
#include "drape/pick.h"
#include "drape/plan.h"
#include "drape/result.h"
#include "drape/solver.h"

namespace drape {

/// The one line for a cloth that does not fit in memory: its size and about how much it needs
/// (the message of the OutOfMemory that building or creating it throws).
std::string out_of_memory_message(long long particles, long long constraints);

/// A cloth, its solver and the interaction state.
struct TearResult;  // src/tearing.h

class Simulation {
public:
    /// Defined where TearResult is complete.
    ~Simulation();
    /// Colors the model, builds the plan for `mode` (Auto: the backend's, resolve_mode) and loads
    /// it into a new `backend` solver.
    /// A negative hybrid fraction or a tile size of 0 take the defaults (tunables.h).
    /// Out of host memory throws OutOfMemory (drape/out_of_memory.h) naming the cloth's size.
    static Result<std::unique_ptr<Simulation>> create(ClothModel model, const SimParams& params,
                                                      const std::string& backend, SolveMode mode,
                                                      const SolverOptions& options = {},
                                                      float hybrid_fraction = -1.0f, int tile_size = 0);

    /// Advances frames one at a time (the dragged particle is held each frame). As soon as a
    /// frame leaves the state non-finite it is undone (the state of the frame before is kept,
    /// so nothing shows or writes NaN) and step fails naming that frame, the mode and the
    /// backend; the caller stops or resets.
    Status step(int frames = 1);
    /// Back to the model's start positions, zero velocity, model masses; drag released.
    void reset();
    /// The particle state now (positions, velocities, inverse masses with pins but without the
    /// drag): what restore() takes back, e.g. to replay from a recorded frame.
    ParticleState state() const;
    /// Continues from a state() taken at frame `frame` of this cloth: the drag is released,
    /// the state and its pins set, the frame counter set. Fails (nothing changed) when the
    /// sizes do not match the cloth.
    Status restore(const ParticleState& state, long long frame);

    /// Current mode.
    SolveMode mode() const { return plan_.mode; }
    /// Switches the solve mode (new plan, state kept); Auto takes the backend's (resolve_mode).
    void set_mode(SolveMode mode);
    /// Hybrid threshold (fraction of all constraints); rebuilds the plan if hybrid.
    void set_hybrid_fraction(float fraction);
    /// Current hybrid threshold.
    float hybrid_fraction() const { return hybrid_fraction_; }
    /// Tile side of the tiled mode (particles, [kMinTileSize, kMaxTileSize]; others ignored);
    /// rebuilds the plan if tiled.
    void set_tile_size(int tile_size);
    /// Current tile side.
    int tile_size() const { return tile_size_; }
    /// Switches backend, moving the current state across. On failure the old one stays.
    Status set_backend(const std::string& backend, const SolverOptions& options = {});
    /// Replaces the parameters (validated; on error nothing changes).
    Status set_params(const SimParams& params);

    /// Pins (inverse mass 0) or unpins (model mass) one particle.
    void set_pinned(int particle, bool pinned);
    /// set_pinned for many particles at once (the positions read once, not once per particle).
    void set_pinned(const std::vector<int>& particles, bool pinned);
    /// Current inverse masses, pins included (0 = pinned), the drag not.
    const std::vector<float>& inv_masses() const { return inv_mass_; }
    /// Picks the particle under the ray and holds it at the hit depth. False on a miss. A free
    /// particle is held by a compliant attachment to the target (SimParams::drag_compliance;
    /// it keeps its mass), a pinned one is moved with the target (and stays pinned).
    bool grab(const Ray& ray);
    /// Moves the held particle to the ray's point at the grab depth.
    void drag(const Ray& ray);
    /// Holds `particle` where it is (as grab() does for the particle under a ray): it follows
    /// drag_to() until release(). False (nothing held) for an index out of range.
    bool grab_particle(int particle);
    /// Moves the held particle to `target`, bounded as drag() bounds a ray's point (within the
    /// scene's box grown by its size, outside the sphere and above the ground). A NaN target
    /// is ignored.
    void drag_to(Vec3 target);
    /// Releases the held particle: the attachment goes, its velocity stays (a particle held as a
    /// pin is pinned where it is).
    void release();
    /// Held particle or -1.
    int grabbed() const { return grabbed_; }
    /// Where the held particle is dragged to (bounded as drag_to() says); meaningless when none is held.
    Vec3 drag_target() const { return grab_target_; }
    /// Where the attachment pulls now: the drag's anchor, which follows drag_target() at most
    /// SimParams::drag_speed fast (a free particle's drag; meaningless when none is held).
    Vec3 drag_anchor() const { return inputs_.anchor; }

    /// Moves collider `index` by hand toward placing its centre (a capsule's: mid a-b) at
    /// `center`: each frame it goes at most kMaxColliderDragSpeed * frame_dt along the straight
    /// line there, the frame's start and end poses handed to the solver as a motion, so the
    /// contacts see its velocity and friction carries what rests on it. params() shows where it
    /// has got to. A later call changes where it goes; set_params(), reset() and restore() stop
    /// it where it is. False (nothing changes) for an index out of range, a centre not finite
    /// or beyond the scene's bounds, and a collider that moves by itself or holds particles
    /// (their place in its frame is chosen where it starts: set_params() places those).
    bool move_collider(int index, Vec3 center);
    /// Where collider `index` is being moved to by move_collider (where it is when it is not).
    Vec3 collider_goal(int index) const;
    /// Binds `particles` to collider `index`'s frame where they are now (ColliderAttach::Listed,
    /// added to those it lists): from the next frame they go where their point of the collider
    /// goes, pinned (inverse mass 0) while held. A collider holding particles by a region of a
    /// scene file keeps those and holds these too only where it lists. Fails (nothing changes)
    /// for a collider out of range, one with a Box or Within region, or a particle out of range.
    Status attach_particles(int index, const std::vector<int>& particles);

    /// The model (initial state and topology).
    const ClothModel& model() const { return model_; }
    /// The coloring of all constraints.
    const Coloring& coloring() const { return coloring_; }
    /// The current plan.
    const PassPlan& plan() const { return plan_; }
    /// Current parameters.
    const SimParams& params() const { return params_; }
    /// Largest particle valence.
    int max_valence() const { return max_valence_; }
    /// The solver.
    Solver& solver() { return *solver_; }
    /// The solver.
    const Solver& solver() const { return *solver_; }
    /// Frames simulated since create/reset.
    long long frame() const { return frame_; }
    /// Simulated time (s): frame() frames of the frame step; where moving colliders are now.
    double time() const { return static_cast<double>(frame_) * params_.frame_dt; }
    /// Current positions (copied from the solver).
    std::vector<Vec3> positions() const;
    /// Changes whenever the particles and triangles do (a tear, a reset of a torn cloth): a
    /// renderer holding the triangle list re-reads model() when it differs from the one it drew.
    int topology_version() const { return topology_version_; }
    /// Particles split by tearing since create/reset (SimParams::tear_strain).
    long long torn_particles() const { return torn_particles_; }
    /// A tear was found at the end of the last frame (SimParams::tear_strain) and waits to be
    /// applied: step() applies it before the next frame, so when it is applied changes nothing.
    bool tear_pending() const { return pending_tear_ != nullptr; }
    /// Applies the pending tear now (nothing pending: nothing happens): the torn model, its
    /// coloring and plan, the solver reloaded with the state carried over bit for bit. A caller
    /// that reads model() or plan() while another thread steps (the viewer) calls this between
    /// batches itself, so the topology never changes under its reads.
    Status apply_tear();

private:
    Simulation() = default;
    /// create() after the checks: the coloring, plan and solver load.
    static Result<std::unique_ptr<Simulation>> setup(ClothModel model, const SimParams& params,
                                                     std::unique_ptr<Solver> solver, const std::string& backend,
                                                     SolveMode mode, float hybrid_fraction, int tile_size);
    void rebuild_plan();
    /// Looks for a tear where SimParams::tear_strain says (src/tearing.h) in the positions now.
    void find_tear();
    /// The coloring and plan of model_ anew (a new topology).
    void rebuild_topology();
    /// The plan of model_ anew from coloring_ (a coloring carried across a tear).
    void replan_topology();
    /// Before the frame that starts at t0: the solver's colliders with this frame's hand moves
    /// (simulation_carry.cpp); false when none moves.
    bool begin_carry(double t0);
    /// After that frame went well: the moved colliders are where it took them.
    void end_carry();
    void hold(int particle, Vec3 target);
    void apply_hold();
    void follow_anchor();       // the drag's anchor over one frame, as the solver moved it
    bool anchor_moving() const;  // a drag's anchor not yet at its target

    ClothModel model_;
    SimParams params_;
    Coloring coloring_;
    PassPlan plan_;
    float hybrid_fraction_ = 0.0f;
    int tile_size_ = kDefaultTileSize;
    int max_valence_ = 0;
    std::unique_ptr<Solver> solver_;
    long long frame_ = 0;
    std::vector<float> inv_mass_;   // current masses without the drag (pins included)
    std::vector<float> free_mass_;  // what unpinning restores (model-pinned: neighbours' mean)
    int grabbed_ = -1;
    float grab_depth_ = 0.0f;       // distance from the ray origin (m)
    Vec3 grab_target_;
    bool held_pinned_ = false;      // the held particle is pinned: moved with the target
    float held_mass_ = 0.0f;        // its inverse mass in the solver while held
    FrameInputs inputs_;            // what the solver has: the wind and the attachment
    std::unique_ptr<ClothModel> untorn_;  // the model before the first tear (what reset() goes back to)
    std::unique_ptr<TearResult> pending_tear_;
    int topology_version_ = 0;
    struct ColliderCarry {  // a collider moved by hand (move_collider)
        int index = 0;      // into params_.colliders
        Vec3 goal;          // where its centre is asked to go
        Vec3 next;          // where the frame being stepped takes it
        bool arrives = false;  // ... which is the goal
    };
    std::vector<ColliderCarry> carries_;
    bool solver_carrying_ = false;  // the solver's colliders are a carry's, not params_'s
    long long torn_particles_ = 0;
};

}  // namespace drape
