#include <gtest/gtest.h>

#include <cmath>

#include "fxrt/scene/environment_mapping.h"
#include "fxrt/scene/primitives.h"

namespace fxrt {
namespace {

glm::vec3 vec3At(const VertexStream& s, uint32_t i) {
    return {s.data[i * s.components], s.data[i * s.components + 1], s.data[i * s.components + 2]};
}

// Every triangle is wound clockwise seen from the side its vertex normals face, as Direct3D
// content is (its counter-clockwise normal points the other way): that is what makes D3D's
// default CullMode (CCW) keep the outside of every mesh.
void expectWindingMatchesNormals(const MeshData& mesh, const char* what) {
    const VertexStream* p = mesh.stream("POSITION0");
    const VertexStream* n = mesh.stream("NORMAL0");
    ASSERT_NE(p, nullptr) << what;
    ASSERT_NE(n, nullptr) << what;
    uint32_t bad = 0, degenerate = 0;
    for (size_t t = 0; t + 2 < mesh.indices.size(); t += 3) {
        uint32_t a = mesh.indices[t], b = mesh.indices[t + 1], c = mesh.indices[t + 2];
        glm::vec3 g = glm::cross(vec3At(*p, b) - vec3At(*p, a), vec3At(*p, c) - vec3At(*p, a));
        if (glm::length(g) < 1e-9f) { ++degenerate; continue; }
        glm::vec3 avg = vec3At(*n, a) + vec3At(*n, b) + vec3At(*n, c);
        if (glm::dot(g, avg) >= 0.0f) ++bad;
    }
    EXPECT_EQ(bad, 0u) << what << ": triangles wound against their normals";
    EXPECT_EQ(degenerate, 0u) << what << ": degenerate triangles";
}

TEST(Primitives, EveryMeshHasTheFourStandardStreams) {
    for (const MeshData& m : {makeUvSphere({}), makeCube(), makePlane(2, 2, 3), makeSkySphere(10), makeFullscreenTriangle()}) {
        for (const char* s : {"POSITION0", "NORMAL0", "TEXCOORD0", "COLOR0"}) {
            const VertexStream* st = m.stream(s);
            ASSERT_NE(st, nullptr) << "missing stream " << s;
            EXPECT_EQ(st->data.size(), size_t(m.vertexCount()) * st->components) << s;
        }
        for (uint32_t i : m.indices) ASSERT_LT(i, m.vertexCount());
    }
}

TEST(Primitives, UvSphereTriangleCountAndWinding) {
    MeshData m = makeUvSphere({1.0f, 32, 16});
    EXPECT_EQ(triangleCount(m), 32u * (2 * 16 - 2)) << "pole caps must be single triangles";
    expectWindingMatchesNormals(m, "outward sphere");
    const VertexStream* p = m.stream("POSITION0");
    const VertexStream* n = m.stream("NORMAL0");
    for (uint32_t i = 0; i < m.vertexCount(); ++i) {
        EXPECT_NEAR(glm::length(vec3At(*p, i)), 1.0f, 1e-5f);
        EXPECT_GT(glm::dot(vec3At(*p, i), vec3At(*n, i)), 0.99f) << "outward normal at vertex " << i;
    }
}

TEST(Primitives, InwardSphereFacesItsCentre) {
    MeshData m = makeSkySphere(5.0f, 16, 8);
    expectWindingMatchesNormals(m, "sky sphere");
    const VertexStream* p = m.stream("POSITION0");
    const VertexStream* n = m.stream("NORMAL0");
    for (uint32_t i = 0; i < m.vertexCount(); ++i)
        EXPECT_LT(glm::dot(vec3At(*p, i), vec3At(*n, i)), -4.9f) << "normal must point inwards at vertex " << i;
}

TEST(Primitives, CubeAndPlaneWindOutwards) {
    expectWindingMatchesNormals(makeCube(0.5f), "cube");
    expectWindingMatchesNormals(makePlane(3, 2, 4), "plane");
    MeshData c = makeCube(0.5f);
    EXPECT_EQ(triangleCount(c), 12u);
    const VertexStream* p = c.stream("POSITION0");
    const VertexStream* n = c.stream("NORMAL0");
    for (uint32_t i = 0; i < c.vertexCount(); ++i)
        EXPECT_NEAR(glm::dot(vec3At(*p, i), vec3At(*n, i)), 0.5f, 1e-6f) << "cube normal points outwards";
}

TEST(Primitives, DirectionSphereColourDecodesToEachVertexDirection) {
    MeshData m = makeDirectionSphere(3.0f, 16, 8);
    const VertexStream* p = m.stream("POSITION0");
    const VertexStream* c = m.stream("COLOR0");
    for (uint32_t i = 0; i < m.vertexCount(); ++i) {
        glm::vec3 col(c->data[i * 4], c->data[i * 4 + 1], c->data[i * 4 + 2]);
        glm::vec3 d = decodeDirection(col);
        EXPECT_GT(glm::dot(d, glm::normalize(vec3At(*p, i))), 1.0f - 1e-6f) << "vertex " << i;
    }
}

TEST(Primitives, MarkerSphereCarriesEachMarkerAtItsDirection) {
    MeshData m = makeMarkerSphere(1.0f, 96, 48);
    const VertexStream* p = m.stream("POSITION0");
    const VertexStream* c = m.stream("COLOR0");
    for (const auto& marker : orientationMarkers()) {
        // The vertex nearest the marker direction must have the marker's colour.
        uint32_t best = 0;
        float bestDot = -2.0f;
        for (uint32_t i = 0; i < m.vertexCount(); ++i) {
            float d = glm::dot(glm::normalize(vec3At(*p, i)), marker.direction);
            if (d > bestDot) { bestDot = d; best = i; }
        }
        glm::vec3 col(c->data[best * 4], c->data[best * 4 + 1], c->data[best * 4 + 2]);
        EXPECT_LT(glm::length(col - marker.color), 1e-6f) << "marker " << marker.name;
    }
    // Colours are pairwise distinct enough to classify after filtering.
    const auto& ms = orientationMarkers();
    for (size_t i = 0; i < ms.size(); ++i) {
        EXPECT_GT(glm::length(ms[i].color - glm::vec3(0.5f)), 0.3f) << ms[i].name << " vs background";
        for (size_t j = i + 1; j < ms.size(); ++j)
            EXPECT_GT(glm::length(ms[i].color - ms[j].color), 0.3f) << ms[i].name << " vs " << ms[j].name;
    }
}

TEST(Primitives, FullscreenTriangleCoversClipSquareWithD3DTexcoords) {
    MeshData m = makeFullscreenTriangle();
    const VertexStream* p = m.stream("POSITION0");
    const VertexStream* t = m.stream("TEXCOORD0");
    ASSERT_EQ(m.vertexCount(), 3u);
    for (uint32_t i = 0; i < 3; ++i) {
        glm::vec3 pos = vec3At(*p, i);
        // D3D: u = (x + 1) / 2, v = (1 - y) / 2.
        EXPECT_FLOAT_EQ(t->data[i * 2], (pos.x + 1) / 2);
        EXPECT_FLOAT_EQ(t->data[i * 2 + 1], (1 - pos.y) / 2);
    }
}

}  // namespace
}  // namespace fxrt
