#include <gtest/gtest.h>

#include "fxrt/scene/primitives.h"
#include "fxrt/scene/sample_scene.h"
#include "fxrt/scene/transforms.h"

namespace fxrt {
namespace {

TEST(SampleScene, DefaultSceneHasTheGeometryBudgetOfTheMeasurements) {
    SampleScene s = SampleScene::build();
    ASSERT_EQ(s.environment.size(), 201u) << "200 objects + sky";
    EXPECT_EQ(s.environment.back().emissive, 1.0f) << "the sky is last and unlit";
    // ~196k triangles a generation pass (200 x 960 + a 64x32 sky).
    EXPECT_EQ(s.environmentTriangles(), 200u * 960u + 64u * 62u);
}

TEST(SampleScene, ObjectsSurroundTheReflectorWithoutTouchingIt) {
    SampleSceneOptions o;
    SampleScene s = SampleScene::build(o);
    int octants[8] = {};
    for (size_t i = 0; i + 1 < s.environment.size(); ++i) {
        const SceneObject& obj = s.environment[i];
        float d = glm::length(obj.boundsCentre - s.reflectorCentre);
        EXPECT_GT(d - obj.boundsRadius, o.reflectorRadius) << "object " << i << " intersects the reflector";
        EXPECT_LE(d, o.outerRadius + 1e-4f);
        glm::vec3 r = obj.boundsCentre - s.reflectorCentre;
        octants[(r.x > 0) + 2 * (r.y > 0) + 4 * (r.z > 0)]++;
    }
    for (int k = 0; k < 8; ++k) EXPECT_GE(octants[k], 10) << "octant " << k << " is nearly empty";
}

TEST(SampleScene, IsDeterministicPerSeed) {
    SampleScene a = SampleScene::build(), b = SampleScene::build();
    SampleSceneOptions o;
    o.seed = 2;
    SampleScene c = SampleScene::build(o);
    ASSERT_EQ(a.environment.size(), b.environment.size());
    for (size_t i = 0; i < a.environment.size(); ++i) EXPECT_EQ(a.environment[i].boundsCentre, b.environment[i].boundsCentre);
    EXPECT_NE(a.environment[0].boundsCentre, c.environment[0].boundsCentre) << "the seed must matter";
}

TEST(SampleScene, ReflectorRotatesAndItsBasisFollows) {
    SampleScene s = SampleScene::build();
    glm::mat4 b0 = paraboloidBasis(s.reflectorWorld(0.0f)), b1 = paraboloidBasis(s.reflectorWorld(2.0f));
    glm::vec3 probe(0, 0, 1);
    EXPECT_GT(glm::length(glm::vec3(b0 * glm::vec4(probe, 0)) - glm::vec3(b1 * glm::vec4(probe, 0))), 0.1f)
        << "the reflector must rotate over time";
}

TEST(SampleScene, HemisphereCullingSkipsOnlyObjectsWhollyBehindThePlane) {
    glm::mat4 basis(1.0f);
    EXPECT_TRUE(sphereBehindHemisphere(basis, {0, 0, -3}, 1.0f, 1.0f));
    EXPECT_FALSE(sphereBehindHemisphere(basis, {0, 0, -3}, 1.0f, -1.0f));
    EXPECT_FALSE(sphereBehindHemisphere(basis, {0, 0, -0.5f}, 1.0f, 1.0f)) << "straddles the plane: both maps need it";
    SampleScene s = SampleScene::build();
    glm::mat4 b = paraboloidBasis(s.reflectorWorld(0.0f));
    int front = 0, back = 0;
    for (const auto& o : s.environment) {
        front += !sphereBehindHemisphere(b, o.boundsCentre, o.boundsRadius, 1.0f);
        back += !sphereBehindHemisphere(b, o.boundsCentre, o.boundsRadius, -1.0f);
    }
    // Roughly half the objects per map (plus the straddlers and the sky in both).
    EXPECT_LT(front, 140);
    EXPECT_LT(back, 140);
    EXPECT_GE(front + back, 201);
}

}  // namespace
}  // namespace fxrt

namespace fxrt {
namespace {

TEST(SampleScene, CubeFaceCullingKeepsEveryObjectInSomeFaceAndDropsMost) {
    SampleScene s = SampleScene::build();
    glm::mat4 b = paraboloidBasis(s.reflectorWorld(1.0f));
    uint32_t drawn = 0;
    for (const auto& o : s.environment) {
        uint32_t faces = 0;
        for (uint32_t f = 0; f < 6; ++f) faces += !sphereOutsideCubeFace(b, f, o.boundsCentre, o.boundsRadius);
        EXPECT_GE(faces, 1u) << "an object must land in at least one face";
        drawn += faces;
    }
    // Most small objects touch one or two faces; the sky touches all six.
    EXPECT_LT(drawn, 201u * 3u);
    EXPECT_TRUE(sphereOutsideCubeFace(glm::mat4(1.0f), 4, {0, 0, -5}, 1.0f)) << "behind +Z";
    EXPECT_FALSE(sphereOutsideCubeFace(glm::mat4(1.0f), 4, {0, 0, 5}, 1.0f)) << "in front of +Z";
    EXPECT_TRUE(sphereOutsideCubeFace(glm::mat4(1.0f), 4, {5, 0, 1}, 1.0f)) << "right of +Z's frustum";
    EXPECT_FALSE(sphereOutsideCubeFace(glm::mat4(1.0f), 4, {5, 0, 4.5f}, 1.0f)) << "straddles +Z's right plane";
}

}  // namespace
}  // namespace fxrt
