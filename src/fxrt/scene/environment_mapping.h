// fxrt scene: the math of environment-map parameterisations, on the CPU.
//
// Owned by the showcase. The same formulas the effects use (effects/
// dual_paraboloid_environment_map.fx, cube_environment_map.fx, sphere_environment_map.fx),
// written once in C++ so tests and benchmarks can turn a lookup direction into the texel a
// GPU reads, and a texel back into its direction, without an eye. All texture coordinates
// are Direct3D's: u right, v down, (0,0) the top-left corner of row 0 (the runtime's
// glClipControl(UPPER_LEFT) makes GL agree). Directions are in the map's own basis
// (paraboloid space); callers rotate with paraboloidBasis(). Pure functions, no errors.
#pragma once

#include <array>
#include <cstdint>

#include <glm/glm.hpp>

namespace fxrt {

// Colour <-> direction for direction-encoding environments: rgb = d * 0.5 + 0.5.
glm::vec3 encodeDirection(glm::vec3 direction);
glm::vec3 decodeDirection(glm::vec3 color);  // normalised; zero vector for black

// Angle in radians between two directions (robust near 0 and pi).
double angleBetween(glm::dvec3 a, glm::dvec3 b);

// --- Dual paraboloid (the seed article's lookup) --------------------------------------
struct ParaboloidCoords {
    glm::vec2 front;  // where tex2D(FrontSampler, .) reads
    glm::vec2 back;   // where tex2D(BackSampler, .) reads
};
ParaboloidCoords paraboloidCoords(glm::vec3 direction);
// The direction a texel coordinate of the front (or back) map stands for; directions
// outside the disc continue smoothly into the other hemisphere.
glm::vec3 paraboloidDirection(glm::vec2 uv, bool front);
// Radius of uv from the disc centre, in disc radii (1 = the rim, z = 0).
float paraboloidRadius(glm::vec2 uv);

// --- Cube map (Direct3D / OpenGL face layout: +X, -X, +Y, -Y, +Z, -Z) ------------------
struct CubeCoords {
    uint32_t face = 0;
    glm::vec2 uv{0.0f};
};
CubeCoords cubeCoords(glm::vec3 direction);
glm::vec3 cubeDirection(uint32_t face, glm::vec2 uv);
// The face's view: forward axis, and the directions of +u (right) and -v (up) in world.
struct CubeFaceBasis {
    glm::vec3 forward, right, up;
};
CubeFaceBasis cubeFaceBasis(uint32_t face);

// --- Sphere map (reflection off a mirror ball seen along -z; singular at -z) ----------
glm::vec2 sphereMapCoords(glm::vec3 direction);
glm::vec3 sphereMapDirection(glm::vec2 uv);

// Solid angle covered by texel (x, y) of an n x n map, and the ratio of the largest to
// the smallest texel solid angle over the valid region (disc, face, sphere-map disc) —
// the sampling-density ratio (paraboloid 4:1, cube 3*sqrt(3) = 5.2:1).
double paraboloidTexelSolidAngle(uint32_t x, uint32_t y, uint32_t n);
double cubeTexelSolidAngle(uint32_t x, uint32_t y, uint32_t n);
double paraboloidDensityRatio(uint32_t n);
double cubeDensityRatio(uint32_t n);

// Largest angle between neighbouring texel centres, i.e. the worst-case angular
// resolution: paraboloid 4/N (disc centre), cube 2/M (face centre); hence N = 2M is
// "equal worst-case angular resolution". Rim texels of a paraboloid span 2/N.
double paraboloidCentreTexelAngle(uint32_t n);
double paraboloidRimTexelAngle(uint32_t n);
double cubeCentreTexelAngle(uint32_t m);

}  // namespace fxrt
