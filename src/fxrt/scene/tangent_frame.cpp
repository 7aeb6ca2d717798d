#include "fxrt/scene/tangent_frame.h"

#include <algorithm>
#include <cmath>

#include <glm/glm.hpp>

namespace fxrt {
namespace {

glm::vec3 vec3At(const VertexStream& s, uint32_t v) {
    const float* p = s.data.data() + size_t(v) * s.components;
    return {p[0], s.components > 1 ? p[1] : 0.0f, s.components > 2 ? p[2] : 0.0f};
}

glm::vec2 vec2At(const VertexStream& s, uint32_t v) {
    const float* p = s.data.data() + size_t(v) * s.components;
    return {p[0], s.components > 1 ? p[1] : 0.0f};
}

// Any unit vector perpendicular to n (for vertices whose UVs give no direction).
glm::vec3 perpendicular(glm::vec3 n) {
    const glm::vec3 axis = std::abs(n.x) < 0.9f ? glm::vec3(1, 0, 0) : glm::vec3(0, 1, 0);
    return glm::normalize(glm::cross(axis, n));
}

}  // namespace

bool addTangentFrame(MeshData& mesh) {
    const VertexStream* position = mesh.stream("POSITION0");
    const VertexStream* normal = mesh.stream("NORMAL0");
    const VertexStream* uv = mesh.stream("TEXCOORD0");
    if (!position || !normal || !uv || mesh.topology != PrimitiveTopology::Triangles) return false;
    if (position->components < 3 || normal->components < 3 || uv->components < 2) return false;
    const uint32_t count = mesh.vertexCount();
    if (normal->data.size() < size_t(count) * 3 || uv->data.size() < size_t(count) * 2) return false;
    if (mesh.stream("BINORMAL0") && mesh.stream("TANGENT0")) return true;

    std::vector<glm::vec3> tangents(count, glm::vec3(0.0f)), bitangents(count, glm::vec3(0.0f));
    const uint32_t corners = mesh.indices.empty() ? count : uint32_t(mesh.indices.size());
    auto vertex = [&](uint32_t corner) { return mesh.indices.empty() ? corner : mesh.indices[corner]; };
    for (uint32_t c = 0; c + 2 < corners; c += 3) {
        const uint32_t i[3] = {vertex(c), vertex(c + 1), vertex(c + 2)};
        if (i[0] >= count || i[1] >= count || i[2] >= count) return false;
        const glm::vec3 p[3] = {vec3At(*position, i[0]), vec3At(*position, i[1]), vec3At(*position, i[2])};
        const glm::vec2 t[3] = {vec2At(*uv, i[0]), vec2At(*uv, i[1]), vec2At(*uv, i[2])};
        const glm::vec3 e1 = p[1] - p[0], e2 = p[2] - p[0];
        const glm::vec2 d1 = t[1] - t[0], d2 = t[2] - t[0];
        const float det = d1.x * d2.y - d2.x * d1.y;
        if (std::abs(det) < 1e-12f) continue;  // degenerate in UV: no direction to give
        const glm::vec3 faceTangent = (e1 * d2.y - e2 * d1.y) / det;
        const glm::vec3 faceBitangent = (e2 * d1.x - e1 * d2.x) / det;
        for (int k = 0; k < 3; ++k) {
            const glm::vec3 a = p[(k + 1) % 3] - p[k], b = p[(k + 2) % 3] - p[k];
            const float la = glm::length(a), lb = glm::length(b);
            if (la <= 0.0f || lb <= 0.0f) continue;
            const float angle = std::acos(std::clamp(glm::dot(a, b) / (la * lb), -1.0f, 1.0f));
            tangents[i[k]] += faceTangent * angle;
            bitangents[i[k]] += faceBitangent * angle;
        }
    }

    const VertexStream* existing = mesh.stream("TANGENT0");
    VertexStream tangentStream{"TANGENT0", 4, {}}, binormalStream{"BINORMAL0", 3, {}};
    tangentStream.data.reserve(size_t(count) * 4);
    binormalStream.data.reserve(size_t(count) * 3);
    for (uint32_t v = 0; v < count; ++v) {
        glm::vec3 n = vec3At(*normal, v);
        n = glm::length(n) > 0.0f ? glm::normalize(n) : glm::vec3(0, 0, 1);
        glm::vec3 t;
        float w = 1.0f;
        if (existing) {
            t = vec3At(*existing, v);
            if (existing->components >= 4) w = existing->data[size_t(v) * existing->components + 3] < 0.0f ? -1.0f : 1.0f;
        } else {
            t = tangents[v] - n * glm::dot(n, tangents[v]);
            t = glm::length(t) > 1e-8f ? glm::normalize(t) : perpendicular(n);
            w = glm::dot(glm::cross(n, t), bitangents[v]) < 0.0f ? -1.0f : 1.0f;
        }
        const glm::vec3 b = glm::cross(n, t) * w;
        tangentStream.data.insert(tangentStream.data.end(), {t.x, t.y, t.z, w});
        binormalStream.data.insert(binormalStream.data.end(), {b.x, b.y, b.z});
    }
    if (!existing) mesh.streams.push_back(std::move(tangentStream));
    mesh.streams.push_back(std::move(binormalStream));
    return true;
}

}  // namespace fxrt
