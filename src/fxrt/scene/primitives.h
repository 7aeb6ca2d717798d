// fxrt scene: procedural meshes (UV sphere, cube, plane, sky sphere, direction sphere).
//
// Owned by the showcase. Every mesh carries the streams POSITION0 (3), NORMAL0 (3),
// TEXCOORD0 (2) and COLOR0 (4), so one vertex layout (effects/include/fxrt_common.fxh)
// draws them all. Triangles wind clockwise seen from the side the normals point to, as
// Direct3D content does, so an effect that leaves CullMode at D3D's default (CCW) sees the
// outside; "inward" meshes (sky, direction sphere) face their centre.
// Pure functions of their options: no GL, no errors (sizes are clamped to sane minimums).
#pragma once

#include <array>
#include <cstdint>

#include <glm/glm.hpp>

#include "fxrt/scene/mesh_data.h"

namespace fxrt {

struct SphereOptions {
    float radius = 1.0f;
    uint32_t slices = 32;  // around the y axis (>= 3)
    uint32_t stacks = 16;  // pole to pole (>= 2)
    glm::vec4 color{1.0f};
    bool inward = false;   // normals and winding face the centre (sky, environments)
};

MeshData makeUvSphere(const SphereOptions& options);

// Axis-aligned cube of half-size `halfExtent`, flat-shaded (24 vertices).
MeshData makeCube(float halfExtent = 1.0f, glm::vec4 color = glm::vec4(1.0f));

// A plane in y = 0 facing +y, width x depth, divisions quads per side.
MeshData makePlane(float width, float depth, uint32_t divisions = 1, glm::vec4 color = glm::vec4(1.0f));

// An inward sphere whose vertex colours form a sky (zenith/horizon/ground gradient plus a
// warm band towards +x so every direction is distinguishable in pictures).
MeshData makeSkySphere(float radius, uint32_t slices = 64, uint32_t stacks = 32);

// An inward sphere whose COLOR0 encodes each vertex's own direction from the centre
// (encodeDirection). Linear interpolation over a flat triangle still decodes to the exact
// direction of the interpolated point (the colour is affine in position), so any angular
// error measured through an environment map is the map's, not the mesh's.
MeshData makeDirectionSphere(float radius, uint32_t slices, uint32_t stacks);

// The orientation markers: the six axes and the eight diagonals, each a distinct colour.
struct OrientationMarker {
    const char* name;     // "+x", "-y", "+x+y+z", ...
    glm::vec3 direction;  // unit
    glm::vec3 color;
};
const std::array<OrientationMarker, 14>& orientationMarkers();
inline constexpr float kMarkerCapRadians = 0.30f;  // cap half-angle; elsewhere mid grey

// An inward sphere coloured with a cap of each marker's colour around its direction and
// mid grey elsewhere: looked up through an environment map, every marker must come back
// where it belongs (no flip, no mirror).
MeshData makeMarkerSphere(float radius, uint32_t slices, uint32_t stacks);

// One triangle covering the viewport in clip space (POSITION0 = clip xy, z 0); TEXCOORD0
// is the D3D texture coordinate of the pixel (v = 0 at the top row).
MeshData makeFullscreenTriangle();

// Two triangles covering exactly the viewport, TEXCOORD0 0..1 (v = 0 at the top row): the
// quad for integer texture coordinates, which the oversized triangle's negative and
// beyond-the-edge corners would wrap or clamp (a uint cannot hold -1).
MeshData makeFullscreenQuad();

// Number of triangles (indices / 3, or vertices / 3 when unindexed).
uint32_t triangleCount(const MeshData& mesh);

}  // namespace fxrt
