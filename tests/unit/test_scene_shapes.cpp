// The scene shapes beyond a flat cloth: a folded start (flat rest shape, folded start
// positions) that does not fight its own constraints, copies of a cloth, and mesh colliders
// named by file in the scene description.
#include <gtest/gtest.h>

#include <cmath>
#include <set>

#include "collision_scenes.h"
#include "drape/collision.h"
#include "drape/metrics.h"
#include "drape/scene.h"
#include "drape/simulation.h"

namespace drape {
namespace {

ClothModel built(const SceneDesc& d) {
    Result<ClothModel> m = build_cloth(d);
    EXPECT_TRUE(m.ok()) << m.error();
    return m.ok() ? m.take() : ClothModel{};
}

std::unique_ptr<Simulation> simulate(const SceneDesc& d, const std::string& backend = "serial") {
    SceneDesc s = d;
    s.solve.backend = backend;
    auto sim = create_simulation(s, built(s));
    EXPECT_TRUE(sim.ok()) << sim.error();
    return sim.ok() ? sim.take() : nullptr;
}

float distance(const std::vector<Vec3>& x, const DistanceConstraint& c) { return length(x[c.a] - x[c.b]); }

TEST(FoldedStart, RestShapeStaysFlatAndTheStartHasALayerPerPanel) {
    const SceneDesc d = scenes::folded_scene(false);
    const ClothModel flat = build_grid(d.grid).take();
    const ClothModel m = built(d);
    ASSERT_EQ(m.start.size(), m.positions.size());
    for (size_t i = 0; i < m.positions.size(); ++i)  // the rest shape is the flat grid, bit for bit
        ASSERT_TRUE(m.positions[i].x == flat.positions[i].x && m.positions[i].y == flat.positions[i].y &&
                    m.positions[i].z == flat.positions[i].z);
    ASSERT_EQ(m.constraints.size(), flat.constraints.size());
    for (size_t k = 0; k < m.constraints.size(); ++k) EXPECT_EQ(m.constraints[k].rest, flat.constraints[k].rest);
    // Three layers about 8 cm apart, the lowest at the grid's height.
    std::set<long> levels;
    float lowest = 1e30f;
    for (const Vec3& p : m.start) {
        lowest = std::min(lowest, p.y);
        levels.insert(std::lround((p.y - d.grid.height) / 0.005f));
    }
    EXPECT_FLOAT_EQ(lowest, d.grid.height);
    int on_layers = 0;
    for (const Vec3& p : m.start)
        for (int layer = 0; layer < 3; ++layer)
            if (std::fabs(p.y - d.grid.height - layer * 0.08f) < 0.01f) ++on_layers;
    EXPECT_GT(on_layers, m.num_particles() * 3 / 4) << "most particles lie on one of the three layers";
    EXPECT_EQ(m.start_positions().data(), m.start.data());
    EXPECT_EQ(flat.start_positions().data(), flat.positions.data());
}

TEST(FoldedStart, KeepsEveryStretchAndShearLengthAndBendsOnlyAtTheFolds) {
    const ClothModel m = built(scenes::folded_scene(false));
    int bent = 0;
    for (const DistanceConstraint& c : m.constraints) {
        const float d = distance(m.start, c);
        if (c.type != ConstraintType::Bending) {
            // Float rounding of coordinates near 0.5 m only (a circular arc of the same gap would
            // shorten the edges across it by 1 %).
            ASSERT_NEAR(d, c.rest, 1e-5f * c.rest) << "constraint " << c.a << "-" << c.b << " starts strained";
        } else {
            EXPECT_LE(d, c.rest * (1.0f + 1e-5f)) << "a bending constraint starts stretched";
            bent += d < c.rest * 0.999f ? 1 : 0;
        }
    }
    // Bending constraints along x across the folds' turns: 41 rows, a few per turn, 2 turns.
    EXPECT_GT(bent, 0);
    EXPECT_LT(bent, 41 * 2 * 8);
}

TEST(FoldedStart, DoesNotFightItsOwnConstraints) {
    // Gravity, ground and contacts off: a start that matched its constraints barely moves,
    // and self-collision finds nothing to push (the layers start more than 2 radii apart).
    for (bool self : {false, true}) {
        SceneDesc d = scenes::folded_scene(self);
        d.params.gravity = Vec3{};
        d.params.ground = false;
        auto sim = simulate(d);
        ASSERT_TRUE(sim);
        const float r = effective_collision_radius(sim->model(), 0.0f);
        EXPECT_EQ(count_close_pairs(sim->model(), sim->model().start, r, 2.0f * r), 0) << "layers start in contact";
        // One frame: 0.002 m/s here (the soft bending easing the folds); a start stretched by
        // only 0.1 % along x gives 0.03 m/s, by 1 % 0.3 m/s.
        ASSERT_TRUE(sim->step(1).ok());
        float fastest = 0.0f;
        for (const Vec3& v : sim->solver().get_state().v) fastest = std::max(fastest, length(v));
        EXPECT_LT(fastest, 0.01f) << "self-collision " << self << ": the start fights the constraints";
        ASSERT_TRUE(sim->step(29).ok());
        EXPECT_LT(stretch_error(sim->model(), sim->positions()).max, 0.01);
    }
}

TEST(FoldedStart, SelfCollisionKeepsTheLayersApartOnTheGround) {
    // The layers were far apart at rest, so self-collision keeps them apart; without it they
    // sink into each other on the ground.
    long long close[2] = {0, 0};
    for (bool self : {false, true}) {
        auto sim = simulate(scenes::folded_scene(self, 24));
        ASSERT_TRUE(sim);
        ASSERT_TRUE(sim->step(120).ok());
        const float r = effective_collision_radius(sim->model(), 0.0f);
        close[self] = count_close_pairs(sim->model(), sim->positions(), r, r);
    }
    EXPECT_GT(close[0], 50);
    EXPECT_EQ(close[1], 0);
}

TEST(FoldedStart, ResetReturnsToTheFoldOnEveryBackend) {
    for (const char* backend : {"serial", "omp"}) {
        auto sim = simulate(scenes::folded_scene(true, 16), backend);
        ASSERT_TRUE(sim);
        ASSERT_TRUE(sim->step(20).ok());
        sim->reset();
        EXPECT_EQ(state_hash(sim->positions()), state_hash(sim->model().start)) << backend;
    }
    auto a = simulate(scenes::folded_scene(true, 16), "serial");
    auto b = simulate(scenes::folded_scene(true, 16), "omp");
    ASSERT_TRUE(a && b);
    ASSERT_TRUE(a->step(60).ok() && b->step(60).ok());
    EXPECT_EQ(state_hash(a->positions()), state_hash(b->positions()));
}

TEST(FoldedStart, RefusesFoldsThatDoNotFitOrACurvedCloth) {
    ClothModel m = build_grid(scenes::folded_scene(false).grid).take();
    FoldSpec f;
    f.folds = 20;
    f.gap = 0.08f;
    Status s = fold_cloth(m, f);
    EXPECT_FALSE(s.ok());
    EXPECT_NE(s.error.find("do not fit"), std::string::npos) << s.error;
    f.folds = 1;
    f.gap = -1.0f;
    EXPECT_FALSE(fold_cloth(m, f).ok());
    f.gap = 0.08f;
    m.positions[5].y += 0.1f;
    s = fold_cloth(m, f);
    EXPECT_NE(s.error.find("flat"), std::string::npos) << s.error;
    EXPECT_TRUE(m.start.empty()) << "a refused fold leaves the cloth as it was";
}

TEST(Copies, AppendTurnedAndRaisedCopiesThatCollideWithEachOther) {
    SceneDesc d;
    d.grid.nx = d.grid.ny = 20;
    d.grid.spacing = 0.05f;
    d.copies.count = 3;
    const ClothModel one = build_grid(d.grid).take();
    const ClothModel m = built(d);
    ASSERT_EQ(m.num_particles(), 3 * one.num_particles());
    ASSERT_EQ(m.num_constraints(), 3 * one.num_constraints());
    ASSERT_EQ(m.triangles.size(), 3 * one.triangles.size());
    EXPECT_EQ(validate_model(m), "");
    const int n = one.num_particles();
    for (int i = 0; i < n; ++i) {
        const Vec3 p = one.positions[i], q = m.positions[n + i];
        EXPECT_NEAR(q.y, p.y + 0.3f, 1e-5f);
        // Turned 45 degrees about the vertical through the centre (the origin).
        EXPECT_NEAR(q.x, std::sqrt(0.5f) * (p.x - p.z), 1e-5f);
        EXPECT_NEAR(q.z, std::sqrt(0.5f) * (p.x + p.z), 1e-5f);
    }
    for (size_t k = 0; k < one.constraints.size(); ++k) {
        const DistanceConstraint& c = m.constraints[2 * one.constraints.size() + k];
        EXPECT_EQ(c.a, one.constraints[k].a + 2 * n);
        EXPECT_NEAR(distance(m.positions, c), c.rest, 1e-5f);
    }
    d.params.sphere = false;
    d.params.self_collision = true;
    auto sim = simulate(d);
    ASSERT_TRUE(sim);
    ASSERT_TRUE(sim->step(90).ok());
    const float r = effective_collision_radius(sim->model(), 0.0f);
    EXPECT_EQ(count_close_pairs(sim->model(), sim->positions(), r, r), 0);
    d.copies.count = kMaxCopies + 1;
    EXPECT_FALSE(build_cloth(d).ok());
}

TEST(SceneColliders, TypesByName) {
    for (ColliderType t : {ColliderType::Sphere, ColliderType::Box, ColliderType::Capsule, ColliderType::Mesh,
                           ColliderType::Plane})
        EXPECT_EQ(parse_collider_type(to_string(t)).value(), t);
    const Result<ColliderType> bad = parse_collider_type("cone");
    ASSERT_FALSE(bad.ok());
    EXPECT_NE(bad.error().find("sphere, box, capsule, mesh or plane"), std::string::npos) << bad.error();
}

TEST(SceneColliders, MeshCollidersAreReadOnceFromTheirFiles) {
    SceneDesc d;
    Collider table;
    table.type = ColliderType::Mesh;
    table.mesh_file = std::string(DRAPE_COLLIDER_DIR) + "/table.obj";
    table.mesh_scale = 0.5f;
    d.params.colliders = {box_collider(Vec3{0, 1, 0}, Vec3{0.1f, 0.1f, 0.1f}), table};
    EXPECT_NE(validate_params(d.params), "") << "an unread mesh collider is not usable yet";
    ASSERT_TRUE(load_colliders(d).ok());
    ASSERT_TRUE(d.params.colliders[1].mesh);
    EXPECT_EQ(d.params.colliders[1].mesh->name, "table.obj");
    EXPECT_NEAR(d.params.colliders[1].mesh->max.y, 0.38f, 1e-3f) << "scaled by mesh_scale";
    EXPECT_EQ(validate_params(d.params), "");
    const ColliderMesh* first = d.params.colliders[1].mesh.get();
    ASSERT_TRUE(load_colliders(d).ok());
    EXPECT_EQ(d.params.colliders[1].mesh.get(), first) << "read again";

    SceneDesc bad;
    Collider missing;
    missing.type = ColliderType::Mesh;
    missing.mesh_file = "no/such/file.obj";
    bad.params.colliders = {box_collider(Vec3{}, Vec3{1, 1, 1}), missing};
    Status s = load_colliders(bad);
    EXPECT_NE(s.error.find("collider 2"), std::string::npos) << s.error;
    EXPECT_NE(s.error.find("no/such/file.obj"), std::string::npos) << s.error;
    bad.params.colliders[1].mesh_file = table.mesh_file;
    bad.params.colliders[1].mesh_scale = 0.0f;
    EXPECT_NE(load_colliders(bad).error.find("scale"), std::string::npos);
}

}  // namespace
}  // namespace drape
