// Times the CPU kernels on a grid's plan once per SIMD target the machine supports, against
// the serial reference loop, in thread CPU time (which other processes on a shared machine do
// not inflate), and the arithmetic a constraint needs alone (its 2 divisions and 1 square root
// on vectors already in registers): the compute limit of the colored loop here.
//   drape_cpu_study [grid N = 100] [repeats = 15]
// Prints one line per target: ns per constraint solve (colored pass), per particle
// (integrate) and per Jacobi constraint (corrections + gather). Best of `repeats`.
#undef HWY_TARGET_INCLUDE
#define HWY_TARGET_INCLUDE "cpu_kernel_study.cpp"
#include "hwy/foreach_target.h"  // IWYU pragma: keep
#include "hwy/highway.h"

#include <time.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "common/host_cloth.h"
#include "cpu/cpu_kernels.h"
#include "drape/coloring.h"
#include "drape/plan.h"
#include "drape/scene.h"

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

int run(int n, int repeats) {
    HostCloth col = cloth(n, SolveMode::Coloring);
    HostCloth jac = cloth(n, SolveMode::Jacobi);
    const double solves = static_cast<double>(col.plan.constraints.size());
    const double particles = col.n();
    std::printf("grid %dx%d: %d particles, %.0f constraints, %zu colored passes\n", n, n, col.n(), solves,
                col.plan.passes.size());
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
    std::printf("%-10s %5s  colored %5.2f ns/solve  integrate %5.2f ns/particle\n", "reference", "", ref * 1e6 / solves,
                ref_int * 1e6 / particles);
    for (int64_t t : cpu::simd_targets_here()) {
        cpu::force_simd_target(t);
        const cpu::ParticleArrays p = col.particles();
        const cpu::ConstraintArrays k = col.constraints();
        const double colored = best_ms(repeats, [&] {
            for (const Pass& pass : col.plan.passes) cpu::solve_colored(k, p.xw, pass.begin, pass.end);
        });
        const double integ = best_ms(repeats, [&] { cpu::integrate(col.consts, p, 0, col.n(), true); });
        const cpu::ParticleArrays pj = jac.particles();
        const Pass& jp = jac.plan.passes[0];
        const double corr = best_ms(repeats, [&] {
            cpu::jacobi_terms(jac.constraints(), pj.xw, jac.g.data(), jp.begin, jp.end);
        });
        const double gather = best_ms(repeats, [&] {
            cpu::jacobi_rates(jac.consts, jac.plan.adjacency[0], jac.g.data(), jac.rate.data(), 0, jac.n());
            cpu::jacobi_fractions(jac.constraints(), jac.rate.data(), jac.g.data(), jp.begin, jp.end);
            cpu::jacobi_apply(jac.plan.adjacency[0], jac.g.data(), pj.w, pj.xw, 0, jac.n());
        });
        std::printf("%-10s %2d ln  colored %5.2f ns/solve  integrate %5.2f ns/particle  jacobi %5.2f + %5.2f ns/solve\n",
                    cpu::simd_target().c_str(), cpu::simd_lanes(), colored * 1e6 / solves, integ * 1e6 / particles,
                    corr * 1e6 / solves, gather * 1e6 / solves);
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
