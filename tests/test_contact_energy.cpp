// A collider that appears under a resting cloth gives it no throw: a box placed into a cloth
// lying on the ground lifts it at a bounded speed (common/depenetration.h) instead of turning a
// deep penetration resolved in one substep into velocity.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "drape/collision.h"
#include "drape/simulation.h"
#include "drape/tunables.h"
#include "test_helpers.h"

namespace drape {
namespace {

double mean_y(const std::vector<Vec3>& x) {
    double s = 0.0;
    for (const Vec3& p : x) s += p.y;
    return s / static_cast<double>(x.size());
}

double max_speed(const std::vector<Vec3>& v) {
    double m = 0.0;
    for (const Vec3& u : v) m = std::max(m, static_cast<double>(std::sqrt(dot(u, u))));
    return m;
}

struct Response {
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
    change(p);
    EXPECT_TRUE(s->set_params(p).ok());
    for (int f = 0; f < after; ++f) {
        EXPECT_TRUE(s->step(1).ok());
        const ParticleState st = s->state();
        r.peak_speed = std::max(r.peak_speed, max_speed(st.v));
        r.peak_y = std::max(r.peak_y, mean_y(st.x));
        r.final_y = mean_y(st.x);
    }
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

}  // namespace
}  // namespace drape
