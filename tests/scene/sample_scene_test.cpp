#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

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


TEST(SampleScene, LongestEdgeOfAUvSphere) {
    // 32 slices x 16 stacks on a unit sphere: the quads at the equator have sides of
    // 2 sin(pi / 32) both ways, and the longest edge is their diagonal.
    const float side = 2.0f * std::sin(3.14159265f / 32.0f);
    EXPECT_NEAR(longestEdge(makeUvSphere({1.0f, 32, 16})), std::sqrt(2.0f) * side, 0.002f);
    EXPECT_EQ(longestEdge(MeshData{}), 0.0f);
}

// The warp's bow bound: an object enclosing the centre always needs subdivision; one wholly
// beyond the kept region never does; the same object bows ~4x more at the rim than at the
// centre (magnification 1 vs 1/2), and 4x more for twice the edge length.
TEST(SampleScene, SubdivisionBoundGrowsTowardsTheRimAndWithTheEdge) {
    const glm::mat4 basis(1.0f);
    const uint32_t n = 512;
    const float guard = 0.02f;
    EXPECT_TRUE(std::isinf(paraboloidBowTexels(basis, {0, 0, 0}, 50.0f, 1.0f, 1.0f, n, guard)));
    EXPECT_TRUE(sphereNeedsSubdivision(basis, {0, 0, 0}, 50.0f, 0.01f, 1.0f, n, guard, 0.25f)) << "the sky";
    EXPECT_EQ(paraboloidBowTexels(basis, {0, 0, -5}, 0.3f, 0.06f, 1.0f, n, guard), 0.0f) << "behind the front map";
    const float centre = paraboloidBowTexels(basis, {0, 0, 5}, 0.3f, 0.06f, 1.0f, n, guard);
    const float rim = paraboloidBowTexels(basis, {5, 0, 0}, 0.3f, 0.06f, 1.0f, n, guard);
    EXPECT_GT(centre, 0.0f);
    EXPECT_GT(rim, 3.0f * centre) << "centre " << centre << ", rim " << rim;
    const float rimLong = paraboloidBowTexels(basis, {5, 0, 0}, 0.3f, 0.12f, 1.0f, n, guard);
    EXPECT_NEAR(rimLong / rim, 4.0f, 0.3f);
    // The back map sees +z objects as behind it; its rim is the same.
    EXPECT_EQ(paraboloidBowTexels(basis, {0, 0, 5}, 0.3f, 0.06f, -1.0f, n, guard), 0.0f);
    EXPECT_FLOAT_EQ(paraboloidBowTexels(basis, {5, 0, 0}, 0.3f, 0.06f, -1.0f, n, guard), rim);
    // Bow in disc radii ~ L^2 / 8: an edge of angle 0.1 rad at the rim of N = 512 bows
    // ~0.1^2 / 8 * 256 = 0.32 texels (a little more: the bound is taken past the rim).
    const float tenth = paraboloidBowTexels(basis, {10, 0, 0}, 0.01f, 1.0f, 1.0f, n, guard);
    EXPECT_GT(tenth, 0.32f);
    EXPECT_LT(tenth, 0.45f);
}

// The sample scene: its 200 small spheres take the plain pass, the sky the subdividing one.
TEST(SampleScene, OnlyTheSkyNeedsSubdivisionInTheSampleScene) {
    SampleScene s = SampleScene::build();
    const glm::mat4 b = paraboloidBasis(s.reflectorWorld(1.0f));
    for (size_t i = 0; i < s.environment.size(); ++i) {
        const SceneObject& o = s.environment[i];
        const float scale = glm::length(glm::vec3(o.world[0]));
        for (float dir : {1.0f, -1.0f})
            EXPECT_EQ(sphereNeedsSubdivision(b, o.boundsCentre, o.boundsRadius, longestEdge(s.meshes[o.mesh]) * scale, dir, 512,
                                             0.02f, 0.25f),
                      i + 1 == s.environment.size())
                << "object " << i;
    }
}

// Chunks: every triangle once, at most maxTriangles each, every stream copied exactly,
// bounds that hold the chunk's vertices.
TEST(SampleScene, SplitMeshIntoChunksCoversTheMeshWithBoundedChunks) {
    const MeshData sky = makeUvSphere({50.0f, 64, 32});
    const std::vector<MeshChunk> chunks = splitMeshIntoChunks(sky, 128);
    uint32_t triangles = 0;
    for (const MeshChunk& c : chunks) {
        const uint32_t t = uint32_t(c.mesh.indices.size() / 3);
        EXPECT_LE(t, 128u);
        EXPECT_GE(t, 32u) << "median splits keep chunks of similar size";
        triangles += t;
        ASSERT_EQ(c.mesh.streams.size(), sky.streams.size());
        const VertexStream* pos = c.mesh.stream("POSITION0");
        for (size_t v = 0; v < c.mesh.vertexCount(); ++v) {
            const glm::vec3 p(pos->data[3 * v], pos->data[3 * v + 1], pos->data[3 * v + 2]);
            EXPECT_LE(glm::length(p - c.centre), c.radius);
        }
        EXPECT_EQ(c.longestEdge, longestEdge(c.mesh));
        EXPECT_LT(c.radius, 35.0f) << "a patch of the radius-50 sphere, not a ring (radius ~50)";
    }
    EXPECT_EQ(triangles, triangleCount(sky));
    EXPECT_EQ(splitMeshIntoChunks(sky, 100000).size(), 1u);
    EXPECT_EQ(splitMeshIntoChunks(sky, 100000)[0].mesh.indices, sky.indices);
}

// What keeps plain and subdivided chunks crack-free: the bound taken on one edge's own
// sphere (centre its midpoint, radius half its length) never exceeds the bound of the chunk
// that holds it (chunkBowTexels, nor its bounding sphere's), so an edge of a chunk drawn
// plainly is never split by the subdividing GS of its neighbour
// (effects/dual_paraboloid_environment_map.fx, edgeLevelBow). Two skies (the sample's and a
// coarse one, centred and off the reflector's centre), two orientations, both maps.
TEST(SampleScene, AnEdgesBowBoundNeverExceedsItsChunks) {
    for (const MeshData& sky : {makeUvSphere({50.0f, 64, 32}), makeUvSphere({50.0f, 16, 8})})
    for (const glm::mat4& basis : {glm::mat4(1.0f), paraboloidBasis(composeTransform(glm::vec3(0.0f), glm::vec3(0.3f, 1.0f, 0.2f), 0.9f, 1.0f)),
                                   paraboloidBasis(composeTransform(glm::vec3(4.0f, -3.0f, 10.0f), glm::vec3(-0.7f, 0.2f, 0.5f), 2.3f, 1.0f))})
        for (float dir : {1.0f, -1.0f}) {
            const std::vector<MeshChunk> chunks = splitMeshIntoChunks(sky, 64);
            uint32_t plain = 0, subdivided = 0;
            for (const MeshChunk& c : chunks) {
                // Both bounds hold, so the host takes the smaller (ShowcaseRenderer's Chunked).
                const float chunk = std::min(chunkBowTexels(basis, c.points, c.longestEdge, dir, 512, 0.02f),
                                             paraboloidBowTexels(basis, c.centre, c.radius, c.longestEdge, dir, 512, 0.02f));
                (chunk > 0.25f ? subdivided : plain)++;
                const VertexStream* pos = c.mesh.stream("POSITION0");
                auto at = [&](uint32_t i) { return glm::vec3(pos->data[3 * i], pos->data[3 * i + 1], pos->data[3 * i + 2]); };
                for (size_t k = 0; k + 2 < c.mesh.indices.size(); k += 3)
                    for (int e = 0; e < 3; ++e) {
                        const glm::vec3 a = at(c.mesh.indices[k + e]), b = at(c.mesh.indices[k + (e + 1) % 3]);
                        const float len = glm::length(a - b);
                        const float edge = paraboloidBowTexels(basis, 0.5f * (a + b), 0.5f * len, len, dir, 512, 0.02f);
                        EXPECT_LE(edge, chunk * 1.0001f + 1e-6f);
                    }
            }
            if (sky.indices.size() > 1000) EXPECT_GT(plain, 0u) << "the chunks near the map's centre";
            EXPECT_GT(subdivided, 0u) << "the chunks along the rim";
        }
}

TEST(SampleScene, FrontToBackOrderPutsTheNearestFirstAndTheSkyLast) {
    SampleScene s = SampleScene::build();
    std::vector<size_t> order = frontToBackOrder(s.environment, s.reflectorCentre);
    ASSERT_EQ(order.size(), s.environment.size());
    EXPECT_EQ(order.back(), s.environment.size() - 1) << "the sky encloses the centre: last";
    float last = 0.0f;
    for (size_t k = 0; k + 1 < order.size(); ++k) {
        const SceneObject& o = s.environment[order[k]];
        const float d = glm::length(o.boundsCentre - s.reflectorCentre) - o.boundsRadius;
        EXPECT_GE(d, last) << "position " << k;
        last = d;
    }
    std::vector<size_t> sorted = order;
    std::sort(sorted.begin(), sorted.end());
    for (size_t k = 0; k < sorted.size(); ++k) EXPECT_EQ(sorted[k], k) << "a permutation";
}

}  // namespace
}  // namespace fxrt
