// Particle state and plan data of a CPU backend, shared by `serial` and `omp` (which differ
// only in how they loop). Not a backend itself.
#pragma once

#include <chrono>
#include <vector>

#include "common/air_math.h"
#include "common/constraint_math.h"
#include "common/host_contacts.h"
#include "common/tethers.h"
#include "drape/collider_motion.h"
#include "cpu/cpu_kernels.h"
#include "drape/plan.h"
#include "drape/solver.h"

namespace drape {

/// Host arrays of one cloth in plan order, plus scratch for Jacobi passes and normals.
struct HostCloth {
    std::vector<Vec3> x;        ///< positions
    std::vector<Vec3> v;        ///< velocities
    std::vector<Vec3> prev;     ///< positions at the start of the substep
    std::vector<float> w;       ///< inverse masses (current)
    std::vector<float> xw, v4, p4;  ///< kernels' working copies of x and w, v, prev (cpu_kernels.h)
    std::vector<Vec3> normals;  ///< vertex normals of the last frame
    std::vector<Vec3> face_n;   ///< scratch: per-triangle normals
    std::vector<float> rate;    ///< scratch: per-particle Jacobi rates
    std::vector<Triangle> triangles;  ///< for normals
    Csr vertex_tris;            ///< triangles per vertex, ascending (normals by gathering)
    PassPlan plan;              ///< constraints in plan order, passes, Jacobi adjacency
    SimParams params;           ///< current parameters
    SubstepConsts consts;       ///< derived from params
    HostContacts contacts;      ///< self-collision and colliders, after the passes
    FrameInputs inputs;         ///< wind and drag of the next steps
    std::vector<Vec3> start;    ///< where the model's particles start (what attachments are chosen at)
    /// Particles held by colliders (collider_attachments of the colliders at `start`):
    /// placed with their collider every substep, inverse mass 0 from load().
    std::vector<ColliderAttachment> attached;
    double rest_area = 0.0;     ///< the model's rest area (m^2), for the air's mass unit
    int mass_units = 0;         ///< the model's mass in model units (ClothModel::mass_units)
    AirConsts air;              ///< derived from params.air and the substep
    std::vector<Vec3> tri_force;  ///< scratch: per-triangle vertex air force
    Tethers tethers;            ///< per particle: pin and length (refresh_tethers)
    // plan.constraints as structure of arrays (vector loads in cpu_kernels.h); alpha per
    // constraint from its type's compliance.
    std::vector<int32_t> con_a, con_b;  ///< particles
    std::vector<float> con_rest;        ///< rest lengths
    std::vector<float> con_alpha;       ///< consts.alpha of each constraint's type

    /// Number of particles.
    int n() const { return static_cast<int>(x.size()); }
    /// The kernels' working arrays (call pack() first).
    cpu::ParticleArrays particles() { return {xw.data(), v4.data(), p4.data(), w.data()}; }
    /// xw = x and w, v4 = v, for the kernels (at the start of a step; p4 is written by the
    /// first integrate).
    void pack();
    /// x = the positions in xw, particles [begin, end) (after a frame of kernel substeps).
    void unpack_x(int begin, int end);
    /// v = v4, particles [begin, end) (after the last velocity update of a step); prev = x.
    void unpack_v(int begin, int end);
    /// The plan's constraints for the kernels.
    cpu::ConstraintArrays constraints() const { return {con_a.data(), con_b.data(), con_rest.data(), con_alpha.data()}; }
    /// The plan's tiling `i` for the kernels.
    cpu::TileArrays tiles(int i) const {
        const Tiling& t = plan.tilings[i];
        return {t.tile_segments.data(), t.segment_begin.data(), t.particles.offsets.data(), t.particles.entries.data()};
    }
    /// Takes the model's topology and initial state.
    void load(const ClothModel& model, const PassPlan& new_plan, const SimParams& new_params);
    /// load() then set_state(s) for a torn cloth (Solver::load_torn), the tethers repaired
    /// from the old cloth's (repair_tethers) where they were built for its pins, rather than
    /// built anew at the next step: the same tethers, at the cost of what the tear changed.
    void load_torn(const ClothModel& model, const PassPlan& new_plan, const SimParams& new_params,
                   const ParticleState& s, const std::vector<int>& source, const std::vector<int>& changed);
    /// Replaces the plan.
    void set_plan(const PassPlan& new_plan);
    /// Replaces the parameters.
    void set_params(const SimParams& new_params);
    /// Copies the state out.
    ParticleState get_state() const;
    /// Replaces the state (sizes must match).
    void set_state(const ParticleState& s);
    /// Sets one particle (velocity zeroed).
    void set_particle(int i, Vec3 pos, float inv_mass);
    /// Replaces the inputs (an attached index out of range throws).
    void set_inputs(const FrameInputs& in);
    /// No NaN or infinity in x or v.
    bool finite() const;
    /// Copies x, v, w and normals aside (reusing the storage).
    void save_checkpoint();
    /// Back to the copied state (no copy yet: unchanged).
    void restore_checkpoint();
    /// Refills con_alpha from consts and the plan's constraint types.
    void fill_alpha();
    /// Vertex normals from the current positions: face normals scattered in triangle order
    /// (the order the omp backend gathers in, so both give the same bits).
    void compute_normals();
    /// Where tethers are on: rebuilds them when the pins changed since they were built (a new
    /// cloth or plan, a pin set or cleared, a state or checkpoint with other pins), their reach
    /// fitted to the positions (tether_reach), as it is when they are switched on. A state or
    /// checkpoint with the same pins keeps the reach, so a restored run continues with the
    /// bits of the first. Call before a step; returns true when whether there is a Tether
    /// stage changed (the stages are stale).
    bool refresh_tethers();
    /// The Tether stage runs: tethers on and some particle has one.
    bool tethered() const { return params.tethers && tethers.count > 0; }

private:
    // load_torn's load and set_state where the torn cloth's triangles are the loaded ones'.
    void reload_torn(const ClothModel& model, const PassPlan& new_plan, const SimParams& new_params,
                     const ParticleState& s, const std::vector<int>& source);
    std::vector<float> tether_w_;  // the inverse masses the tethers were built from
    bool tethers_stale_ = true;    // a new cloth or plan: rebuild whatever the pins
    bool reach_stale_ = true;      // tethers were off: fit the reach
    HandedReach handed_;           // a reach set with the state (set_state), for the next fit
    std::vector<Vec3> ck_x_, ck_v_, ck_normals_;  // checkpoint
    std::vector<float> ck_w_;
};

/// What both CPU backends share: the Solver calls that only move host state. A backend adds
/// info() and step(), its loops over `cloth_`.
class HostSolver : public Solver {
public:
    /// Loads the model (see Solver::load).
    void load(const ClothModel& m, const PassPlan& p, const SimParams& s) override { cloth_.load(m, p, s); }
    /// Replaces the plan.
    void set_plan(const PassPlan& p) override { cloth_.set_plan(p); }
    /// Replaces the parameters.
    void set_params(const SimParams& s) override { cloth_.set_params(s); }
    /// Copies the state out.
    ParticleState get_state() const override { return cloth_.get_state(); }
    /// Replaces the state.
    void set_state(const ParticleState& s) override { cloth_.set_state(s); }
    /// Copies positions out.
    void get_positions(std::vector<Vec3>& out) const override { out = cloth_.x; }
    /// Copies normals out.
    void get_normals(std::vector<Vec3>& out) const override { out = cloth_.normals; }
    /// Sets one particle.
    void set_particle(int i, Vec3 pos, float w) override { cloth_.set_particle(i, pos, w); }
    /// Replaces the wind and drag.
    void set_inputs(const FrameInputs& in) override { cloth_.set_inputs(in); }
    /// No NaN or infinity.
    bool finite() const override { return cloth_.finite(); }
    /// Copies the state aside.
    void save_checkpoint() override { cloth_.save_checkpoint(); }
    /// Back to the copied state.
    void restore_checkpoint() override { cloth_.restore_checkpoint(); }
    /// Times of the last step().
    StageTimes stage_times() const override { return times_; }
    /// x, v and normals in place (HostCloth keeps them where they are).
    HostArrays host_arrays() override { return {cloth_.x.data(), cloth_.v.data(), cloth_.normals.data(), cloth_.n()}; }

protected:
    HostCloth cloth_;    ///< the state
    StageTimes times_;   ///< filled by step()
};

/// Adds elapsed milliseconds to StageTimes entries.
class StageClock {
public:
    /// Starts timing.
    StageClock() : last_(std::chrono::steady_clock::now()) {}
    /// Adds the time since the previous mark to `stage` and restarts.
    void mark(StageTimes& t, Stage stage) {
        auto now = std::chrono::steady_clock::now();
        t.ms[static_cast<int>(stage)] += std::chrono::duration<double, std::milli>(now - last_).count();
        last_ = now;
    }

private:
    std::chrono::steady_clock::time_point last_;
};

}  // namespace drape
