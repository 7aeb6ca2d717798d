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

// Indices of `objects` nearest surface first, as seen from `centre` (for early depth
// rejection); objects whose bounds enclose the centre (the sky) come last, in scene order.
std::vector<size_t> frontToBackOrder(const std::vector<SceneObject>& objects, glm::vec3 centre);

// The longest triangle edge of a mesh, in its own units (0 for a mesh without triangles).
float longestEdge(const MeshData& mesh);

// A compact group of a mesh's triangles with its own bounds (in the mesh's units): a mesh of
// its own (the vertices it uses, every stream copied bit for bit, so chunks that share an
// edge share its exact vertex values), its bounding sphere and its longest edge.
struct MeshChunk {
    MeshData mesh;
    std::vector<glm::vec3> points;  // the chunk's vertex positions (what chunkBowTexels reads)
    glm::vec3 centre{0.0f};
    float radius = 0.0f;
    float longestEdge = 0.0f;
};

// Splits a triangle mesh into chunks of at most maxTriangles triangles by recursive median
// splits of the triangles' centroids along the longest axis of their box (spatially compact
// chunks for any mesh, a sphere's cap-like patches). A mesh that fits (or is not a triangle
// list) comes back as one chunk.
std::vector<MeshChunk> splitMeshIntoChunks(const MeshData& mesh, uint32_t maxTriangles);

// paraboloidBowTexels for a chunk, from its points (mesh units, `toParaboloid` = the
// paraboloid basis times the object's world matrix) and its longest edge in the world: a
// bound on the bound that paraboloidBowTexels gives each of its edges on the edge's own
// sphere (centre its midpoint, radius half its length), which is what the subdividing GS of
// the chunked generation evaluates per edge. With D the nearest point's distance and E the
// longest edge, an edge's midpoint lies at least M = sqrt(D^2 - E^2/4) away, its angle is at
// most 2 asin(E / 2(M - E/2)), and its sphere's polar reach at most the farthest point's
// polar angle plus 2 asin(E / 2M) plus that angle: often tighter than the chunk's bounding
// sphere (a cap of a sky sphere lies far from its sphere's centre).
float chunkBowTexels(const glm::mat4& toParaboloid, const std::vector<glm::vec3>& points, float longestEdge, float direction,
                     uint32_t n, float guardBand);

// Whether an object (world bounding sphere, longest world-space triangle edge) needs the
// subdividing generation in a paraboloid map (direction +1 front, -1 back) of N x N texels
// whose lookups keep `guardBand` (in z) past the rim. The warp maps a straight edge's
// directions (a great-circle arc) to a circle arc of radius >= 1 disc radius in the map,
// while the rasteriser draws the chord: the bow is at most L^2 / 8 disc radii for an arc of
// map length L, and L is at most the edge's angle times the warp's magnification
// 1 / (1 + z), which grows from 1/2 at the centre to 1 at the rim and beyond it. The bound
// is taken at the lowest z any triangle touching the object can reach inside the kept
// region; the object needs subdivision when it exceeds `bowTexels`. An object enclosing the
// map's centre (the sky) always does; one wholly outside the kept region never does.
bool sphereNeedsSubdivision(const glm::mat4& paraboloidBasis, glm::vec3 centre, float radius, float longestEdge,
                            float direction, uint32_t n, float guardBand, float bowTexels);
// The bound above in texels (infinity for an object enclosing the centre, 0 outside).
float paraboloidBowTexels(const glm::mat4& paraboloidBasis, glm::vec3 centre, float radius, float longestEdge,
                          float direction, uint32_t n, float guardBand);

}  // namespace fxrt
