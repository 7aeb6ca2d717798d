#include "fxrt/scene/orbit_camera.h"

#include <algorithm>
#include <cmath>

#include "fxrt/scene/transforms.h"

namespace fxrt {

namespace {
constexpr float kMaxPitch = 1.55f;  // just short of 90 degrees: up = +y stays valid
constexpr float kMinDistance = 0.01f;
}  // namespace

OrbitCamera::OrbitCamera(glm::vec3 target, float distance, float yaw, float pitch)
    : m_target(target), m_distance(std::max(distance, kMinDistance)), m_yaw(yaw),
      m_pitch(std::clamp(pitch, -kMaxPitch, kMaxPitch)) {}

void OrbitCamera::orbit(float deltaYaw, float deltaPitch) {
    m_yaw += deltaYaw;
    m_pitch = std::clamp(m_pitch + deltaPitch, -kMaxPitch, kMaxPitch);
}

void OrbitCamera::zoom(float factor) { m_distance = std::clamp(m_distance * factor, kMinDistance, 1e4f); }

glm::vec3 OrbitCamera::position() const {
    glm::vec3 offset(std::sin(m_yaw) * std::cos(m_pitch), std::sin(m_pitch), std::cos(m_yaw) * std::cos(m_pitch));
    return m_target + offset * m_distance;
}

glm::mat4 OrbitCamera::view() const { return lookAt(position(), m_target, glm::vec3(0.0f, 1.0f, 0.0f)); }

glm::mat4 OrbitCamera::projection(float aspect) const { return perspectiveD3D(m_fovY, aspect, m_near, m_far); }

}  // namespace fxrt
