// fxrt gl: what the host tells the runtime about the frame being drawn.
//
// Matrix rule: the host passes GLM matrices in GLM's column-vector
// convention (clip = projection * view * world * p), and effect code written the D3D way,
// mul(pos, WorldViewProjection), computes projection * view * world * pos. (The runtime
// stores the matrix into the block layout reflection gives; for glslang's row_major blocks
// that is the transpose of GLM's memory: tests/gl MulPosWvpMatchesGlmOnTheCpu.)
// Semantic auto-binding (Effect::bindSemantics) derives every WORLD/VIEW/... variant from
// these fields; model/host_semantics.h says which parameters are bound to what.
#pragma once

#include <glm/glm.hpp>

#include <optional>

namespace fxrt::gl {

class HostTarget;

struct FrameContext {
    glm::mat4 world{1.0f};
    glm::mat4 view{1.0f};
    glm::mat4 projection{1.0f};
    // Unset: taken from inverse(view).
    std::optional<glm::vec3> cameraPosition;
    float time = 0.0f;         // seconds (TIME)
    float elapsedTime = 0.0f;  // seconds since the previous frame (ELAPSEDTIME)
    float nearPlane = 0.1f, farPlane = 100.0f;  // CAMERANEAR / CAMERAFAR (the projection's planes)
    // The host's default light (LIGHTDIRECTION/LIGHTPOSITION/LIGHTCOLOR): the direction its
    // light travels, from the upper right and slightly in front of a camera on +z, so an
    // effect reading it either way round (towards or from the light) lights part of what the
    // camera sees.
    glm::vec3 lightDirection{-0.7f, -0.7f, -0.14f};
    glm::vec3 lightColor{1.0f, 1.0f, 1.0f};
    float lightDistance = 10.0f;  // LIGHTPOSITION = -normalize(lightDirection) * lightDistance
    glm::vec3 lightPosition() const { return -glm::normalize(lightDirection) * lightDistance; }
    // The reflector's world transform, as the host places it (scaled, rotated, translated):
    // given once, and every map basis derives from it in one place. ParaboloidBasis (by name
    // or semantic PARABOLOIDBASIS) is scene::paraboloidBasis(reflectorTransform), the view
    // transform of the generation phase: the inverse of its rigid part (scale removed), which
    // the seed's access shader multiplies by.
    glm::mat4 reflectorTransform{1.0f};
    // Where passes without declared targets draw; nullptr = the Device's default
    // framebuffer (framebuffer 0). Its size is the viewport of those passes.
    const HostTarget* target = nullptr;
    // VIEWPORTPIXELSIZE / ViewportRatio render targets; {0,0} = the host target's size.
    glm::uvec2 viewportSize{0, 0};
};

}  // namespace fxrt::gl
