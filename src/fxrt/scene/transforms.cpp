#include "fxrt/scene/transforms.h"

#include <glm/gtc/constants.hpp>
#include <glm/gtc/matrix_transform.hpp>

#include "fxrt/scene/environment_mapping.h"

namespace fxrt {

glm::mat4 lookAt(glm::vec3 eye, glm::vec3 target, glm::vec3 up) { return glm::lookAtRH(eye, target, up); }

glm::mat4 perspectiveD3D(float fovY, float aspect, float nearPlane, float farPlane) {
    return glm::perspectiveRH_ZO(fovY, aspect, nearPlane, farPlane);
}

glm::mat4 composeTransform(glm::vec3 t, glm::vec3 axis, float angle, float scale) {
    glm::mat4 m = glm::translate(glm::mat4(1.0f), t);
    if (angle != 0.0f && glm::length(axis) > 0.0f) m = glm::rotate(m, angle, glm::normalize(axis));
    return glm::scale(m, glm::vec3(scale));
}

glm::mat4 paraboloidBasis(const glm::mat4& world) {
    glm::mat4 rigid(1.0f);
    for (int c = 0; c < 3; ++c) rigid[c] = glm::vec4(glm::normalize(glm::vec3(world[c])), 0.0f);
    rigid[3] = world[3];
    return glm::inverse(rigid);
}

glm::mat4 cubeFaceView(uint32_t face, glm::vec3 centre) {
    CubeFaceBasis b = cubeFaceBasis(face);
    glm::mat4 v(1.0f);
    // Rows of the rotation are the face's axes (GLM indexes [column][row]).
    for (int c = 0; c < 3; ++c) {
        v[c][0] = b.right[c];
        v[c][1] = b.up[c];
        v[c][2] = b.forward[c];
    }
    v[3] = glm::vec4(-glm::dot(b.right, centre), -glm::dot(b.up, centre), -glm::dot(b.forward, centre), 1.0f);
    return v;
}

glm::mat4 cubeFaceProjection(float nearPlane, float farPlane) {
    return glm::perspectiveLH_ZO(glm::half_pi<float>(), 1.0f, nearPlane, farPlane);
}

}  // namespace fxrt
