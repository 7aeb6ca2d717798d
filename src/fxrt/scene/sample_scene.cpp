#include "fxrt/scene/sample_scene.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include <glm/gtc/constants.hpp>

#include "fxrt/scene/environment_mapping.h"
#include "fxrt/scene/primitives.h"
#include "fxrt/scene/transforms.h"

namespace fxrt {
namespace {

// xorshift64*: tiny, and the same sequence everywhere (std distributions are not).
class Random {
public:
    explicit Random(uint64_t seed) : m_state(seed * 0x9E3779B97F4A7C15ull + 1) {}
    float uniform() {  // [0, 1)
        m_state ^= m_state >> 12;
        m_state ^= m_state << 25;
        m_state ^= m_state >> 27;
        return float((m_state * 0x2545F4914F6CDD1Dull) >> 40) / float(1ull << 24);
    }
    float uniform(float lo, float hi) { return lo + (hi - lo) * uniform(); }

private:
    uint64_t m_state;
};

glm::vec3 hueColor(float h) {
    glm::vec3 c = glm::abs(glm::fract(glm::vec3(h) + glm::vec3(0.0f, 2.0f / 3.0f, 1.0f / 3.0f)) * 6.0f - 3.0f) - 1.0f;
    return glm::clamp(c, 0.0f, 1.0f);
}

}  // namespace

SampleScene SampleScene::build(const SampleSceneOptions& o) {
    SampleScene s;
    s.reflectorRadius = o.reflectorRadius;
    s.meshes.push_back(makeUvSphere({1.0f, o.reflectorSlices, o.reflectorStacks, glm::vec4(1.0f), false}));
    s.meshes.push_back(makeUvSphere({1.0f, o.objectSlices, o.objectStacks, glm::vec4(1.0f), false}));
    s.meshes.push_back(makeSkySphere(1.0f, o.skySlices, o.skyStacks));
    const uint32_t reflectorMesh = 0, objectMesh = 1, skyMesh = 2;

    Random rng(o.seed);
    const float twoPi = glm::two_pi<float>();
    for (uint32_t i = 0; i < o.objectCount; ++i) {
        // Uniform direction (Archimedes: z uniform), distance biased outwards so the shell
        // is evenly filled by volume.
        float z = rng.uniform(-1.0f, 1.0f), phi = rng.uniform(0.0f, twoPi);
        float rxy = std::sqrt(std::max(0.0f, 1.0f - z * z));
        glm::vec3 dir(rxy * std::cos(phi), z, rxy * std::sin(phi));
        float t = std::cbrt(rng.uniform());
        float distance = o.innerRadius + (o.outerRadius - o.innerRadius) * t;
        float radius = rng.uniform(0.18f, 0.42f) * (0.6f + 0.4f * distance / o.outerRadius);
        SceneObject obj;
        obj.mesh = objectMesh;
        obj.boundsCentre = s.reflectorCentre + dir * distance;
        obj.boundsRadius = radius;
        obj.world = composeTransform(obj.boundsCentre, glm::vec3(0, 1, 0), 0.0f, radius);
        obj.color = glm::vec4(glm::mix(hueColor(rng.uniform()), glm::vec3(1.0f), 0.15f), 1.0f);
        s.environment.push_back(obj);
    }
    SceneObject sky;
    sky.mesh = skyMesh;
    sky.world = composeTransform(s.reflectorCentre, glm::vec3(0, 1, 0), 0.0f, o.skyRadius);
    sky.emissive = 1.0f;
    sky.boundsCentre = s.reflectorCentre;
    sky.boundsRadius = o.skyRadius;
    s.environment.push_back(sky);

    s.reflector.mesh = reflectorMesh;
    s.reflector.world = s.reflectorWorld(0.0f);
    s.reflector.boundsCentre = s.reflectorCentre;
    s.reflector.boundsRadius = o.reflectorRadius;
    return s;
}

glm::mat4 SampleScene::reflectorWorld(float seconds) const {
    return composeTransform(reflectorCentre, glm::vec3(0.3f, 1.0f, 0.2f), 0.5f * seconds, reflectorRadius);
}

uint32_t SampleScene::environmentTriangles() const {
    uint32_t n = 0;
    for (const auto& o : environment) n += triangleCount(meshes[o.mesh]);
    return n;
}

bool sphereBehindHemisphere(const glm::mat4& basis, glm::vec3 centre, float radius, float direction) {
    float z = (basis * glm::vec4(centre, 1.0f)).z * direction;
    return z < -radius;
}

bool sphereOutsideCubeFace(const glm::mat4& basis, uint32_t face, glm::vec3 centre, float radius) {
    glm::vec3 p(basis * glm::vec4(centre, 1.0f));
    CubeFaceBasis b = cubeFaceBasis(face);
    glm::vec3 f(glm::dot(p, b.right), glm::dot(p, b.up), glm::dot(p, b.forward));
    const float k = 0.70710678f;  // the side planes x = +-z, y = +-z have normals (+-1, 0, -1) / sqrt 2
    if (f.z < -radius) return true;
    if ((f.x - f.z) * k > radius || (-f.x - f.z) * k > radius) return true;
    if ((f.y - f.z) * k > radius || (-f.y - f.z) * k > radius) return true;
    return false;
}

std::vector<size_t> frontToBackOrder(const std::vector<SceneObject>& objects, glm::vec3 centre) {
    std::vector<size_t> order(objects.size());
    std::vector<float> key(objects.size());
    for (size_t i = 0; i < objects.size(); ++i) {
        order[i] = i;
        const float d = glm::length(objects[i].boundsCentre - centre) - objects[i].boundsRadius;
        key[i] = d > 0.0f ? d : std::numeric_limits<float>::infinity();
    }
    std::stable_sort(order.begin(), order.end(), [&](size_t a, size_t b) { return key[a] < key[b]; });
    return order;
}

float longestEdge(const MeshData& mesh) {
    const VertexStream* pos = mesh.stream("POSITION0");
    if (!pos || pos->components < 3 || mesh.topology != PrimitiveTopology::Triangles) return 0.0f;
    auto at = [&](uint32_t i) {
        const float* p = &pos->data[size_t(i) * pos->components];
        return glm::vec3(p[0], p[1], p[2]);
    };
    const uint32_t count = mesh.indices.empty() ? mesh.vertexCount() : uint32_t(mesh.indices.size());
    auto index = [&](uint32_t k) { return mesh.indices.empty() ? k : mesh.indices[k]; };
    float longest = 0.0f;
    for (uint32_t k = 0; k + 2 < count; k += 3) {
        glm::vec3 a = at(index(k)), b = at(index(k + 1)), c = at(index(k + 2));
        longest = std::max({longest, glm::length(a - b), glm::length(b - c), glm::length(c - a)});
    }
    return longest;
}

std::vector<MeshChunk> splitMeshIntoChunks(const MeshData& mesh, uint32_t maxTriangles) {
    auto boundsOf = [](MeshChunk& c) {
        const VertexStream* pos = c.mesh.stream("POSITION0");
        if (!pos || pos->components < 3 || c.mesh.vertexCount() == 0) return;
        glm::vec3 lo(std::numeric_limits<float>::max()), hi(-std::numeric_limits<float>::max());
        for (size_t v = 0; v < c.mesh.vertexCount(); ++v) {
            const glm::vec3 p(pos->data[v * pos->components], pos->data[v * pos->components + 1], pos->data[v * pos->components + 2]);
            lo = glm::min(lo, p);
            hi = glm::max(hi, p);
        }
        c.centre = 0.5f * (lo + hi);
        for (size_t v = 0; v < c.mesh.vertexCount(); ++v) {
            const glm::vec3 p(pos->data[v * pos->components], pos->data[v * pos->components + 1], pos->data[v * pos->components + 2]);
            c.radius = std::max(c.radius, glm::length(p - c.centre));
        }
        c.radius *= 1.0f + 1e-5f;  // rounding of the distances above
        c.points.clear();
        for (size_t v = 0; v < c.mesh.vertexCount(); ++v)
            c.points.push_back({pos->data[v * pos->components], pos->data[v * pos->components + 1], pos->data[v * pos->components + 2]});
        c.longestEdge = longestEdge(c.mesh);
    };
    const VertexStream* pos = mesh.stream("POSITION0");
    const uint32_t count = mesh.indices.empty() ? mesh.vertexCount() : uint32_t(mesh.indices.size());
    const uint32_t triangles = count / 3;
    std::vector<MeshChunk> out;
    if (!pos || pos->components < 3 || mesh.topology != PrimitiveTopology::Triangles || maxTriangles == 0 ||
        triangles <= maxTriangles) {
        out.push_back({mesh});
        boundsOf(out.back());
        return out;
    }
    auto index = [&](uint32_t k) { return mesh.indices.empty() ? k : mesh.indices[k]; };
    auto at = [&](uint32_t i) {
        const float* p = &pos->data[size_t(i) * pos->components];
        return glm::vec3(p[0], p[1], p[2]);
    };
    std::vector<glm::vec3> centroid(triangles);
    for (uint32_t t = 0; t < triangles; ++t) centroid[t] = (at(index(3 * t)) + at(index(3 * t + 1)) + at(index(3 * t + 2))) / 3.0f;
    std::vector<uint32_t> order(triangles);
    for (uint32_t t = 0; t < triangles; ++t) order[t] = t;
    // Ranges [begin, end) of `order`, split until each holds at most maxTriangles.
    std::vector<std::pair<uint32_t, uint32_t>> todo{{0, triangles}}, leaves;
    while (!todo.empty()) {
        auto [b, e] = todo.back();
        todo.pop_back();
        if (e - b <= maxTriangles) { leaves.push_back({b, e}); continue; }
        glm::vec3 lo(std::numeric_limits<float>::max()), hi(-std::numeric_limits<float>::max());
        for (uint32_t k = b; k < e; ++k) {
            lo = glm::min(lo, centroid[order[k]]);
            hi = glm::max(hi, centroid[order[k]]);
        }
        const glm::vec3 extent = hi - lo;
        const int axis = extent.x >= extent.y && extent.x >= extent.z ? 0 : extent.y >= extent.z ? 1 : 2;
        const uint32_t mid = b + (e - b) / 2;
        std::nth_element(order.begin() + b, order.begin() + mid, order.begin() + e,
                         [&](uint32_t x, uint32_t y) { return centroid[x][axis] < centroid[y][axis] || (centroid[x][axis] == centroid[y][axis] && x < y); });
        todo.push_back({mid, e});
        todo.push_back({b, mid});
    }
    for (auto [b, e] : leaves) {
        std::sort(order.begin() + b, order.begin() + e);  // the mesh's own triangle order within a chunk
        MeshChunk c;
        c.mesh.topology = mesh.topology;
        std::vector<uint32_t> remap(mesh.vertexCount(), UINT32_MAX);
        std::vector<uint32_t> used;
        for (uint32_t k = b; k < e; ++k)
            for (uint32_t j = 0; j < 3; ++j) {
                const uint32_t v = index(3 * order[k] + j);
                if (remap[v] == UINT32_MAX) { remap[v] = uint32_t(used.size()); used.push_back(v); }
                c.mesh.indices.push_back(remap[v]);
            }
        for (const VertexStream& st : mesh.streams) {
            VertexStream copy{st.semantic, st.components, {}};
            copy.data.reserve(used.size() * st.components);
            for (uint32_t v : used)
                copy.data.insert(copy.data.end(), st.data.begin() + size_t(v) * st.components, st.data.begin() + size_t(v + 1) * st.components);
            c.mesh.streams.push_back(std::move(copy));
        }
        boundsOf(c);
        out.push_back(std::move(c));
    }
    return out;
}

float paraboloidBowTexels(const glm::mat4& basis, glm::vec3 centre, float radius, float edge, float direction, uint32_t n,
                          float guardBand) {
    glm::vec3 p(basis * glm::vec4(centre, 1.0f));
    p.z *= direction;
    const float d = glm::length(p);
    if (d <= radius) return std::numeric_limits<float>::infinity();
    const float pi = glm::pi<float>();
    // The edge's angle as seen from the centre (at its nearest), the object's angular radius
    // and the polar angle of its centre from this map's axis.
    const float edgeAngle = 2.0f * std::asin(std::min(1.0f, edge / (2.0f * (d - radius))));
    const float angularRadius = std::asin(std::min(1.0f, radius / d));
    const float polar = std::acos(std::clamp(p.z / d, -1.0f, 1.0f));
    const float keep = std::acos(std::clamp(-guardBand, -1.0f, 1.0f));  // polar angle where the map stops
    if (polar - angularRadius - edgeAngle > keep) return 0.0f;             // never drawn into this map
    // The lowest z a point of a triangle touching both the object and the kept region has.
    const float worst = std::min({pi, polar + angularRadius + edgeAngle, keep + edgeAngle});
    const float magnification = 1.0f / std::max(1e-3f, 1.0f + std::cos(worst));
    const float length = edgeAngle * magnification;  // disc radii
    return length * length / 8.0f * 0.5f * float(n);  // disc radius = N / 2 texels
}

float chunkBowTexels(const glm::mat4& toParaboloid, const std::vector<glm::vec3>& points, float edge, float direction, uint32_t n,
                     float guardBand) {
    float nearest = std::numeric_limits<float>::infinity(), cosMin = 1.0f, cosMax = -1.0f;
    for (const glm::vec3& point : points) {
        glm::vec3 p(toParaboloid * glm::vec4(point, 1.0f));
        p.z *= direction;
        const float d = glm::length(p);
        nearest = std::min(nearest, d);
        const float c = d > 0.0f ? p.z / d : 1.0f;
        cosMin = std::min(cosMin, c);
        cosMax = std::max(cosMax, c);
    }
    if (points.empty()) return 0.0f;
    // An edge's midpoint lies at least `middle` from the centre (its endpoints at least
    // `nearest`), its own sphere's nearest point at least middle - edge / 2.
    const float middle = std::sqrt(std::max(0.0f, nearest * nearest - 0.25f * edge * edge));
    if (middle - 0.5f * edge <= 0.0f) return std::numeric_limits<float>::infinity();
    const float pi = glm::pi<float>();
    const float edgeAngle = 2.0f * std::asin(std::min(1.0f, edge / (2.0f * (middle - 0.5f * edge))));
    // The edge sphere's angular radius, and how far its midpoint's polar angle lies from an endpoint's.
    const float half = std::asin(std::min(1.0f, 0.5f * edge / middle));
    const float polarMin = std::acos(std::clamp(cosMax, -1.0f, 1.0f)), polarMax = std::acos(std::clamp(cosMin, -1.0f, 1.0f));
    const float keep = std::acos(std::clamp(-guardBand, -1.0f, 1.0f));
    if (polarMin - 2.0f * half - edgeAngle > keep) return 0.0f;  // every edge's own bound is 0
    const float worst = std::min({pi, polarMax + 2.0f * half + edgeAngle, keep + edgeAngle});
    const float magnification = 1.0f / std::max(1e-3f, 1.0f + std::cos(worst));
    const float length = edgeAngle * magnification;
    return length * length / 8.0f * 0.5f * float(n);
}

bool sphereNeedsSubdivision(const glm::mat4& basis, glm::vec3 centre, float radius, float edge, float direction, uint32_t n,
                            float guardBand, float bowTexels) {
    return paraboloidBowTexels(basis, centre, radius, edge, direction, n, guardBand) > bowTexels;
}

}  // namespace fxrt
