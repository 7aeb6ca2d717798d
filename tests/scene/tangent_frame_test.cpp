// Tangent frames for normal mapping: tangent along +u of the texture, binormal along the
// bitangent direction the UVs give, both perpendicular to the normal, on every built-in mesh.
#include <gtest/gtest.h>

#include <cmath>

#include "fxrt/scene/primitives.h"
#include "fxrt/scene/tangent_frame.h"

namespace fxrt {
namespace {

glm::vec3 at3(const VertexStream& s, uint32_t i) {
    return {s.data[i * s.components], s.data[i * s.components + 1], s.data[i * s.components + 2]};
}

TEST(TangentFrame, EveryBuiltInMeshHasAnOrthonormalFrame) {
    for (const MeshData& m : {makeUvSphere({}), makeCube(), makePlane(2, 2, 3), makeSkySphere(10), makeFullscreenTriangle()}) {
        const VertexStream* n = m.stream("NORMAL0");
        const VertexStream* t = m.stream("TANGENT0");
        const VertexStream* b = m.stream("BINORMAL0");
        ASSERT_NE(t, nullptr);
        ASSERT_NE(b, nullptr);
        ASSERT_EQ(t->components, 4u);
        ASSERT_EQ(t->data.size(), size_t(m.vertexCount()) * 4);
        ASSERT_EQ(b->data.size(), size_t(m.vertexCount()) * 3);
        for (uint32_t v = 0; v < m.vertexCount(); ++v) {
            const glm::vec3 nv = glm::normalize(at3(*n, v)), tv = at3(*t, v), bv = at3(*b, v);
            ASSERT_NEAR(glm::length(tv), 1.0f, 1e-4f) << v;
            ASSERT_NEAR(glm::dot(nv, tv), 0.0f, 1e-4f) << v;
            ASSERT_NEAR(glm::dot(nv, bv), 0.0f, 1e-4f) << v;
            ASSERT_NEAR(std::abs(t->data[v * 4 + 3]), 1.0f, 0.0f) << "handedness is +-1";
        }
    }
}

TEST(TangentFrame, FollowsTheTextureAxesOfAQuad) {
    // A quad in the xy plane facing +z with u along +x and v along -y (D3D: v grows downwards).
    MeshData m;
    m.streams = {{"POSITION0", 3, {-1, 1, 0, 1, 1, 0, 1, -1, 0, -1, -1, 0}},
                 {"NORMAL0", 3, {0, 0, 1, 0, 0, 1, 0, 0, 1, 0, 0, 1}},
                 {"TEXCOORD0", 2, {0, 0, 1, 0, 1, 1, 0, 1}}};
    m.indices = {0, 1, 2, 0, 2, 3};
    ASSERT_TRUE(addTangentFrame(m));
    const VertexStream& t = *m.stream("TANGENT0");
    const VertexStream& b = *m.stream("BINORMAL0");
    for (uint32_t v = 0; v < 4; ++v) {
        EXPECT_NEAR(t.data[v * 4 + 0], 1.0f, 1e-5f) << "tangent = +u = +x";
        EXPECT_NEAR(at3(b, v).y, -1.0f, 1e-5f) << "binormal = +v = -y";
        EXPECT_EQ(t.data[v * 4 + 3], -1.0f) << "N x T = +y, against +v: mirrored";
    }
}

TEST(TangentFrame, RefusesMeshesWithoutUvsAndKeepsGivenTangents) {
    MeshData noUv;
    noUv.streams = {{"POSITION0", 3, {0, 0, 0, 1, 0, 0, 0, 1, 0}}, {"NORMAL0", 3, {0, 0, 1, 0, 0, 1, 0, 0, 1}}};
    EXPECT_FALSE(addTangentFrame(noUv));
    EXPECT_EQ(noUv.stream("TANGENT0"), nullptr);

    MeshData given;
    given.streams = {{"POSITION0", 3, {0, 0, 0, 1, 0, 0, 0, 1, 0}},
                     {"NORMAL0", 3, {0, 0, 1, 0, 0, 1, 0, 0, 1}},
                     {"TEXCOORD0", 2, {0, 0, 1, 0, 0, 1}},
                     {"TANGENT0", 4, {0, 1, 0, 1, 0, 1, 0, 1, 0, 1, 0, 1}}};
    ASSERT_TRUE(addTangentFrame(given));
    EXPECT_EQ(given.stream("TANGENT0")->data[1], 1.0f) << "the file's tangent is kept";
    EXPECT_NEAR(at3(*given.stream("BINORMAL0"), 0).x, -1.0f, 1e-6f) << "binormal = N x T * w";
}

}  // namespace
}  // namespace fxrt
