// fxrt scene: camera and object transforms in the conventions the runtime expects.
//
// Owned by the showcase. Matrices are GLM (column vectors, right-handed world); the
// runtime sets glClipControl(UPPER_LEFT, ZERO_TO_ONE), so projections map depth to
// Direct3D's [0, 1] (GLM's *_ZO functions). Effects see these matrices through
// `mul(v, M)` = M * v (see /tmp/team.md). Pure functions, no errors.
#pragma once

#include <cstdint>

#include <glm/glm.hpp>

namespace fxrt {

// Right-handed view matrix (camera looks down -z of its own space).
glm::mat4 lookAt(glm::vec3 eye, glm::vec3 target, glm::vec3 up);
// Right-handed perspective with depth 0 at near, 1 at far (D3D range).
glm::mat4 perspectiveD3D(float fovYRadians, float aspect, float nearPlane, float farPlane);

// World matrix from translation, rotation (radians about an axis) and uniform scale.
glm::mat4 composeTransform(glm::vec3 translation, glm::vec3 rotationAxis, float rotationRadians, float scale);

// The reflector's paraboloid basis: world -> paraboloid space, i.e. the inverse of the
// reflector's rigid transform (scale removed, so distances stay world distances). The
// front map looks down +z of that space. Rotating the reflector rotates its maps.
glm::mat4 paraboloidBasis(const glm::mat4& reflectorWorld);

// The view of cube face `face` (+X, -X, +Y, -Y, +Z, -Z) from `centre`: face space has
// x = the face's right (+u), y = its up (-v), z = forward. Left-handed, as Direct3D's
// cube faces; with the upper-left origin the rendered rows match the sampler's layout.
glm::mat4 cubeFaceView(uint32_t face, glm::vec3 centre);
// 90-degree left-handed projection, depth [0, 1].
glm::mat4 cubeFaceProjection(float nearPlane, float farPlane);

}  // namespace fxrt
