#include "fxrt/gl/semantic_binding.h"

#include <algorithm>
#include <cstring>

#include <glm/gtc/matrix_inverse.hpp>

#include "fxrt/scene/transforms.h"

namespace fxrt::gl {

std::vector<float> semanticValue(const HostBinding& b, const ValueType& t, const FrameContext& f, glm::uvec2 viewport) {
    std::vector<float> out(t.componentCount(), 0.0f);
    if (isMatrixValue(b.value)) {
        glm::mat4 m(1.0f);
        switch (b.value) {
            case HostValue::World: m = f.world; break;
            case HostValue::View: m = f.view; break;
            case HostValue::Projection: m = f.projection; break;
            case HostValue::WorldView: m = f.view * f.world; break;
            case HostValue::ViewProjection: m = f.projection * f.view; break;
            case HostValue::WorldViewProjection: m = f.projection * f.view * f.world; break;
            case HostValue::ParaboloidBasis: m = paraboloidBasis(f.reflectorTransform); break;
            default: break;
        }
        switch (b.variant) {
            case MatrixVariant::Plain: break;
            case MatrixVariant::Inverse: m = glm::inverse(m); break;
            case MatrixVariant::Transpose: m = glm::transpose(m); break;
            case MatrixVariant::InverseTranspose: m = glm::transpose(glm::inverse(m)); break;
        }
        // HLSL row r = GLM column r (frame_context.h).
        for (uint32_t r = 0; r < t.rows; ++r)
            for (uint32_t c = 0; c < t.columns; ++c) out[r * t.columns + c] = m[r][c];
        return out;
    }
    auto vector = [&](glm::vec3 v, float w) {
        for (uint32_t i = 0; i < 3 && i < out.size(); ++i) out[i] = v[int(i)];
        if (out.size() > 3) out[3] = w;
    };
    const glm::mat4 cameraWorld = glm::inverse(f.view);
    switch (b.value) {
        case HostValue::CameraPosition: vector(f.cameraPosition ? *f.cameraPosition : glm::vec3(cameraWorld[3]), 1.0f); break;
        // GLM views look down -z (lookAt): the camera's forward is its world-space -z axis.
        case HostValue::CameraDirection: vector(glm::normalize(-glm::vec3(cameraWorld[2])), 0.0f); break;
        case HostValue::CameraNear:
            for (auto& v : out) v = f.nearPlane;
            break;
        case HostValue::CameraFar:
            for (auto& v : out) v = f.farPlane;
            break;
        case HostValue::Time:
            for (auto& v : out) v = f.time;
            break;
        case HostValue::ElapsedTime:
            for (auto& v : out) v = f.elapsedTime;
            break;
        case HostValue::ViewportSize:
            out[0] = float(viewport.x);
            out[1] = float(viewport.y);
            if (t.columns >= 4) {
                out[2] = viewport.x ? 1.0f / float(viewport.x) : 0.0f;
                out[3] = viewport.y ? 1.0f / float(viewport.y) : 0.0f;
            }
            break;
        case HostValue::TexelSize:
        case HostValue::HalfTexelSize: {
            const float share = b.value == HostValue::HalfTexelSize ? 0.5f : 1.0f;
            out[0] = viewport.x ? share / float(viewport.x) : 0.0f;
            out[1] = viewport.y ? share / float(viewport.y) : 0.0f;
            break;
        }
        case HostValue::LightDirection: vector(glm::normalize(f.lightDirection), 0.0f); break;
        case HostValue::LightPosition: vector(f.lightPosition(), 1.0f); break;
        case HostValue::LightColor: vector(f.lightColor, 1.0f); break;
        default: break;
    }
    return out;
}

std::vector<float> hostBoundValue(const HostBinding& binding, const ValueType& type, std::span<const uint32_t> current,
                                  const FrameContext& frame, glm::uvec2 viewportSize) {
    if (binding.wholeParameter()) return semanticValue(binding, type, frame, viewportSize);
    ValueType components = type;
    components.columns = binding.componentCount;
    const std::vector<float> host = semanticValue(binding, components, frame, viewportSize);
    std::vector<float> value(current.size());
    std::memcpy(value.data(), current.data(), current.size() * sizeof(float));
    // The other components are the author's (SaoFilter packs Far and MaxAO beside the size).
    if (binding.firstComponent + host.size() <= value.size())
        std::copy(host.begin(), host.end(), value.begin() + binding.firstComponent);
    return value;
}

}  // namespace fxrt::gl
