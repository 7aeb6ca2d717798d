// fxrt scene: a camera orbiting a target, for samples, the showcase and the browser.
//
// Owned by the showcase. Angles in radians; pitch is clamped short of the poles so the
// view never degenerates. Matrices follow scene/transforms.h (GLM, D3D depth range).
#pragma once

#include <glm/glm.hpp>

namespace fxrt {

class OrbitCamera {
public:
    OrbitCamera() = default;
    OrbitCamera(glm::vec3 target, float distance, float yaw, float pitch);

    void orbit(float deltaYaw, float deltaPitch);
    void zoom(float factor);  // distance *= factor, clamped to [minimum, 1e4]
    void setTarget(glm::vec3 target) { m_target = target; }
    void setFieldOfView(float fovYRadians) { m_fovY = fovYRadians; }
    void setClipPlanes(float nearPlane, float farPlane) { m_near = nearPlane; m_far = farPlane; }

    glm::vec3 target() const { return m_target; }
    float distance() const { return m_distance; }
    float yaw() const { return m_yaw; }
    float pitch() const { return m_pitch; }
    glm::vec3 position() const;
    glm::mat4 view() const;
    glm::mat4 projection(float aspect) const;

private:
    glm::vec3 m_target{0.0f};
    float m_distance = 6.0f;
    float m_yaw = 0.0f;    // about +y; 0 looks from +z towards the target
    float m_pitch = 0.0f;  // positive = above the target
    float m_fovY = 0.87f;  // 50 degrees
    float m_near = 0.05f;
    float m_far = 200.0f;
};

}  // namespace fxrt
