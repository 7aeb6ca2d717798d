#include "fxrt/scene/primitives.h"

#include <algorithm>
#include <cmath>
#include <functional>

#include <glm/gtc/constants.hpp>

#include "fxrt/scene/environment_mapping.h"
#include "fxrt/scene/tangent_frame.h"

namespace fxrt {
namespace {

// Builds the four standard streams vertex by vertex.
class MeshBuilder {
public:
    MeshBuilder() {
        m_mesh.streams = {{"POSITION0", 3, {}}, {"NORMAL0", 3, {}}, {"TEXCOORD0", 2, {}}, {"COLOR0", 4, {}}};
    }
    uint32_t add(glm::vec3 p, glm::vec3 n, glm::vec2 uv, glm::vec4 c) {
        auto push = [](VertexStream& s, std::initializer_list<float> v) { s.data.insert(s.data.end(), v); };
        push(m_mesh.streams[0], {p.x, p.y, p.z});
        push(m_mesh.streams[1], {n.x, n.y, n.z});
        push(m_mesh.streams[2], {uv.x, uv.y});
        push(m_mesh.streams[3], {c.r, c.g, c.b, c.a});
        return m_count++;
    }
    // Callers list each triangle counter-clockwise seen from the side its normals face; it is
    // stored clockwise, as Direct3D content is wound, so D3D's default CullMode (CCW) keeps
    // the outside and SV_IsFrontFace/VFACE is true there.
    void triangle(uint32_t a, uint32_t b, uint32_t c) { m_mesh.indices.insert(m_mesh.indices.end(), {a, c, b}); }
    // Every built-in mesh carries a tangent frame, so normal-mapping effects can draw on it.
    MeshData take() {
        addTangentFrame(m_mesh);
        return std::move(m_mesh);
    }

private:
    MeshData m_mesh;
    uint32_t m_count = 0;
};

// A UV sphere whose vertex colour is a function of the unit direction.
MeshData sphere(float radius, uint32_t slices, uint32_t stacks, bool inward,
                const std::function<glm::vec4(glm::vec3)>& colorOf) {
    slices = std::max(slices, 3u);
    stacks = std::max(stacks, 2u);
    MeshBuilder b;
    const float pi = glm::pi<float>();
    for (uint32_t i = 0; i <= stacks; ++i) {
        float theta = pi * float(i) / float(stacks);
        for (uint32_t j = 0; j <= slices; ++j) {
            float phi = 2.0f * pi * float(j) / float(slices);
            glm::vec3 d(std::sin(theta) * std::cos(phi), std::cos(theta), std::sin(theta) * std::sin(phi));
            if (i == 0) d = {0, 1, 0};          // exact poles: no sliver of error at the rim
            if (i == stacks) d = {0, -1, 0};
            b.add(d * radius, inward ? -d : d, {float(j) / float(slices), float(i) / float(stacks)}, colorOf(d));
        }
    }
    // Quad (a = (i,j), b = (i+1,j), c = (i+1,j+1), d = (i,j+1)): a,c,b winds
    // counter-clockwise seen from outside. Pole triangles that would be degenerate are skipped.
    for (uint32_t i = 0; i < stacks; ++i)
        for (uint32_t j = 0; j < slices; ++j) {
            uint32_t a = i * (slices + 1) + j, bb = a + slices + 1, c = bb + 1, d = a + 1;
            if (i != stacks - 1) inward ? b.triangle(a, bb, c) : b.triangle(a, c, bb);
            if (i != 0) inward ? b.triangle(a, c, d) : b.triangle(a, d, c);
        }
    return b.take();
}

glm::vec3 skyColor(glm::vec3 d) {
    const glm::vec3 zenith(0.18f, 0.36f, 0.78f), horizon(0.82f, 0.88f, 0.95f);
    const glm::vec3 groundNear(0.46f, 0.40f, 0.33f), groundFar(0.16f, 0.14f, 0.12f);
    glm::vec3 c = d.y >= 0 ? glm::mix(horizon, zenith, std::pow(d.y, 0.55f))
                           : glm::mix(groundNear, groundFar, std::pow(-d.y, 0.5f));
    // A warm sun glow and a faint magenta dusk opposite it, so no two directions look alike.
    const glm::vec3 sun = glm::normalize(glm::vec3(0.6f, 0.45f, 0.35f));
    float s = glm::dot(d, sun);
    c += glm::vec3(1.0f, 0.75f, 0.4f) * std::exp((s - 1.0f) * 10.0f) * 0.9f;
    c += glm::vec3(0.35f, 0.05f, 0.3f) * std::exp((-s - 1.0f) * 3.0f) * 0.6f;
    return glm::clamp(c, glm::vec3(0.0f), glm::vec3(1.0f));
}

}  // namespace

MeshData makeUvSphere(const SphereOptions& o) {
    return sphere(o.radius, o.slices, o.stacks, o.inward, [&](glm::vec3) { return o.color; });
}

MeshData makeCube(float h, glm::vec4 color) {
    MeshBuilder b;
    for (uint32_t face = 0; face < 6; ++face) {
        CubeFaceBasis f = cubeFaceBasis(face);  // right x up = forward: CCW seen from outside
        glm::vec3 c = f.forward * h;
        uint32_t v0 = b.add(c + (-f.right - f.up) * h, f.forward, {0, 1}, color);
        uint32_t v1 = b.add(c + (f.right - f.up) * h, f.forward, {1, 1}, color);
        uint32_t v2 = b.add(c + (f.right + f.up) * h, f.forward, {1, 0}, color);
        uint32_t v3 = b.add(c + (-f.right + f.up) * h, f.forward, {0, 0}, color);
        b.triangle(v0, v1, v2);
        b.triangle(v0, v2, v3);
    }
    return b.take();
}

MeshData makePlane(float width, float depth, uint32_t divisions, glm::vec4 color) {
    divisions = std::max(divisions, 1u);
    MeshBuilder b;
    for (uint32_t i = 0; i <= divisions; ++i)
        for (uint32_t j = 0; j <= divisions; ++j) {
            float u = float(j) / divisions, v = float(i) / divisions;
            b.add({(u - 0.5f) * width, 0.0f, (v - 0.5f) * depth}, {0, 1, 0}, {u, v}, color);
        }
    for (uint32_t i = 0; i < divisions; ++i)
        for (uint32_t j = 0; j < divisions; ++j) {
            uint32_t a = i * (divisions + 1) + j, c = a + divisions + 1;
            // Seen from +y, +x is right and -z is up: (a, c, c+1) is counter-clockwise.
            b.triangle(a, c, c + 1);
            b.triangle(a, c + 1, a + 1);
        }
    return b.take();
}

MeshData makeSkySphere(float radius, uint32_t slices, uint32_t stacks) {
    return sphere(radius, slices, stacks, true, [](glm::vec3 d) { return glm::vec4(skyColor(d), 1.0f); });
}

MeshData makeDirectionSphere(float radius, uint32_t slices, uint32_t stacks) {
    return sphere(radius, slices, stacks, true, [](glm::vec3 d) { return glm::vec4(encodeDirection(d), 1.0f); });
}

const std::array<OrientationMarker, 14>& orientationMarkers() {
    static const float k = 1.0f / std::sqrt(3.0f);
    static const std::array<OrientationMarker, 14> markers = {{
        {"+x", {1, 0, 0}, {1.0f, 0.0f, 0.0f}},
        {"-x", {-1, 0, 0}, {0.0f, 1.0f, 1.0f}},
        {"+y", {0, 1, 0}, {0.0f, 1.0f, 0.0f}},
        {"-y", {0, -1, 0}, {1.0f, 0.0f, 1.0f}},
        {"+z", {0, 0, 1}, {0.0f, 0.0f, 1.0f}},
        {"-z", {0, 0, -1}, {1.0f, 1.0f, 0.0f}},
        {"+x+y+z", {k, k, k}, {1.0f, 1.0f, 1.0f}},
        {"+x+y-z", {k, k, -k}, {1.0f, 0.5f, 0.0f}},
        {"+x-y+z", {k, -k, k}, {0.5f, 0.0f, 1.0f}},
        {"+x-y-z", {k, -k, -k}, {0.0f, 0.45f, 0.0f}},
        {"-x+y+z", {-k, k, k}, {0.45f, 0.45f, 0.0f}},
        {"-x+y-z", {-k, k, -k}, {0.55f, 0.0f, 0.0f}},
        {"-x-y+z", {-k, -k, k}, {0.0f, 0.5f, 1.0f}},
        {"-x-y-z", {-k, -k, -k}, {1.0f, 0.6f, 0.8f}},
    }};
    return markers;
}

MeshData makeMarkerSphere(float radius, uint32_t slices, uint32_t stacks) {
    return sphere(radius, slices, stacks, true, [](glm::vec3 d) {
        for (const auto& m : orientationMarkers())
            if (std::acos(std::clamp(glm::dot(d, m.direction), -1.0f, 1.0f)) < kMarkerCapRadians)
                return glm::vec4(m.color, 1.0f);
        return glm::vec4(0.5f, 0.5f, 0.5f, 1.0f);
    });
}

MeshData makeFullscreenTriangle() {
    MeshBuilder b;
    b.add({-1, -1, 0}, {0, 0, 1}, {0, 1}, glm::vec4(1.0f));
    b.add({3, -1, 0}, {0, 0, 1}, {2, 1}, glm::vec4(1.0f));
    b.add({-1, 3, 0}, {0, 0, 1}, {0, -1}, glm::vec4(1.0f));
    b.triangle(0, 1, 2);
    return b.take();
}

MeshData makeFullscreenQuad() {
    MeshBuilder b;
    const uint32_t bottomLeft = b.add({-1, -1, 0}, {0, 0, 1}, {0, 1}, glm::vec4(1.0f));
    const uint32_t bottomRight = b.add({1, -1, 0}, {0, 0, 1}, {1, 1}, glm::vec4(1.0f));
    const uint32_t topLeft = b.add({-1, 1, 0}, {0, 0, 1}, {0, 0}, glm::vec4(1.0f));
    const uint32_t topRight = b.add({1, 1, 0}, {0, 0, 1}, {1, 0}, glm::vec4(1.0f));
    b.triangle(bottomLeft, bottomRight, topLeft);  // wound as makeFullscreenTriangle's
    b.triangle(bottomRight, topRight, topLeft);
    return b.take();
}

uint32_t triangleCount(const MeshData& mesh) {
    return mesh.indices.empty() ? mesh.vertexCount() / 3 : static_cast<uint32_t>(mesh.indices.size() / 3);
}

}  // namespace fxrt
