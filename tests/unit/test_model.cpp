#include <gtest/gtest.h>

#include <cmath>

#include "drape/model.h"
#include "drape/scene.h"
#include "drape/tunables.h"
#include "test_helpers.h"

namespace drape {

TEST(Grid, CountsMatchTheFormulas) {
    const int sizes[][2] = {{1, 1}, {1, 2}, {2, 1}, {2, 2}, {3, 5}, {7, 4}, {10, 10}, {31, 17}};
    for (auto& s : sizes) {
        const long long nx = s[0], ny = s[1];
        ClothModel m = test::grid(s[0], s[1]);
        EXPECT_EQ(m.num_particles(), (nx + 1) * (ny + 1)) << nx << "x" << ny;
        EXPECT_EQ(m.count(ConstraintType::Stretch), nx * (ny + 1) + (nx + 1) * ny) << nx << "x" << ny;
        EXPECT_EQ(m.count(ConstraintType::Shear), 2 * nx * ny) << nx << "x" << ny;
        EXPECT_EQ(m.count(ConstraintType::Bending), (nx + 1) * (ny - 1) + (ny + 1) * (nx - 1)) << nx << "x" << ny;
        EXPECT_EQ(static_cast<long long>(m.triangles.size()), 2 * nx * ny);
        EXPECT_EQ(validate_model(m), "");
    }
}

TEST(Grid, GeometryIsTheSeedScene) {
    ClothModel m = test::grid(100, 100);
    float xmin = 1e9f, xmax = -1e9f;
    for (const Vec3& p : m.positions) {
        EXPECT_FLOAT_EQ(p.y, 2.2f);
        xmin = std::fmin(xmin, p.x);
        xmax = std::fmax(xmax, p.x);
    }
    EXPECT_NEAR(xmax - xmin, 1.0f, 1e-5f);  // 100 cells x 0.01 m
    EXPECT_NEAR(xmin + xmax, 0.0f, 1e-5f);  // centred
    for (const DistanceConstraint& c : m.constraints) {
        const float expect = c.type == ConstraintType::Stretch ? 0.01f
                             : c.type == ConstraintType::Shear ? 0.01f * std::sqrt(2.0f)
                                                               : 0.02f;
        EXPECT_NEAR(c.rest, expect, 1e-6f);
    }
}

TEST(Grid, RefusesBadSizes) {
    GridSpec s;
    s.nx = 0;
    EXPECT_FALSE(build_grid(s).ok());
    s.nx = -3;
    EXPECT_FALSE(build_grid(s).ok());
    s.nx = s.ny = 5000;  // 25M particles > kMaxParticles
    Result<ClothModel> r = build_grid(s);
    ASSERT_FALSE(r.ok());
    EXPECT_NE(r.error().find("limit"), std::string::npos);
}

TEST(Model, MaxValenceOfAGridIs12) {
    EXPECT_EQ(max_valence(test::grid(10, 10)), 12);
    EXPECT_EQ(max_valence(test::grid(1, 1)), 3);  // a corner of one cell: 2 stretch + 1 shear
}

TEST(Model, ValidationCatchesBrokenModels) {
    ClothModel m = test::grid(2, 2);
    m.constraints[3].b = 999;
    EXPECT_NE(validate_model(m), "");
    m = test::grid(2, 2);
    m.positions[4].x = NAN;
    EXPECT_NE(validate_model(m), "");
    m = test::grid(2, 2);
    m.constraints[0].b = m.constraints[0].a;
    EXPECT_NE(validate_model(m), "");
    m = test::grid(2, 2);
    m.inv_mass[1] = -1.0f;
    EXPECT_NE(validate_model(m), "");
}

TEST(Model, PinsTheTwoCornersOfOneEdge) {
    ClothModel m = test::grid(4, 6);
    apply_pins(m, Pins::TopCorners);
    int pinned = 0;
    for (int i = 0; i < m.num_particles(); ++i)
        if (m.inv_mass[i] == 0.0f) {
            ++pinned;
            EXPECT_TRUE(i == 0 || i == 4) << i;  // the row with the smallest z: ids 0..4
        }
    EXPECT_EQ(pinned, 2);
}

TEST(Model, VertexTrianglesListEveryIncidenceAscending) {
    ClothModel m = test::grid(3, 3);
    Csr vt = vertex_triangles(m);
    ASSERT_EQ(vt.offsets.size(), m.positions.size() + 1);
    EXPECT_EQ(vt.entries.size(), 3 * m.triangles.size());
    for (int i = 0; i < m.num_particles(); ++i)
        for (int k = vt.offsets[i]; k < vt.offsets[i + 1]; ++k) {
            if (k > vt.offsets[i]) {
                EXPECT_LT(vt.entries[k - 1], vt.entries[k]);
            }
            const Triangle& t = m.triangles[vt.entries[k]];
            EXPECT_TRUE(t.v[0] == i || t.v[1] == i || t.v[2] == i);
        }
}

}  // namespace drape
