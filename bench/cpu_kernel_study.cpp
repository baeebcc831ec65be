// Times the CPU kernels on a grid's plan once per SIMD target the machine supports, against
// scalar loops like the reference oracle's (tests/oracle/reference_solver.cpp), in thread CPU
// time (which other processes on a shared machine do not inflate), and the arithmetic a
// constraint needs alone (its 2 divisions and 1 square root on vectors already in registers):
// the compute limit of the colored loop here.
//   drape_cpu_study [grid N = 100] [repeats = 15]
// Prints one line per target: ns per constraint solve (colored pass), per particle
// (integrate) and per Jacobi constraint (jacobi_pass). Best of `repeats`.
#undef HWY_TARGET_INCLUDE
#define HWY_TARGET_INCLUDE "cpu_kernel_study.cpp"
#include "hwy/foreach_target.h"  // IWYU pragma: keep
#include "hwy/highway.h"

#include <time.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "common/host_cloth.h"
#include "cpu/cpu_kernels.h"
#include "drape/cloth_spec.h"
#include "drape/coloring.h"
#include "drape/plan.h"

// The divisions and square root of distance_correction on vectors already in registers, 8
// independent chains so their latency is hidden: the arithmetic floor of a solve. Returns the
// constraints done (lanes x steps x 8).
HWY_BEFORE_NAMESPACE();
namespace drape::study {
namespace HWY_NAMESPACE {
namespace hn = hwy::HWY_NAMESPACE;
double Floor(int steps, float* sink) {
    const hn::ScalableTag<float> d;
    using V = hn::Vec<decltype(d)>;
    V len[8], ws[8];
    for (int j = 0; j < 8; ++j) len[j] = hn::Set(d, 1.0f + j), ws[j] = hn::Set(d, 2.0f + j);
    const V rest = hn::Set(d, 0.5f), one = hn::Set(d, 1.0f), eps = hn::Set(d, 1e-3f);
    for (int s = 0; s < steps; ++s)
        for (int j = 0; j < 8; ++j) {
            const V l = hn::Sqrt(len[j]);
            const V dl = hn::Div(hn::Neg(hn::Sub(l, rest)), ws[j]);
            len[j] = hn::Add(one, hn::Mul(hn::Div(dl, l), eps));
        }
    V acc = len[0];
    for (int j = 1; j < 8; ++j) acc = hn::Add(acc, len[j]);
    *sink = hn::GetLane(acc);
    return static_cast<double>(steps) * 8.0 * static_cast<double>(hn::Lanes(d));
}
}  // namespace HWY_NAMESPACE
}  // namespace drape::study
HWY_AFTER_NAMESPACE();

#if HWY_ONCE
namespace drape {
namespace study {
HWY_EXPORT(Floor);
}
namespace {

double cpu_ms() {
    timespec t;
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
    return t.tv_sec * 1e3 + t.tv_nsec * 1e-6;
}

template <class F>
double best_ms(int repeats, F body) {
    double best = 1e30;
    for (int r = 0; r < repeats; ++r) {
        const double t0 = cpu_ms();
        for (int s = 0; s < 30; ++s) body();
        best = std::min(best, cpu_ms() - t0);
    }
    return best / 30.0;
}

HostCloth cloth(int n, SolveMode mode) {
    GridSpec g;
    g.nx = g.ny = n;
    ClothModel m = build_grid(g).take();
    HostCloth c;
    c.load(m, make_plan(m, color_constraints(m), mode, 0.0f), SimParams{});
    c.pack();
    return c;
}

// The scalar reference: the colored passes, the integrate and the oracle's Jacobi pass, timed.
void run_reference(HostCloth& col, HostCloth& jac, int repeats) {
    const double solves = static_cast<double>(col.plan.constraints.size());
    const double particles = col.n();
    const double ref = best_ms(repeats, [&] {
        for (const Pass& p : col.plan.passes)
            for (int k = p.begin; k < p.end; ++k) {
                const DistanceConstraint& con = col.plan.constraints[k];
                const float wa = col.w[con.a], wb = col.w[con.b];
                const Vec3 g = distance_correction(col.x[con.a], col.x[con.b], wa, wb, con.rest,
                                                   col.consts.alpha[static_cast<int>(con.type)]);
                col.x[con.a] += wa * g;
                col.x[con.b] -= wb * g;
            }
    });
    const double ref_int = best_ms(repeats, [&] {
        for (int i = 0; i < col.n(); ++i) integrate_particle(col.consts, col.w[i], col.x[i], col.v[i], col.prev[i]);
    });
    // The oracle's Jacobi pass: terms and Gram sums scattered in constraint
    // order, rates, then the scaled corrections scattered.
    std::vector<JacobiTerm> terms(jac.plan.constraints.size());
    std::vector<JacobiGram> grams(jac.n());
    std::vector<Vec3> moves(jac.n());
    const double ref_jac = best_ms(repeats, [&] {
        grams.assign(jac.n(), JacobiGram{});
        for (size_t k = 0; k < terms.size(); ++k) {
            const DistanceConstraint& con = jac.plan.constraints[k];
            terms[k] = jacobi_term(jac.x[con.a], jac.x[con.b], jac.w[con.a], jac.w[con.b], con.rest,
                                   jac.consts.alpha[static_cast<int>(con.type)]);
            gram_add(grams[con.a], terms[k].n);
            gram_add(grams[con.b], terms[k].n);
        }
        for (int i = 0; i < jac.n(); ++i) jac.rate[i] = jacobi_rate(grams[i], jac.consts.jacobi_scale);
        moves.assign(jac.n(), Vec3{});
        for (size_t k = 0; k < terms.size(); ++k) {
            const DistanceConstraint& con = jac.plan.constraints[k];
            jacobi_scale_term(terms[k], jacobi_fraction(jac.rate[con.a], jac.rate[con.b]));
            jacobi_add(moves[con.a], terms[k], jac.w[con.a], false);
            jacobi_add(moves[con.b], terms[k], jac.w[con.b], true);
        }
        for (int i = 0; i < jac.n(); ++i) jac.x[i] += moves[i];
    });
    std::printf("%-10s %5s  colored %5.2f ns/solve  integrate %5.2f ns/particle  jacobi %5.2f ns/solve\n", "reference",
                "", ref * 1e6 / solves, ref_int * 1e6 / particles, ref_jac * 1e6 / solves);
}

int run(int n, int repeats) {
    HostCloth col = cloth(n, SolveMode::Coloring);
    HostCloth jac = cloth(n, SolveMode::Jacobi);
    cpu::JacobiRows rows = cpu::make_jacobi_rows(jac.plan.adjacency[0], jac.plan.constraints);
    const double solves = static_cast<double>(col.plan.constraints.size());
    const double particles = col.n();
    std::printf("grid %dx%d: %d particles, %.0f constraints, %zu colored passes\n", n, n, col.n(), solves,
                col.plan.passes.size());
    run_reference(col, jac, repeats);
    for (int64_t t : cpu::simd_targets_here()) {
        cpu::force_simd_target(t);
        const cpu::ParticleArrays p = col.particles();
        const cpu::ConstraintArrays k = col.constraints();
        const double colored = best_ms(repeats, [&] {
            for (const Pass& pass : col.plan.passes) cpu::solve_colored(k, p.xw, pass.begin, pass.end);
        });
        const double integ = best_ms(repeats, [&] { cpu::integrate(col.consts, p, 0, col.n(), true); });
        const cpu::ParticleArrays pj = jac.particles();
        const double pass = best_ms(repeats, [&] { cpu::jacobi_pass(jac.consts, rows, jac.rate.data(), pj.w, pj.xw); });
        std::printf("%-10s %2d ln  colored %5.2f ns/solve  integrate %5.2f ns/particle  jacobi %5.2f ns/solve\n",
                    cpu::simd_target().c_str(), cpu::simd_lanes(), colored * 1e6 / solves, integ * 1e6 / particles,
                    pass * 1e6 / solves);
        float sink = 0.0f;
        double done = 0.0;
        const double floor_ms = best_ms(repeats, [&] { done = HWY_DYNAMIC_DISPATCH(study::Floor)(1 << 14, &sink); });
        std::printf("%-10s %2d ln  arithmetic floor (2 div + 1 sqrt) %5.2f ns/solve%s\n", cpu::simd_target().c_str(),
                    cpu::simd_lanes(), floor_ms * 1e6 / done, sink == 0.0f ? " " : "");
    }
    cpu::force_simd_target(0);
    return 0;
}

}  // namespace
}  // namespace drape

#endif  // HWY_ONCE

#if HWY_ONCE
int main(int argc, char** argv) {
    const int n = argc > 1 ? std::atoi(argv[1]) : 100;
    const int repeats = argc > 2 ? std::atoi(argv[2]) : 15;
    if (n < 2 || n > 2000 || repeats < 1) {
        std::fprintf(stderr, "usage: drape_cpu_study [grid 2..2000] [repeats >= 1]\n");
        return 2;
    }
    return drape::run(n, repeats);
}
#endif  // HWY_ONCE
