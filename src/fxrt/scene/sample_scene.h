// fxrt scene: the dual paraboloid showcase scene — a reflective sphere in a crowd of small
// diffuse objects under a sky.
//
// Owned by the showcase. Deterministic for a given seed (own PRNG, no <random>
// distributions, so every platform builds the same scene). Enough geometry that map
// generation cost is real: the default is 200 spheres of 960 triangles plus a sky,
// ~196k triangles a pass. The reflector's transform (and with it ParaboloidBasis) can
// rotate. Plain data; the host uploads `meshes` once and draws objects by mesh index.
#pragma once

#include <cstdint>
#include <vector>

#include <glm/glm.hpp>

#include "fxrt/scene/mesh_data.h"

namespace fxrt {

struct SceneObject {
    uint32_t mesh = 0;  // index into SampleScene::meshes
    glm::mat4 world{1.0f};
    glm::vec4 color{1.0f};
    float emissive = 0.0f;  // the effect's Emissive parameter (1 for the sky)
    // World-space bounding sphere, for skipping objects wholly behind a hemisphere.
    glm::vec3 boundsCentre{0.0f};
    float boundsRadius = 0.0f;
};

struct SampleSceneOptions {
    uint32_t objectCount = 200;
    uint32_t objectSlices = 32, objectStacks = 16;        // 960 triangles per object
    uint32_t reflectorSlices = 64, reflectorStacks = 32;  // the reflector's tessellation
    uint32_t skySlices = 64, skyStacks = 32;
    float reflectorRadius = 1.0f;
    float innerRadius = 2.2f;  // objects live in the shell [inner, outer] around the reflector
    float outerRadius = 9.0f;
    float skyRadius = 60.0f;
    uint32_t seed = 1;
};

class SampleScene {
public:
    static SampleScene build(const SampleSceneOptions& options = {});

    std::vector<MeshData> meshes;
    std::vector<SceneObject> environment;  // small objects, then the sky (last)
    SceneObject reflector;
    glm::vec3 reflectorCentre{0.0f};

    // The reflector's world matrix after `seconds` of its slow spin (about a tilted axis);
    // paraboloidBasis(reflectorWorld(t)) follows it.
    glm::mat4 reflectorWorld(float seconds) const;
    uint32_t environmentTriangles() const;
    float reflectorRadius = 1.0f;
};

// True when a sphere lies wholly on the far side of a paraboloid map's hemisphere plane
// (z * direction < -radius in paraboloid space): drawing it into that map only to clip
// every pixel away is wasted work. direction is +1 for the front map, -1 for the back.
bool sphereBehindHemisphere(const glm::mat4& paraboloidBasis, glm::vec3 centre, float radius, float direction);

// True when a sphere lies wholly outside the 90-degree frustum of cube face `face` (faces
// in the environment basis, fxrt::cubeFaceBasis): the host-side culling of the six-pass
// cube map, the counterpart of sphereBehindHemisphere.
bool sphereOutsideCubeFace(const glm::mat4& environmentBasis, uint32_t face, glm::vec3 centre, float radius);

}  // namespace fxrt
