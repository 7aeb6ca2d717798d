#include "fxrt/scene/sample_scene.h"

#include <cmath>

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

}  // namespace fxrt
