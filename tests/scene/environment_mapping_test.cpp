#include <gtest/gtest.h>

#include <cmath>

#include "fxrt/scene/environment_mapping.h"

namespace fxrt {
namespace {

std::vector<glm::vec3> sampleDirections(int n) {
    std::vector<glm::vec3> out;
    for (int i = 0; i < n; ++i) {  // Fibonacci sphere
        float z = 1.0f - 2.0f * (i + 0.5f) / n;
        float r = std::sqrt(1.0f - z * z);
        float phi = 2.399963f * i;
        out.push_back({r * std::cos(phi), r * std::sin(phi), z});
    }
    return out;
}

TEST(EnvironmentMapping, DirectionEncodingRoundTrips) {
    for (glm::vec3 d : sampleDirections(500))
        EXPECT_LT(angleBetween(decodeDirection(encodeDirection(d)), d), 1e-6);
}

TEST(EnvironmentMapping, ParaboloidLandmarksMatchTheArticle) {
    // +z is the centre of the front map, -z the centre of the back map.
    EXPECT_NEAR(paraboloidCoords({0, 0, 1}).front.x, 0.5f, 1e-6f);
    EXPECT_NEAR(paraboloidCoords({0, 0, 1}).front.y, 0.5f, 1e-6f);
    EXPECT_NEAR(paraboloidCoords({0, 0, -1}).back.x, 0.5f, 1e-6f);
    // +x is the right rim (u = 1), +y the top row (v = 0: D3D's v runs down), in both maps:
    // the back map is not mirrored in x by the formulas.
    ParaboloidCoords px = paraboloidCoords({1, 0, 0}), py = paraboloidCoords({0, 1, 0});
    EXPECT_NEAR(px.front.x, 1.0f, 1e-6f);
    EXPECT_NEAR(px.back.x, 1.0f, 1e-6f);
    EXPECT_NEAR(py.front.y, 0.0f, 1e-6f);
    EXPECT_NEAR(py.back.y, 0.0f, 1e-6f);
}

TEST(EnvironmentMapping, ParaboloidRoundTripsInBothHemispheres) {
    for (glm::vec3 d : sampleDirections(2000)) {
        ParaboloidCoords c = paraboloidCoords(d);
        bool front = d.z >= 0;
        glm::vec2 uv = front ? c.front : c.back;
        EXPECT_LE(paraboloidRadius(uv), 1.0f + 1e-5f) << "own hemisphere lies inside the disc";
        EXPECT_LT(angleBetween(paraboloidDirection(uv, front), d), 2e-6) << d.x << "," << d.y << "," << d.z;
    }
}

TEST(EnvironmentMapping, CubeCoordsFollowTheGlSpecTable) {
    // OpenGL 4.5 table 8.19 (sc, tc, ma) with s = (sc/|ma| + 1)/2, t = (tc/|ma| + 1)/2.
    for (glm::vec3 d : sampleDirections(2000)) {
        glm::vec3 a = glm::abs(d);
        float sc, tc, ma;
        uint32_t face;
        if (a.x >= a.y && a.x >= a.z) { face = d.x > 0 ? 0 : 1; ma = a.x; sc = d.x > 0 ? -d.z : d.z; tc = -d.y; }
        else if (a.y >= a.z) { face = d.y > 0 ? 2 : 3; ma = a.y; sc = d.x; tc = d.y > 0 ? d.z : -d.z; }
        else { face = d.z > 0 ? 4 : 5; ma = a.z; sc = d.z > 0 ? d.x : -d.x; tc = -d.y; }
        CubeCoords c = cubeCoords(d);
        ASSERT_EQ(c.face, face);
        EXPECT_NEAR(c.uv.x, (sc / ma + 1) / 2, 1e-5f);
        EXPECT_NEAR(c.uv.y, (tc / ma + 1) / 2, 1e-5f);
        EXPECT_LT(angleBetween(cubeDirection(c.face, c.uv), d), 2e-6);
    }
}

TEST(EnvironmentMapping, CubeFaceBasesAreRightTimesUpIsForwardOrMirrored) {
    for (uint32_t f = 0; f < 6; ++f) {
        CubeFaceBasis b = cubeFaceBasis(f);
        // right x up = forward for every face (the faces are seen from outside the cube).
        EXPECT_LT(glm::length(glm::cross(b.right, b.up) - b.forward), 1e-6f) << "face " << f;
    }
}

TEST(EnvironmentMapping, SphereMapRoundTripsAwayFromItsSingularity) {
    EXPECT_NEAR(sphereMapCoords({0, 0, 1}).x, 0.5f, 1e-6f);
    for (glm::vec3 d : sampleDirections(2000)) {
        if (d.z < -0.95f) continue;
        glm::vec2 uv = sphereMapCoords(d);
        EXPECT_LE(glm::length(uv - glm::vec2(0.5f)), 0.5f + 1e-5f);
        EXPECT_LT(angleBetween(sphereMapDirection(uv), d), 5e-5);
    }
}

TEST(EnvironmentMapping, SamplingDensityRatios) {
    // Paraboloid: 4:1 between disc centre and rim; cube: 3*sqrt(3) = 5.196 centre to corner.
    EXPECT_NEAR(paraboloidDensityRatio(512), 4.0, 0.03);
    EXPECT_NEAR(cubeDensityRatio(256), 3.0 * std::sqrt(3.0), 0.05);
}

TEST(EnvironmentMapping, TexelAnglesMatchTheNeighbourSpacing) {
    const uint32_t n = 512;
    auto texel = [&](uint32_t x, uint32_t y) { return glm::vec2((x + 0.5f) / n, (y + 0.5f) / n); };
    double centre = angleBetween(paraboloidDirection(texel(n / 2, n / 2), true), paraboloidDirection(texel(n / 2 + 1, n / 2), true));
    double rim = angleBetween(paraboloidDirection(texel(n - 1, n / 2), true), paraboloidDirection(texel(n - 2, n / 2), true));
    EXPECT_NEAR(centre, paraboloidCentreTexelAngle(n), 0.01 * paraboloidCentreTexelAngle(n));
    EXPECT_NEAR(rim, paraboloidRimTexelAngle(n), 0.02 * paraboloidRimTexelAngle(n));
    const uint32_t m = 256;
    double cube = angleBetween(cubeDirection(4, {(m / 2 + 0.5f) / m, 0.5f}), cubeDirection(4, {(m / 2 - 0.5f) / m, 0.5f}));
    EXPECT_NEAR(cube, cubeCentreTexelAngle(m), 0.01 * cubeCentreTexelAngle(m));
}

TEST(EnvironmentMapping, AngleBetweenIsPreciseForTinyAngles) {
    glm::dvec3 a(1, 0, 0), b(std::cos(1e-7), std::sin(1e-7), 0);
    EXPECT_NEAR(angleBetween(a, b), 1e-7, 1e-12);
    EXPECT_NEAR(angleBetween(a, -a), 3.14159265358979, 1e-9);
}

}  // namespace
}  // namespace fxrt
