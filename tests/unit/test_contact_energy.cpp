// A collider that appears under a resting cloth gives it no throw: a box placed into a cloth
// lying on the ground lifts it at a bounded speed (common/depenetration.h) instead of turning a
// deep penetration resolved in one substep into velocity; a narrow one, which the cloth cannot
// rise onto without stretching, leaves it where it is; self-collision switched on over layers
// that already interpenetrate parts them at the same bounded speed.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "drape/collision.h"
#include "drape/scene.h"
#include "drape/simulation.h"
#include "drape/tunables.h"
#include "layered_cloths.h"
#include "test_helpers.h"

namespace drape {
namespace {

double mean_y(const std::vector<Vec3>& x) {
    double s = 0.0;
    for (const Vec3& p : x) s += p.y;
    return s / static_cast<double>(x.size());
}

double kinetic(const ParticleState& st) {
    double e = 0.0;
    for (size_t i = 0; i < st.v.size(); ++i)
        if (st.inv_mass[i] != 0.0f) e += 0.5 / st.inv_mass[i] * static_cast<double>(dot(st.v[i], st.v[i]));
    return e;
}

double max_speed(const std::vector<Vec3>& v) {
    double m = 0.0;
    for (const Vec3& u : v) m = std::max(m, static_cast<double>(std::sqrt(dot(u, u))));
    return m;
}

struct Response {
    double rest_y = 0.0;      // centre of mass before the change
    double rest_kinetic = 0.0;
    double peak_kinetic = 0.0;
    double rest_speed = 0.0;  // fastest particle before the change (at rest: ~0)
    double peak_speed = 0.0;  // fastest particle in any frame after it
    double peak_y = 0.0;      // highest centre of mass after it
    double final_y = 0.0;     // centre of mass at the end, settled
};

// Lets the cloth settle for `settle` frames, applies `change` to the parameters, then follows
// `after` frames.
template <class Change>
Response respond(const ClothModel& m, SimParams p, int settle, Change change, int after, const std::string& backend) {
    auto s = test::sim(m, backend, SolveMode::Hybrid, 0, p);
    EXPECT_TRUE(s->step(settle).ok());
    Response r;
    r.rest_speed = max_speed(s->state().v);
    r.rest_y = mean_y(s->state().x);
    r.rest_kinetic = kinetic(s->state());
    change(p);
    EXPECT_TRUE(s->set_params(p).ok());
    for (int f = 0; f < after; ++f) {
        EXPECT_TRUE(s->step(1).ok());
        const ParticleState st = s->state();
        r.peak_speed = std::max(r.peak_speed, max_speed(st.v));
        r.peak_y = std::max(r.peak_y, mean_y(st.x));
        r.peak_kinetic = std::max(r.peak_kinetic, kinetic(st));
        r.final_y = mean_y(st.x);
    }
    std::printf("%s: speed %.3f -> peak %.3f m/s, centre of mass %.4f -> peak %.4f, final %.4f m, kinetic %.4f -> peak %.4f J\n",
                backend.c_str(), r.rest_speed, r.peak_speed, r.rest_y, r.peak_y, r.final_y, r.rest_kinetic, r.peak_kinetic);
    return r;
}

// 1.2 m of cloth lying on the ground; a box wider than the cloth placed so that its top is
// 5 cm above the ground: every particle is inside, nearest to the top face. Pushed out in one
// substep, the cloth would leave at 90 m/s (without the bound it is 200 m up 2.5 s later).
TEST(ContactEnergy, ABoxPlacedUnderARestingClothLiftsItWithoutAThrow) {
    for (const char* backend : {"serial", "omp"}) {
        SCOPED_TRACE(backend);
        SimParams p;
        p.sphere = false;
        p.friction = 0.5f;
        GridSpec g;
        g.nx = g.ny = 24;
        g.spacing = 0.05f;
        g.height = 0.2f;
        const Response r = respond(build_grid(g).take(), p, 120, [](SimParams& q) {
            q.colliders.push_back(box_collider(Vec3{0.0f, 0.0f, 0.0f}, Vec3{0.8f, 0.05f, 0.8f}));
        }, 150, backend);
        EXPECT_LT(r.rest_speed, 0.05);
        // Lifted at kMaxDepenetrationSpeed (0.2 m/s), never faster than twice that.
        EXPECT_LT(r.peak_speed, 2.0 * kMaxDepenetrationSpeed);
        // It rises onto the box and stays: on top (5 cm plus the thickness), never more than
        // 5 mm above where it settles.
        EXPECT_GT(r.final_y, 0.045);
        EXPECT_LT(r.final_y, 0.06);
        EXPECT_LT(r.peak_y, r.final_y + 0.005);
    }
}

// The default scene's cloth at 40x40 cells of 5 cm, draped on the sphere for 5 s.
ClothModel draped_grid() {
    GridSpec g;
    g.nx = g.ny = 40;
    g.spacing = 0.05f;
    return build_grid(g).take();
}

// Without a new collider the draped cloth still creeps over the sphere (its fastest particle at
// 1.0 m/s in the next 2 s, the centre of mass sinking 6 mm): what the checks below allow for.
constexpr double kDrapeCreep = 1.2;
// The centre of mass may rise by this much (m) while a collider placed through the cloth lifts
// the few particles it holds at kMaxDepenetrationSpeed, as far as the cloth lets them go.
constexpr double kLiftRise = 0.01;

// A 10 cm wall through the sphere, its top 10 cm above the cloth's: the cloth cannot rise onto
// it without stretching. Pushed out through the nearest sides, its particles parted across the
// wall, their edges stretched over it and the cloth was thrown off when they let go (24 m/s,
// the centre of mass 17 cm up). Yielding to the cloth, the wall holds the few it cannot free.
TEST(ContactEnergy, ANarrowWallThroughADrapedClothThrowsNothing) {
    for (const char* backend : {"serial", "omp"}) {
        SCOPED_TRACE(backend);
        const Response r = respond(draped_grid(), SimParams{}, 300, [](SimParams& q) {
            q.colliders.push_back(box_collider(Vec3{0.0f, 1.05f, 0.0f}, Vec3{0.05f, 1.05f, 1.5f}));
        }, 120, backend);
        EXPECT_LT(r.peak_speed, kDrapeCreep);
        EXPECT_LT(r.peak_y, r.rest_y + kLiftRise);
    }
}

// A capsule of 3 cm radius across the sphere's top, its axis at the cloth: particles on either
// side of the axis are pushed out in opposite directions, the narrow box's case in a round
// shape.
TEST(ContactEnergy, AThinCapsuleThroughADrapedClothThrowsNothing) {
    for (const char* backend : {"serial", "omp"}) {
        SCOPED_TRACE(backend);
        const Response r = respond(draped_grid(), SimParams{}, 300, [](SimParams& q) {
            q.colliders.push_back(capsule_collider(Vec3{-1.5f, 2.0f, 0.0f}, Vec3{1.5f, 2.0f, 0.0f}, 0.03f));
        }, 120, backend);
        EXPECT_LT(r.peak_speed, kDrapeCreep);
        EXPECT_LT(r.peak_y, r.rest_y + kLiftRise);
    }
}

// Two 1.2 m cloths draped on the sphere through each other (the second 2.7 cm off the first,
// self-collision off), then self-collision switched on. Each pair pushed apart by its whole
// overlap in one substep threw the layers (12.9 m/s, kinetic energy 0.3 J -> 14 kJ). Parted
// at kMaxDepenetrationSpeed, every particle (mass 1) gains at most about that speed: the
// kinetic energy stays below half the mass times its square, twice over (layers that part
// slide on the sphere as they go).
TEST(ContactEnergy, SelfCollisionSwitchedOnOverInterpenetratingLayersThrowsNothing) {
    GridSpec g;
    g.nx = g.ny = 24;
    g.spacing = 0.05f;
    ClothModel m = build_grid(g).take();
    const int n = m.num_particles();
    add_layer_through(m);
    if (HasFatalFailure()) return;
    const double mass = 2.0 * n;
    for (const char* backend : {"serial", "omp"}) {
        SCOPED_TRACE(backend);
        const Response r = respond(m, SimParams{}, 240, [](SimParams& q) { q.self_collision = true; }, 120, backend);
        const double v = kMaxDepenetrationSpeed;
        EXPECT_LT(r.peak_kinetic, r.rest_kinetic + 2.0 * 0.5 * mass * v * v);
        EXPECT_LT(r.peak_speed, 10.0 * v);
    }
}

}  // namespace
}  // namespace drape
