// Reference backend. Each stage is the plain loop from the seed's pseudocode; the omp and
// cuda backends must reproduce its results (bitwise on the CPU). Jacobi here scatters each
// constraint's correction into a per-particle sum in constraint order, which is exactly
// the order the parallel backends gather in.
#include "serial/serial_solver.h"

#include <algorithm>
#include <chrono>
#include <cmath>

#include "common/cpu_info.h"
#include "common/host_cloth.h"

namespace drape {
namespace {

class SerialSolver final : public HostSolver {
public:
    BackendInfo info() const override { return BackendInfo{"serial", cpu_model_name(), 1}; }

    void step(int frames) override {
        times_ = StageTimes{};
        const auto start = std::chrono::steady_clock::now();
        StageClock clock;
        for (int f = 0; f < frames; ++f) {
            for (int s = 0; s < cloth_.params.substeps; ++s) {
                integrate();
                clock.mark(times_, Stage::Integrate);
                const auto& P = cloth_.plan.passes;
                const bool rev = g_proto_sym == 2 && (s % 2 == 1);
                for (size_t q = 0; q < P.size(); ++q) {
                    const Pass& pass = rev ? P[P.size() - 1 - q] : P[q];
                    if (pass.independent) {
                        solve_independent(pass);
                        clock.mark(times_, Stage::SolveColored);
                    } else {
                        solve_jacobi(pass);
                        clock.mark(times_, Stage::SolveJacobi);
                    }
                }
                if (g_proto_sym == 1)
                    for (size_t q = P.size() - 1; q-- > 0;)
                        if (P[q].independent) solve_independent(P[q]);
                update_velocities();
                clock.mark(times_, Stage::Velocity);
            }
            cloth_.compute_normals();
            clock.mark(times_, Stage::Normals);
        }
        times_.total_ms =
            std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
    }

private:
    void integrate() {
        for (int i = 0; i < cloth_.n(); ++i) integrate_particle(cloth_.consts, cloth_.w[i], cloth_.x[i], cloth_.v[i], cloth_.prev[i]);
    }

    void solve_independent(const Pass& pass) {
        for (int k = pass.begin; k < pass.end; ++k) {
            const DistanceConstraint& con = cloth_.plan.constraints[k];
            const float wa = cloth_.w[con.a], wb = cloth_.w[con.b];
            const Vec3 g = distance_correction(cloth_.x[con.a], cloth_.x[con.b], wa, wb, con.rest,
                                               cloth_.consts.alpha[static_cast<int>(con.type)]);
            cloth_.x[con.a] += (g_proto_gs * wa) * g;
            cloth_.x[con.b] -= (g_proto_gs * wb) * g;
        }
    }

    void solve_jacobi(const Pass& pass) {
        // Every constraint reads the same positions; corrections are summed, then scaled.
        d_.assign(cloth_.x.size(), Vec3{});
        if (G_.size() != 6 * cloth_.x.size()) G_.assign(6 * cloth_.x.size(), 0.0);
        for (int k = pass.begin; k < pass.end; ++k) {
            const DistanceConstraint& con = cloth_.plan.constraints[k];
            const float wa = cloth_.w[con.a], wb = cloth_.w[con.b];
            Vec3 g = distance_correction(cloth_.x[con.a], cloth_.x[con.b], wa, wb, con.rest,
                                               cloth_.consts.alpha[static_cast<int>(con.type)]);
            if (g_proto_variant == 3) {
                const std::vector<int32_t>& cnt = cloth_.plan.adjacency[pass.adjacency].offsets;
                const int na = cnt[con.a + 1] - cnt[con.a], nb = cnt[con.b + 1] - cnt[con.b];
                g = (cloth_.consts.jacobi_scale / static_cast<float>(na > nb ? na : nb)) * g;
            }
            d_[con.a] += wa * g;
            d_[con.b] -= wb * g;
            if (g_proto_variant >= 5) {
                Vec3 dd = cloth_.x[con.a] - cloth_.x[con.b];
                float len = length(dd);
                if (len > kMinConstraintLength) {
                    Vec3 n = dd * (1.0f / len);
                    double q[6] = {n.x * n.x, n.y * n.y, n.z * n.z, n.x * n.y, n.x * n.z, n.y * n.z};
                    for (int j = 0; j < 6; ++j) { G_[6 * con.a + j] += q[j]; G_[6 * con.b + j] += q[j]; }
                }
            }
        }
        if (g_proto_variant >= 5) {
            for (int i = 0; i < cloth_.n(); ++i) {
                const double* G = &G_[6 * i];
                double bound;
                double fro2 = G[0]*G[0]+G[1]*G[1]+G[2]*G[2]+2*(G[3]*G[3]+G[4]*G[4]+G[5]*G[5]);
                double tr = G[0]+G[1]+G[2];
                if (g_proto_variant == 5) bound = std::sqrt(fro2);
                else if (g_proto_variant == 8) {
                    double a=G[0],b=G[1],c=G[2],d=G[3],e=G[4],f=G[5];
                    double xx=a*a+d*d+e*e, yy=d*d+b*b+f*f, zz=e*e+f*f+c*c, xy=a*d+d*b+e*f, xz=a*e+d*f+e*c, yz=d*e+b*f+f*c;
                    bound = std::sqrt(std::sqrt(xx*xx+yy*yy+zz*zz+2*(xy*xy+xz*xz+yz*yz)));
                }
                else if (g_proto_variant == 7) { double m = tr/3, s2 = fro2/3 - m*m; bound = m + std::sqrt(2*std::max(s2,0.0)); }
                else {  // exact via power iteration (reference)
                    double v[3] = {1, 0.7, 0.3}, lam = 0;
                    for (int it = 0; it < 25; ++it) {
                        double w0 = G[0]*v[0]+G[3]*v[1]+G[4]*v[2], w1 = G[3]*v[0]+G[1]*v[1]+G[5]*v[2], w2 = G[4]*v[0]+G[5]*v[1]+G[2]*v[2];
                        lam = std::sqrt(w0*w0+w1*w1+w2*w2); if (lam == 0) break; v[0]=w0/lam; v[1]=w1/lam; v[2]=w2/lam;
                    }
                    bound = lam;
                }
                float sc = bound > 0 ? static_cast<float>(cloth_.consts.jacobi_scale / bound) : 0.0f;
                cloth_.x[i] += sc * d_[i];
            }
            G_.assign(G_.size(), 0.0);
            return;
        }
        // The scale shrinks for particles with many corrections (tunables.h, kJacobiFullValence).
        const std::vector<int32_t>& count = cloth_.plan.adjacency[pass.adjacency].offsets;
        for (int i = 0; i < cloth_.n(); ++i)
            cloth_.x[i] += jacobi_particle_scale(cloth_.consts.jacobi_scale, count[i + 1] - count[i]) * d_[i];
    }

    void update_velocities() {
        for (int i = 0; i < cloth_.n(); ++i) cloth_.v[i] = substep_velocity(cloth_.consts, cloth_.x[i], cloth_.prev[i]);
    }

    std::vector<Vec3> d_;  // Jacobi sums
    std::vector<double> G_;
};

}  // namespace

std::unique_ptr<Solver> make_serial_solver() { return std::make_unique<SerialSolver>(); }

}  // namespace drape
