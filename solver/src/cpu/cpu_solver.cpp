// The CPU executor: walks the stage list (common/stage_plan.h) with the vector kernels
// (cpu_kernels.h), each thread on its share of a range. `serial` is this executor on one
// thread (outside any parallel region), `omp` on a team. One parallel region per frame
// (entering one costs microseconds, which at 30 substeps x ~14 stages would dominate small
// cloths); stages are separated by barriers where the list puts them: after integrate, after
// each big pass, after each run of small passes (solved by thread 0 alone: a wake-up per tiny
// pass cost far more than the pass), after the contacts and after the frame's velocity.
// Results are bitwise equal for any thread count: independent passes write disjoint
// particles, tiled passes disjoint tiles (a range of whole tiles per thread, one barrier per
// pass), Jacobi passes and normals gather per particle in a fixed ascending order; the
// contacts (common/host_contacts.h) gather per particle too. With threads = 0 the count is
// chosen per frame by measurement (thread_governor.h).
#include "cpu/cpu_solver.h"

#include <omp.h>

#include <algorithm>
#include <chrono>

#include "common/cpu_info.h"
#include "common/dashpot_math.h"
#include "common/host_cloth.h"
#include "common/stage_plan.h"
#include "cpu/cpu_kernels.h"
#include "cpu/thread_governor.h"
#include "drape/tunables.h"

namespace drape {
namespace {

struct Range {
    int begin, end;
};
// Share `t` of `count` threads of [begin, end), cut at multiples of `align` from begin.
Range share(int begin, int end, int t, int count, int align) {
    const int per = ((end - begin + count - 1) / count + align - 1) / align * align;
    const int lo = std::min(end, begin + t * per);
    return {lo, std::min(end, lo + per)};
}

// Who runs a stage: thread t of count, ranges cut at multiples of `lanes`, and the thread's
// share of the particles.
struct Team {
    int t = 0;
    int count = 1;
    int lanes = 1;
    Range mine{0, 0};
};

// Where in the frame a stage runs.
struct When {
    int substep = 0;    // the substep (0 for the frame's stages)
    bool ran = true;    // a substep ran before (the frame's velocity has one to finish)
    bool last = false;  // the step's last frame: its velocities are copied out
};

double ms(std::chrono::steady_clock::time_point a, std::chrono::steady_clock::time_point b) {
    return std::chrono::duration<double, std::milli>(b - a).count();
}

class CpuSolver final : public HostSolver {
public:
    // `threads` > 0: that many, always; 0: the governor's count, up to all cores.
    CpuSolver(const char* name, int threads)
        : name_(name), fixed_(threads > 0), governor_(threads > 0 ? threads : omp_get_max_threads()) {}

    BackendInfo info() const override {
        return BackendInfo{name_, cpu_model_name(), fixed_ ? governor_.max_threads() : governor_.current()};
    }

    void load(const ClothModel& m, const PassPlan& p, const SimParams& s) override {
        HostSolver::load(m, p, s);
        replan();
    }
    void load_torn(const ClothModel& m, const PassPlan& p, const SimParams& s, const ParticleState& state,
                   const std::vector<int>& source, const std::vector<int>& changed) override {
        cloth_.load_torn(m, p, s, state, source, changed);
        replan();
    }
    void set_plan(const PassPlan& p) override {
        HostSolver::set_plan(p);
        replan();
    }
    void set_params(const SimParams& s) override {
        HostSolver::set_params(s);
        restage();
    }
    void set_inputs(const FrameInputs& in) override {
        const bool was = cloth_.inputs.attached >= 0;
        HostSolver::set_inputs(in);
        if (was != (in.attached >= 0)) restage();  // the attachment's stage comes or goes
    }
    void step(int frames) override;

private:
    void replan();
    void restage();
    void run(int threads, int first, int end, bool last, StageClock& clock);
    void walk(int first, int end, bool last, StageClock& clock);
    void execute(const StageOp& op, const Team& team, const When& when, StageClock& clock);
    void dispatch(const StageOp& op, const Team& team, const When& when);
    void jacobi(const StageOp& op, const Team& team);
    void air(const Team& team);
    void dashpot(const Team& team);
    void attach();
    void tether(const Team& team);
    void carry(int substep);
    void finish(const Team& team, const When& when);
    void normals();

    const char* name_;
    bool fixed_;
    ThreadGovernor governor_;
    StagePlan stages_;
    std::vector<cpu::JacobiRows> rows_;  // per Jacobi adjacency of the plan
    std::vector<float> scratch_;         // per thread: scratch_floats_ floats of Jacobi terms
    size_t scratch_floats_ = 0;
    std::vector<DashpotSum> dashpot_;    // the dashpot's chunk sums (dashpot_math.h)
};

// The Jacobi rows and scratch of a new plan, then its stages.
void CpuSolver::replan() {
    rows_.clear();
    scratch_floats_ = 0;
    for (const Csr& adj : cloth_.plan.adjacency) {
        rows_.push_back(cpu::make_jacobi_rows(adj, cloth_.plan.constraints));
        scratch_floats_ = std::max(scratch_floats_, cpu::jacobi_scratch_floats(rows_.back()));
    }
    scratch_.assign(scratch_floats_ * governor_.max_threads(), 0.0f);
    restage();
}

// New stages: the work per frame changed, so the governor's times are stale.
void CpuSolver::restage() {
    StageOptions o;
    o.contacts = cloth_.contacts.active();  // integrate_in_tiles off: a separate integrate measured faster here
    o.attached = cloth_.inputs.attached >= 0;
    o.tethered = cloth_.tethered();
    o.carried = !cloth_.attached.empty();
    stages_ = make_stage_plan(cloth_.plan.passes, cloth_.params, o);
    dashpot_.assign(dashpot_chunks(cloth_.n()), dashpot_zero());
    governor_.reset();
}

void CpuSolver::step(int frames) {
    times_ = StageTimes{};
    const auto start = std::chrono::steady_clock::now();
    StageClock clock;
    if (cloth_.refresh_tethers()) restage();  // pins set or cleared since the last step
    cloth_.pack();
    const int substeps = stages_.substeps;
    const double time = cloth_.inputs.time;
    for (int f = 0; f < frames; ++f) {
        const bool last = f + 1 == frames;
        cloth_.contacts.begin_frame(time + f * static_cast<double>(cloth_.params.frame_dt));
        if (fixed_) {
            run(governor_.max_threads(), 0, substeps, last, clock);
            continue;
        }
        const ThreadGovernor::Choice choice = governor_.next();
        // A probe runs the frame's first substeps only: at a bad count it is slow.
        const int probed = choice.probe > 0 ? std::min(substeps, kGovernorProbeSubsteps) : 0;
        const auto t0 = std::chrono::steady_clock::now();
        if (probed > 0) {
            run(choice.probe, 0, probed, last, clock);
            governor_.record_probe(choice.probe, ms(t0, std::chrono::steady_clock::now()) / probed);
        }
        if (probed < substeps) {
            run(choice.threads, probed, substeps, last, clock);
            if (probed == 0) governor_.record(choice.threads, ms(t0, std::chrono::steady_clock::now()) / substeps);
        }
    }
    cloth_.inputs.time = time + frames * static_cast<double>(cloth_.params.frame_dt);
    times_.total_ms = ms(start, std::chrono::steady_clock::now());
}

// Substeps [first, end) of a frame on `threads` threads; when `end` is the frame's last
// substep, then the frame's stages (`last`: the step's last frame). One thread runs outside
// any parallel region: there the barriers and work-sharing loops are free, while in a team of
// one each barrier costs about as much as in a real team (docs/BENCHMARKS.md, The substep
// driver). Inside a caller's active region a team of one keeps them bound to this solver.
void CpuSolver::run(int threads, int first, int end, bool last, StageClock& clock) {
    if (threads == 1 && !omp_in_parallel()) {
        walk(first, end, last, clock);
        return;
    }
#pragma omp parallel num_threads(threads)
    walk(first, end, last, clock);
}

// The calling thread's part of run(): every stage of the substeps, then of the frame.
void CpuSolver::walk(int first, int end, bool last, StageClock& clock) {
    Team team;
    team.t = omp_get_thread_num();
    team.count = omp_get_num_threads();
    team.lanes = cpu::simd_lanes();
    team.mine = share(0, cloth_.n(), team.t, team.count, team.lanes);
    for (int s = first; s < end; ++s)
        for (const StageOp& op : stages_.substep) execute(op, team, When{s, true, false}, clock);
    if (end == stages_.substeps)
        for (const StageOp& op : stages_.frame) execute(op, team, When{0, end > 0, last}, clock);
}

// Called by every thread of the team: the stage (by thread 0 alone where the list says so),
// the barrier after it, its time.
void CpuSolver::execute(const StageOp& op, const Team& team, const When& when, StageClock& clock) {
    const bool master = team.t == 0;
    if (!op.alone) {
        dispatch(op, team, when);
    } else if (master) {
        Team solo;
        solo.lanes = team.lanes;
        solo.mine = Range{0, cloth_.n()};
        dispatch(op, solo, when);
    }
    if (op.barrier) {
#pragma omp barrier
    }
    if (master) clock.mark(times_, op.timer);
}

// One stage, the share of thread `team.t`. The caller's barrier (if any) ends it.
void CpuSolver::dispatch(const StageOp& op, const Team& team, const When& when) {
    const cpu::ParticleArrays p = cloth_.particles();
    switch (op.kind) {
        case StageKind::Integrate:
            cpu::integrate(cloth_.consts, p, team.mine.begin, team.mine.end, folds(op, when.substep));
            return;
        case StageKind::Colored: {
            const Range r = share(op.begin, op.end, team.t, team.count, team.lanes);
            cpu::solve_colored(cloth_.constraints(), p.xw, r.begin, r.end);
            return;
        }
        case StageKind::Air:
            air(team);
            return;
        case StageKind::Dashpot:
            dashpot(team);
            return;
        case StageKind::Attach:
            attach();
            return;
        case StageKind::Tether:
            tether(team);
            return;
        case StageKind::Carry:
            carry(when.substep);
            return;
        case StageKind::Jacobi:
            jacobi(op, team);
            return;
        case StageKind::Tiled: {  // a range of whole tiles per thread; tiles share no particle
            const Range r = share(0, cloth_.plan.tilings[op.tiling].num_tiles(), team.t, team.count, 1);
            cpu::solve_tiled(cloth_.constraints(), cloth_.tiles(op.tiling), p.xw, r.begin, r.end);
            return;
        }
        case StageKind::Contacts:  // every thread: its loops are work-shared
            cloth_.contacts.apply(ContactArrays{p.xw, p.p4, 4, p.w}, cloth_.n(), when.substep);
            return;
        case StageKind::Velocity:
            finish(team, when);
            return;
        case StageKind::Normals:
            normals();
            return;
    }
}

// A Jacobi pass. Shared, it splits its particles into ranges of whole blocks: first every
// thread's strips (blocks whose partners may be another thread's), then each range in one sweep.
void CpuSolver::jacobi(const StageOp& op, const Team& team) {
    const cpu::ParticleArrays p = cloth_.particles();
    cpu::JacobiRows& rows = rows_[op.adjacency];
    if (rows.sparse() && team.count > 1) {  // the touched rows shared out, a barrier, their moves
        const Range a = share(0, static_cast<int>(rows.touched.size()), team.t, team.count, 1);
        cpu::jacobi_sparse_terms(cloth_.consts, rows, p.xw, cloth_.rate.data(), a.begin, a.end);
#pragma omp barrier
        const Range n = share(0, cloth_.n(), team.t, team.count, 1);
        cpu::jacobi_sparse_moves(rows, cloth_.rate.data(), p.w, p.xw, n.begin, n.end);
        return;
    }
    if (team.count == 1) {
        cpu::jacobi_pass(cloth_.consts, rows, cloth_.rate.data(), p.w, p.xw);
        return;
    }
    const Range blocks = share(0, static_cast<int>(rows.start.size()), team.t, team.count, 1);
    float* scratch = scratch_.data() + team.t * scratch_floats_;
    cpu::jacobi_strips(cloth_.consts, rows, scratch, p.xw, cloth_.rate.data(), blocks.begin, blocks.end);
#pragma omp barrier
    cpu::jacobi_sweep(cloth_.consts, rows, scratch, cloth_.rate.data(), p.w, p.xw, blocks.begin, blocks.end);
}

// The air: every triangle's vertex force (work-shared, ending in the loop's barrier), then the
// thread's particles gather theirs in ascending triangle order. Pinned particles stay.
void CpuSolver::air(const Team& team) {
    const cpu::ParticleArrays p = cloth_.particles();
    const Triangle* tris = cloth_.triangles.data();
    Vec3* force = cloth_.tri_force.data();
    const AirConsts& c = cloth_.air;
    const Vec3 wind = cloth_.inputs.wind;
    const int num_tris = static_cast<int>(cloth_.triangles.size());
#pragma omp for schedule(static)
    for (int t = 0; t < num_tris; ++t) {
        const int a = tris[t].v[0], b = tris[t].v[1], d = tris[t].v[2];
        force[t] = air_vertex_force(c, cpu::get3(p.xw, a), cpu::get3(p.xw, b), cpu::get3(p.xw, d),
                                    cpu::get3(p.v4, a), cpu::get3(p.v4, b), cpu::get3(p.v4, d), wind);
    }
    const int32_t* off = cloth_.vertex_tris.offsets.data();
    const int32_t* ent = cloth_.vertex_tris.entries.data();
    for (int i = team.mine.begin; i < team.mine.end; ++i) {
        const float w = p.w[i];
        if (w == 0.0f) continue;
        Vec3 sum{};
        for (int e = off[i]; e < off[i + 1]; ++e) sum += force[ent[e]];
        cpu::set3(p.xw, i, cpu::get3(p.xw, i) + air_move(c, w, sum));
    }
}

// The drag's dashpot: the chunks' sums work-shared (a chunk's sum is the same whoever takes it;
// the loop's barrier ends them), then every thread the same total, in chunk order, and its own
// particles moved by the same vector. The velocities read and the positions written differ.
void CpuSolver::dashpot(const Team& team) {
    const cpu::ParticleArrays p = cloth_.particles();
    const int n = cloth_.n(), chunks = static_cast<int>(dashpot_.size());
    DashpotSum* sums = dashpot_.data();
#pragma omp for schedule(static)
    for (int k = 0; k < chunks; ++k)
        sums[k] = dashpot_chunk_sum(k * kDashpotChunk, n, [&](int i) { return cpu::get3(p.v4, i); },
                                    [&](int i) { return p.w[i]; });
    const FrameInputs& in = cloth_.inputs;
    const Vec3 shift = dashpot_shift(cloth_.consts, dashpot_total(sums, chunks), p.w[in.attached], in.anchor, in.target);
    for (int i = team.mine.begin; i < team.mine.end; ++i)
        if (p.w[i] != 0.0f) cpu::set3(p.xw, i, cpu::get3(p.xw, i) + shift);
}

// The drag: its anchor a substep on toward the target, the attached particle toward the
// anchor (one particle: run alone).
void CpuSolver::attach() {
    const int i = cloth_.inputs.attached;
    float* xw = cloth_.xw.data();
    FrameInputs& in = cloth_.inputs;
    in.anchor = drag_anchor_step(cloth_.consts, in.anchor, in.target);
    cpu::set3(xw, i, attachment_position(cloth_.consts, cpu::get3(xw, i), xw[4 * i + 3], in.anchor));
}

// The tethers, each thread its particles: a particle reads only its own position and reach and
// its pin's position, which no stage of the solve writes (inverse mass 0).
void CpuSolver::tether(const Team& team) {
    float* xw = cloth_.xw.data();
    const int32_t* pin = cloth_.tethers.pin.data();
    const float* rest = cloth_.tethers.rest.data();
    float* reach = cloth_.tethers.reach.data();
    for (int i = team.mine.begin; i < team.mine.end; ++i) {
        const int k = pin[i];
        if (k >= 0) cpu::set3(xw, i, tether_position(cpu::get3(xw, i), cpu::get3(xw, k), rest[i], reach[i]));
    }
}

// The particles held by colliders, where their collider is at the substep's end (run alone).
void CpuSolver::carry(int substep) {
    float* xw = cloth_.xw.data();
    const ColliderFrames& frames = cloth_.contacts.frames();
    for (const ColliderAttachment& a : cloth_.attached) cpu::set3(xw, a.particle, attachment_at(frames, substep, a));
}

// The frame's end on the thread's particles: the last substep's velocity, positions copied
// out for the normals and the caller, on the step's last frame velocities too.
void CpuSolver::finish(const Team& team, const When& when) {
    if (when.ran) cpu::velocity(cloth_.consts, cloth_.particles(), team.mine.begin, team.mine.end);
    cloth_.unpack_x(team.mine.begin, team.mine.end);
    if (when.last && when.ran) cloth_.unpack_v(team.mine.begin, team.mine.end);
}

// Face normals, then each vertex gathers its faces (work-shared: every thread calls it).
void CpuSolver::normals() {
    const Vec3* x = cloth_.x.data();
    Vec3* fn = cloth_.face_n.data();
    const Triangle* tris = cloth_.triangles.data();
    const int num_tris = static_cast<int>(cloth_.triangles.size());
#pragma omp for schedule(static)
    for (int t = 0; t < num_tris; ++t) fn[t] = face_normal(x[tris[t].v[0]], x[tris[t].v[1]], x[tris[t].v[2]]);
    const int32_t* off = cloth_.vertex_tris.offsets.data();
    const int32_t* ent = cloth_.vertex_tris.entries.data();
    Vec3* out = cloth_.normals.data();
#pragma omp for schedule(static)
    for (int i = 0; i < cloth_.n(); ++i) {
        Vec3 sum{};
        for (int e = off[i]; e < off[i + 1]; ++e) sum += fn[ent[e]];
        out[i] = finish_normal(sum);
    }
}

}  // namespace

std::unique_ptr<Solver> make_serial_solver() { return std::make_unique<CpuSolver>("serial", 1); }

std::unique_ptr<Solver> make_omp_solver(int threads) { return std::make_unique<CpuSolver>("omp", threads); }

}  // namespace drape
