// OpenMP backend: the serial backend's vector kernels, each thread on its share of a range.
// One parallel region per frame (entering one costs microseconds, which at 30 substeps x ~14
// stages would dominate small cloths); stages are separated by barriers, as few as the
// dependencies allow: integrate (with the end of the previous substep folded in), each big
// pass, and one per run of small passes, which thread 0 solves alone (a wake-up per tiny
// pass cost far more than the pass). Results are bitwise equal to the serial backend for any
// thread count: independent passes write disjoint particles, Jacobi passes and normals
// gather per particle in the fixed ascending order the serial scatter adds in; the contacts
// (common/host_contacts.h) gather per particle too. With threads = 0 the count is chosen per
// frame by measurement (thread_governor.h).
#include "omp/omp_solver.h"

#include <omp.h>

#include <algorithm>
#include <chrono>

#include "common/cpu_info.h"
#include "common/host_cloth.h"
#include "cpu/cpu_kernels.h"
#include "drape/tunables.h"
#include "omp/thread_governor.h"

namespace drape {
namespace {

// Passes [first, last) of the plan; `alone`: solved by one thread, in order.
struct Segment {
    int first = 0;
    int last = 0;
    bool alone = false;
};

// Consecutive passes under kSerialPassMax constraints become one `alone` segment.
std::vector<Segment> make_segments(const std::vector<Pass>& passes) {
    std::vector<Segment> out;
    for (int p = 0; p < static_cast<int>(passes.size()); ++p) {
        const bool small = passes[p].size() < kSerialPassMax;
        if (small && !out.empty() && out.back().alone) out.back().last = p + 1;
        else out.push_back(Segment{p, p + 1, small});
    }
    return out;
}

// Share `t` of `count` threads of [begin, end), cut at multiples of `align` from begin.
struct Range {
    int begin, end;
};
Range share(int begin, int end, int t, int count, int align) {
    const int per = ((end - begin + count - 1) / count + align - 1) / align * align;
    const int lo = std::min(end, begin + t * per);
    return {lo, std::min(end, lo + per)};
}

class OmpSolver final : public HostSolver {
public:
    explicit OmpSolver(int threads)
        : fixed_(threads > 0), governor_(threads > 0 ? threads : omp_get_max_threads()) {}

    BackendInfo info() const override {
        return BackendInfo{"omp", cpu_model_name(), fixed_ ? governor_.max_threads() : governor_.current()};
    }

    void load(const ClothModel& m, const PassPlan& p, const SimParams& s) override {
        HostSolver::load(m, p, s);
        replan();
    }
    void set_plan(const PassPlan& p) override {
        HostSolver::set_plan(p);
        replan();
    }
    void set_params(const SimParams& s) override {
        HostSolver::set_params(s);
        governor_.reset();
    }

    void step(int frames) override {
        times_ = StageTimes{};
        const auto start = std::chrono::steady_clock::now();
        StageClock clock;
        cloth_.pack();
        const int substeps = cloth_.params.substeps;
        for (int f = 0; f < frames; ++f) {
            const bool last = f + 1 == frames;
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
                const auto t1 = std::chrono::steady_clock::now();
                governor_.record_probe(choice.probe, ms(t0, t1) / probed);
            }
            if (probed < substeps) {
                run(choice.threads, probed, substeps, last, clock);
                if (probed == 0) governor_.record(choice.threads, ms(t0, std::chrono::steady_clock::now()) / substeps);
            }
        }
        times_.total_ms = ms(start, std::chrono::steady_clock::now());
    }

private:
    void replan() {
        segments_ = make_segments(cloth_.plan.passes);
        rows_.clear();
        scratch_floats_ = 0;
        for (const Csr& adj : cloth_.plan.adjacency) {
            rows_.push_back(cpu::make_jacobi_rows(adj, cloth_.plan.constraints));
            scratch_floats_ = std::max(scratch_floats_, cpu::jacobi_scratch_floats(rows_.back()));
        }
        scratch_.assign(scratch_floats_ * governor_.max_threads(), 0.0f);
        governor_.reset();
    }

    static double ms(std::chrono::steady_clock::time_point a, std::chrono::steady_clock::time_point b) {
        return std::chrono::duration<double, std::milli>(b - a).count();
    }

    // Substeps [first, end) of a frame on `threads` threads; when `end` is the last substep,
    // the frame's end (surfaces and velocity of its last substep) and normals, and if `last`
    // the step's velocities copied out. Substep s > 0 finishes substep s - 1 first.
    void run(int threads, int first, int end, bool last, StageClock& clock) {
        const int n = cloth_.n();
        const bool finish = end == cloth_.params.substeps;
        const int lanes = cpu::simd_lanes();
#pragma omp parallel num_threads(threads)
        {
            const int t = omp_get_thread_num(), count = omp_get_num_threads();
            const bool master = t == 0;
            const cpu::ParticleArrays p = cloth_.particles();
            const Range mine = share(0, n, t, count, lanes);
            for (int s = first; s < end; ++s) {
                cpu::integrate(cloth_.consts, p, mine.begin, mine.end, s > 0);
#pragma omp barrier
                if (master) clock.mark(times_, Stage::Integrate);
                for (const Segment& seg : segments_) {
                    if (seg.alone) {
                        if (master)
                            for (int q = seg.first; q < seg.last; ++q) solve_alone(cloth_.plan.passes[q], clock);
                    } else {
                        solve_shared(cloth_.plan.passes[seg.first], t, count, lanes);
                    }
#pragma omp barrier
                    if (master && !seg.alone)
                        clock.mark(times_, cloth_.plan.passes[seg.first].jacobi() ? Stage::SolveJacobi
                                                                                  : Stage::SolveColored);
                }
                if (cloth_.contacts.active()) {  // every thread: its loops are work-shared
                    cloth_.contacts.apply(ContactArrays{p.xw, p.p4, 4, p.w}, n);
#pragma omp barrier
                    if (master) clock.mark(times_, Stage::Collision);
                }
            }
            if (finish) {
                if (end > 0) cpu::velocity(cloth_.consts, p, mine.begin, mine.end);
                cloth_.unpack_x(mine.begin, mine.end);
                if (last && end > 0) cloth_.unpack_v(mine.begin, mine.end);
#pragma omp barrier
                if (master) clock.mark(times_, Stage::Velocity);
                compute_normals(n);
                if (master) clock.mark(times_, Stage::Normals);
            }
        }
    }

    // A pass on one thread (the others wait at the barrier after its segment).
    void solve_alone(const Pass& pass, StageClock& clock) {
        const cpu::ParticleArrays p = cloth_.particles();
        if (pass.tiled()) {
            cpu::solve_tiled(cloth_.constraints(), cloth_.tiles(pass.tiling), p.xw, 0,
                             cloth_.plan.tilings[pass.tiling].num_tiles());
            clock.mark(times_, Stage::SolveColored);
        } else if (pass.independent) {
            cpu::solve_colored(cloth_.constraints(), p.xw, pass.begin, pass.end);
            clock.mark(times_, Stage::SolveColored);
        } else {
            cpu::jacobi_pass(cloth_.consts, rows_[pass.adjacency], cloth_.rate.data(), p.w, p.xw);
            clock.mark(times_, Stage::SolveJacobi);
        }
    }

    // A pass shared by all threads (thread t of count); the caller's barrier ends it. A tiled
    // pass splits its tiles into ranges. A Jacobi pass splits its particles into ranges of
    // whole blocks: first every thread's strips (blocks whose partners may be another
    // thread's), then each range in one sweep.
    void solve_shared(const Pass& pass, int t, int count, int lanes) {
        const cpu::ParticleArrays p = cloth_.particles();
        if (pass.tiled()) {
            const Range tiles = share(0, cloth_.plan.tilings[pass.tiling].num_tiles(), t, count, 1);
            cpu::solve_tiled(cloth_.constraints(), cloth_.tiles(pass.tiling), p.xw, tiles.begin, tiles.end);
            return;
        }
        const Range r = share(pass.begin, pass.end, t, count, lanes);
        if (pass.independent) {
            cpu::solve_colored(cloth_.constraints(), p.xw, r.begin, r.end);
            return;
        }
        cpu::JacobiRows& rows = rows_[pass.adjacency];
        if (count == 1) {
            cpu::jacobi_pass(cloth_.consts, rows, cloth_.rate.data(), p.w, p.xw);
            return;
        }
        const Range blocks = share(0, static_cast<int>(rows.start.size()), t, count, 1);
        float* scratch = scratch_.data() + t * scratch_floats_;
        cpu::jacobi_strips(cloth_.consts, rows, scratch, p.xw, cloth_.rate.data(), blocks.begin, blocks.end);
#pragma omp barrier
        cpu::jacobi_sweep(cloth_.consts, rows, scratch, cloth_.rate.data(), p.w, p.xw, blocks.begin, blocks.end);
    }

    // Called inside the parallel region: face normals, then each vertex gathers its faces.
    void compute_normals(int n) {
        const Vec3* x = cloth_.x.data();
        Vec3* fn = cloth_.face_n.data();
        const Triangle* tris = cloth_.triangles.data();
        const int num_tris = static_cast<int>(cloth_.triangles.size());
#pragma omp for schedule(static)
        for (int t = 0; t < num_tris; ++t) fn[t] = face_normal(x[tris[t].v[0]], x[tris[t].v[1]], x[tris[t].v[2]]);
        const int32_t* off = cloth_.vertex_tris.offsets.data();
        const int32_t* ent = cloth_.vertex_tris.entries.data();
        Vec3* normals = cloth_.normals.data();
#pragma omp for schedule(static)
        for (int i = 0; i < n; ++i) {
            Vec3 sum{};
            for (int e = off[i]; e < off[i + 1]; ++e) sum += fn[ent[e]];
            normals[i] = finish_normal(sum);
        }
    }

    bool fixed_;
    ThreadGovernor governor_;
    std::vector<Segment> segments_;
    std::vector<cpu::JacobiRows> rows_;  // per Jacobi adjacency of the plan
    std::vector<float> scratch_;         // per thread: scratch_floats_ floats of Jacobi terms
    size_t scratch_floats_ = 0;
};

}  // namespace

std::unique_ptr<Solver> make_omp_solver(int threads) { return std::make_unique<OmpSolver>(threads); }

}  // namespace drape
