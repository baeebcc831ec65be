// The scene's sphere and ground are ordinary colliders resolved before the solve
// (drape/scene_colliders.h): the same scene with them given as colliders of the list runs bit
// for bit alike on every backend and mode, the choice of stage changes the run, and the report
// and scene files list them as colliders.
#include <gtest/gtest.h>

#include <string>

#include "drape/metrics.h"
#include "drape/report.h"
#include "drape/scene_colliders.h"
#include "drape/scene_file.h"
#include "test_helpers.h"

namespace drape {
namespace {

// A cloth that lands half on the sphere and half on the ground within the run.
SimParams off_centre_scene() {
    SimParams p;
    p.sphere_center = Vec3{0.45f, 0.35f, 0.0f};
    p.sphere_radius = 0.5f;
    return p;
}

constexpr int kFrames = 70;

struct SceneOutcome {
    uint64_t hash = 0;
    double min_y = 0.0;
};

// 1.2 m of cloth at 1.2 m: its right part lands on the sphere, its left part hangs to the ground.
ClothModel cloth() {
    GridSpec g;
    g.nx = g.ny = 24;
    g.spacing = 0.05f;
    g.height = 1.2f;
    Result<ClothModel> m = build_grid(g);
    EXPECT_TRUE(m.ok()) << m.error();
    return m.take();
}

SceneOutcome run(const SimParams& p, const std::string& backend, SolveMode mode, int threads) {
    auto s = test::sim(cloth(), backend, mode, threads, p);
    if (!s) return {};
    EXPECT_TRUE(s->step(kFrames).ok());
    return {state_hash(s->positions()), position_stats(s->positions(), p).min_y};
}

struct Backend {
    const char* name;
    int threads;
};
const Backend kBackends[] = {{"serial", 0}, {"omp", 2}};

TEST(OneColliderList, TheBuiltInSphereIsABeforeSolveSphereCollider) {
    const SimParams builtin = off_centre_scene();
    SimParams listed = builtin;  // the same sphere, as the list's collider resolved before the solve
    listed.sphere = false;
    listed.colliders.push_back(sphere_collider(builtin.sphere_center, builtin.sphere_radius));
    listed.colliders.back().resolve = ColliderResolve::BeforeSolve;
    SimParams after = listed;  // and resolved after the solve instead: other bits
    after.colliders.back().resolve = ColliderResolve::AfterSolve;
    for (const Backend& b : kBackends)
        for (SolveMode mode : test::kAllModes) {
            const std::string what = std::string(b.name) + " " + std::to_string(b.threads) + " " + to_string(mode);
            const SceneOutcome a = run(builtin, b.name, mode, b.threads);
            EXPECT_LT(a.min_y, 0.02) << what;  // the cloth reached the ground too
            EXPECT_EQ(a.hash, run(listed, b.name, mode, b.threads).hash) << what;
            EXPECT_NE(a.hash, run(after, b.name, mode, b.threads).hash) << what;
        }
}

TEST(OneColliderList, TheGroundIsABeforeSolvePlaneCollider) {
    const SimParams builtin = off_centre_scene();
    SimParams listed = builtin;
    listed.ground = false;
    listed.colliders.push_back(plane_collider(0.0f, ColliderResolve::BeforeSolve));
    SimParams after = listed;
    after.colliders.back().resolve = ColliderResolve::AfterSolve;
    for (SolveMode mode : test::kAllModes) {
        const SceneOutcome a = run(builtin, "omp", mode, 2);
        EXPECT_EQ(a.hash, run(listed, "omp", mode, 2).hash) << to_string(mode);
        EXPECT_EQ(a.hash, run(listed, "serial", mode, 0).hash) << to_string(mode);
        EXPECT_NE(a.hash, run(after, "serial", mode, 0).hash) << to_string(mode);
    }
}

TEST(OneColliderList, OneListInTheSolversOrder) {
    SimParams p;
    p.colliders.push_back(box_collider(Vec3{0, 0.2f, 0}, Vec3{0.1f, 0.1f, 0.1f}));
    p.colliders.push_back(sphere_collider(Vec3{1, 0.2f, 0}, 0.2f));
    p.colliders.back().resolve = ColliderResolve::BeforeSolve;
    const std::vector<Collider> all = scene_colliders(p);
    ASSERT_EQ(all.size(), 4u);  // the sphere, the list, the ground
    EXPECT_EQ(all[0].type, ColliderType::Sphere);
    EXPECT_EQ(all[0].resolve, ColliderResolve::BeforeSolve);
    EXPECT_EQ(all[1].type, ColliderType::Box);
    EXPECT_EQ(all[3].type, ColliderType::Plane);
    EXPECT_EQ(all[3].resolve, ColliderResolve::BeforeSolve);
    const std::vector<std::string> names = scene_collider_names(p);
    EXPECT_EQ(names, (std::vector<std::string>{"Sphere", "Box_1", "Sphere_2", "Ground"}));
    const std::vector<Collider> after = after_solve_colliders(p);  // the contact stage's
    ASSERT_EQ(after.size(), 1u);
    EXPECT_EQ(after[0].type, ColliderType::Box);
    p.sphere = p.ground = false;
    EXPECT_EQ(scene_colliders(p).size(), 2u);
}

TEST(OneColliderList, TheReportListsTheSphereAndGroundAsColliders) {
    SimParams p;
    p.colliders.push_back(box_collider(Vec3{0, 0.2f, 0}, Vec3{0.1f, 0.1f, 0.1f}));
    auto s = test::sim(test::grid(8, 8), "serial", SolveMode::Coloring, 0, p);
    ASSERT_TRUE(s);
    const nlohmann::json r = make_report(*s, {}, "");
    EXPECT_EQ(r["colliders"], 3);
    ASSERT_EQ(r["collider_list"].size(), 3u);
    EXPECT_EQ(r["collider_list"][0]["name"], "Sphere");
    EXPECT_EQ(r["collider_list"][0]["type"], "sphere");
    EXPECT_EQ(r["collider_list"][0]["resolve"], "before_solve");
    EXPECT_EQ(r["collider_list"][1]["name"], "Box_1");
    EXPECT_EQ(r["collider_list"][1]["resolve"], "after_solve");
    EXPECT_EQ(r["collider_list"][2]["name"], "Ground");
    EXPECT_EQ(r["collider_list"][2]["type"], "plane");
}

TEST(OneColliderList, SceneFilesSayWhenAColliderActs) {
    const std::string text = R"({"sphere": {"on": false}, "colliders": [
        {"type": "sphere", "center": [0, 1, 0], "radius": 0.4, "resolve": "before_solve"},
        {"type": "plane", "center": [0, -1, 0]}]})";
    Result<SceneDesc> s = parse_scene_file(text);
    ASSERT_TRUE(s.ok()) << s.error();
    ASSERT_EQ(s.value().params.colliders.size(), 2u);
    EXPECT_EQ(s.value().params.colliders[0].resolve, ColliderResolve::BeforeSolve);
    EXPECT_EQ(s.value().params.colliders[1].type, ColliderType::Plane);
    EXPECT_EQ(s.value().params.colliders[1].center.y, -1.0f);
    EXPECT_EQ(s.value().params.colliders[1].resolve, ColliderResolve::AfterSolve);
    const std::string written = write_scene_file(s.value());  // read back the same
    Result<SceneDesc> again = parse_scene_file(written);
    ASSERT_TRUE(again.ok()) << again.error();
    EXPECT_EQ(again.value().params.colliders[0].resolve, ColliderResolve::BeforeSolve);
    EXPECT_EQ(written.find("after_solve"), std::string::npos);  // the default is not written
}

TEST(OneColliderList, OnlyStillSpheresAndPlanesActBeforeTheSolve) {
    auto refused = [](const std::string& collider, const std::string& why) {
        Result<SceneDesc> s = parse_scene_file(R"({"colliders": [)" + collider + "]}");
        ASSERT_FALSE(s.ok()) << collider;
        EXPECT_NE(s.error().find(why), std::string::npos) << s.error();
    };
    refused(R"({"type": "box", "resolve": "before_solve"})", "cannot be resolved before the solve");
    refused(R"({"type": "sphere", "resolve": "during"})", "unknown resolve 'during'");
    refused(R"({"type": "sphere", "resolve": "before_solve", "motion": {"velocity": [1, 0, 0]}})", "cannot move");
    std::string many;
    for (int k = 0; k < kMaxIntegrateColliders - 1; ++k)  // with the sphere and ground: one too many
        many += std::string(k ? ", " : "") + R"({"type": "sphere", "resolve": "before_solve"})";
    refused(many, "at most " + std::to_string(kMaxIntegrateColliders) + " colliders resolved before the solve");
}

}  // namespace
}  // namespace drape
