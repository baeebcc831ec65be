// Not a test: the study behind tunables.h kDragSpeed. A draped 60x60 cloth of 5 cm cells
// (the issue's), the middle of its edge grabbed and its target moved as a user's mouse might:
// flick (the target jumps 2 m up, held 1 s, let go), throw (the same jump, let go after 1/6 s,
// mid-pull), sideways (2 m along x, let go after 1/4 s) and slow (1 m up over 2 s, held 2 s).
// From the cloth draped 5 s (at rest), for each drag speed (the anchor's, SimParams::drag_speed;
// 1000 m/s is the old drag, the target reached within a few substeps) and with the held
// particle's velocity at release left or bounded (rel v, 0: left), it prints the held particle's and the cloth's largest
// speed while dragging, the kinetic energy at release and the largest after, kinetic plus
// potential at release and after, and how far the centre of mass rises after release above
// the highest the drag took it (> 0: the cloth was thrown above where it was dragged).
// "lift": the cloth lifted whole (the target 4 m up) and let go 0 to 1 s after the anchor
// arrived, while it bounces on the drag spring, at the drag damping given (1/s, SimParams::
// drag_damping; default tunables.h kDragDamping; 0: the spring alone).
//   drape_drag_study [serial|omp] [lift [DAMPING]]
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <string>

#include "drape/metrics.h"
#include "drape/scene.h"
#include "drape/simulation.h"
#include "drape/tunables.h"

namespace drape {
namespace {

struct Sample {
    double kinetic = 0.0, total = 0.0, com_y = 0.0, max_speed = 0.0;
};
Sample sample(const Simulation& s) {
    const ParticleState st = s.state();
    const double g = -s.params().gravity.y;
    Sample e;
    double mass = 0.0;
    for (size_t i = 0; i < st.x.size(); ++i) {
        if (st.inv_mass[i] == 0.0f) continue;
        const double m = 1.0 / st.inv_mass[i], v2 = dot(st.v[i], st.v[i]);
        e.kinetic += 0.5 * m * v2;
        e.com_y += m * st.x[i].y;
        e.max_speed = std::max(e.max_speed, std::sqrt(v2));
        mass += m;
    }
    e.total = e.kinetic + g * e.com_y;
    e.com_y /= mass;
    return e;
}

struct Scenario {
    const char* name;
    Vec3 move;       // where the target goes, from the held particle (m)
    int ramp;        // frames over which it gets there (1: a jump)
    int held;        // frames dragged before letting go
};

// The cloth, 60x60 cells of 5 cm over the sphere, on `backend` with the drag's speed.
std::unique_ptr<Simulation> cloth(const char* backend, float speed, float damping = kDragDamping) {
    GridSpec g;
    g.nx = g.ny = 60;
    g.spacing = 0.05f;
    SimParams p;
    p.drag_speed = speed;
    p.drag_damping = damping;
    SolverOptions o;
    auto made = Simulation::create(build_grid(g).take(), p, backend, SolveMode::Hybrid, o);
    if (!made.ok()) {
        std::fprintf(stderr, "%s\n", made.error().c_str());
        std::exit(1);
    }
    return made.take();
}

// From `rest` (the cloth draped 5 s, at rest), the drag of `sc`; `release_speed` > 0 bounds the
// held particle's velocity at release (the other candidate).
void run(const char* backend, const ParticleState& rest, const Scenario& sc, float speed, float release_speed) {
    auto s = cloth(backend, speed);
    if (!s->restore(rest, 300).ok()) return;
    const int held = 30;
    s->grab_particle(held);
    const Vec3 start = s->positions()[held];
    double held_speed = 0.0, cloth_speed = 0.0, com_drag = -1e300, stretch = 0.0;
    for (int f = 1; f <= sc.held; ++f) {
        const float k = std::min(1.0f, static_cast<float>(f) / static_cast<float>(sc.ramp));
        s->drag_to(start + sc.move * k);
        if (!s->step(1).ok()) return;
        const Sample e = sample(*s);
        held_speed = std::max(held_speed, static_cast<double>(length(s->state().v[held])));
        cloth_speed = std::max(cloth_speed, e.max_speed);
        com_drag = std::max(com_drag, e.com_y);
        stretch = std::max(stretch, static_cast<double>(stretch_error(s->model(), s->positions()).max));
    }
    s->release();
    if (release_speed > 0.0f) {  // the other candidate: the held particle let go at most this fast
        ParticleState st = s->state();
        const float v = length(st.v[held]);
        if (v > release_speed) st.v[held] = st.v[held] * (release_speed / v);
        s->restore(st, s->frame());
    }
    const Sample at = sample(*s);
    double ke_after = 0.0, e_after = -1e300, com_after = -1e300, speed_after = 0.0;
    for (int f = 0; f < 180; ++f) {
        if (!s->step(1).ok()) return;
        const Sample e = sample(*s);
        ke_after = std::max(ke_after, e.kinetic);
        e_after = std::max(e_after, e.total);
        com_after = std::max(com_after, e.com_y);
        speed_after = std::max(speed_after, e.max_speed);
    }
    std::printf("%-7s %-9s %7.0f %5.0f | %7.2f %7.2f %6.2f | %9.1f %9.1f | %10.1f %+9.1f | %+7.3f %6.2f\n", backend,
                sc.name, speed, release_speed, held_speed, cloth_speed, stretch, at.kinetic, ke_after,
                at.total, e_after - at.total, com_after - com_drag, speed_after);
}

// Lift whole (issue 20): from `rest`, the target jumped `lift` m up from the held particle, so
// the anchor rises at drag_speed until the whole cloth hangs from it, then stops; let go
// `after` frames after the anchor arrived, while the cloth may still bounce on the drag spring.
// Prints how far the centre of mass rises after release above its height at release and above
// the highest it reached while dragged, and the kinetic energy at release.
void lift(const char* backend, const ParticleState& rest, float lift_m, int after, float damping) {
    auto s = cloth(backend, kDragSpeed, damping);
    const SimParams& p = s->params();
    if (!s->restore(rest, 300).ok()) return;
    const int held = 30;
    s->grab_particle(held);
    s->drag_to(s->positions()[held] + Vec3{0.0f, lift_m, 0.0f});
    const double arrive_s = lift_m / kDragSpeed;
    const int frames = static_cast<int>(std::ceil(arrive_s / p.frame_dt)) + after;
    const int arrive = frames - after;
    double com_drag = -1e300, stretch = 0.0, com_arrive = 0.0, far_y = 0.0;
    const int far = 60 * 61 + 30;  // the middle of the far edge
    for (int f = 0; f < frames; ++f) {
        if (!s->step(1).ok()) return;
        if (f + 1 == 30) far_y = s->positions()[far].y;  // half a second in: still on the sphere?
        com_drag = std::max(com_drag, sample(*s).com_y);
        if (f + 1 == arrive) com_arrive = sample(*s).com_y;
        stretch = std::max(stretch, static_cast<double>(stretch_error(s->model(), s->positions()).max));
    }
    s->release();
    const Sample at = sample(*s);
    double com_after = -1e300;
    for (int f = 0; f < 120; ++f) {
        if (!s->step(1).ok()) return;
        com_after = std::max(com_after, sample(*s).com_y);
    }
    std::printf("%-7s damping %5.1f lift %4.1f after %3d | stretch %5.2f | far edge 0.5 s %6.3f | com arrive %6.3f | KE rel %8.1f | "
                "com rel %6.3f | rise over release %+7.3f over drag max %+7.3f\n",
                backend, damping, lift_m, after, stretch, far_y, com_arrive, at.kinetic, at.com_y, com_after - at.com_y,
                com_after - com_drag);
}

}  // namespace
}  // namespace drape

int main(int argc, char** argv) {
    using namespace drape;
    const char* backend = argc > 1 ? argv[1] : "serial";
    std::setvbuf(stdout, nullptr, _IOLBF, 0);
    auto drape = cloth(backend, kDragSpeed);
    if (!drape->step(300).ok()) return 1;
    const ParticleState rest = drape->state();
    if (argc > 2 && std::string(argv[2]) == "lift") {
        const float damping = argc > 3 ? std::strtof(argv[3], nullptr) : kDragDamping;
        for (int after = 0; after <= 60; after += 6) lift(backend, rest, 4.0f, after, damping);
        return 0;
    }
    const Scenario scenarios[] = {{"flick", Vec3{0.0f, 2.0f, 0.0f}, 1, 60},
                                  {"throw", Vec3{0.0f, 2.0f, 0.0f}, 1, 10},
                                  {"sideways", Vec3{2.0f, 0.0f, 0.0f}, 1, 15},
                                  {"slow", Vec3{0.0f, 1.0f, 0.0f}, 120, 240}};
    std::printf("backend scenario  speed  rel v | held v  max v  stretch | KE rel    max KE   | E rel      dE after  | "
                "com rise max v after\n");
    for (const Scenario& sc : scenarios) {
        for (float speed : {kMaxDragSpeed, 1.0f, 2.0f, 3.0f, 5.0f}) run(backend, rest, sc, speed, 0.0f);
        run(backend, rest, sc, kMaxDragSpeed, kDragSpeed);  // the old drag, let go at kDragSpeed
        run(backend, rest, sc, kDragSpeed, kDragSpeed);     // both
    }
    return 0;
}
