// fxrt gl: which parameters the runtime fills from the host's FrameContext.
//
// Recognised (case-insensitive, on the semantic, or on the name for ParaboloidBasis):
// WORLD, VIEW, PROJECTION, WORLDVIEW, VIEWPROJECTION, WORLDVIEWPROJECTION (also the
// PROJ/VIEWPROJ/WORLDVIEWPROJ/WVP short forms), each optionally suffixed INVERSE/I,
// TRANSPOSE/T, INVERSETRANSPOSE/IT (SAS spellings: WorldInverseTranspose, ViewI, WorldIT);
// CAMERAPOSITION/VIEWPOSITION (float3, or float4 with w = 1), TIME, VIEWPORTSIZE/
// VIEWPORTPIXELSIZE (float2 w,h; float4 adds 1/w,1/h), PARABOLOIDBASIS.
// Values are GLM matrices (frame_context.h): WORLDVIEWPROJECTION = P*V*W; a TRANSPOSE
// variant uploads the transpose, so mul(WVPT, v) == mul(v, WVP) as in D3D.
#pragma once

#include <cstdint>
#include <optional>
#include <string_view>
#include <vector>

#include "fxrt/gl/frame_context.h"
#include "fxrt/model/effect_desc.h"

namespace fxrt::gl {

enum class AutoSemantic : uint8_t {
    World, View, Projection, WorldView, ViewProjection, WorldViewProjection,
    CameraPosition, Time, ViewportSize, ParaboloidBasis
};
enum class MatrixVariant : uint8_t { Plain, Inverse, Transpose, InverseTranspose };

struct SemanticBinding {
    AutoSemantic semantic = AutoSemantic::World;
    MatrixVariant variant = MatrixVariant::Plain;
    friend bool operator==(const SemanticBinding&, const SemanticBinding&) = default;
};

// nullopt when the parameter is not auto-bound (unknown semantic, or a type that cannot
// hold the value: matrices need a float matrix, positions float3/4, ...).
std::optional<SemanticBinding> findSemanticBinding(const ParameterDesc& parameter);
std::optional<SemanticBinding> parseSemantic(std::string_view semantic);

// The value for `parameter`'s type in HLSL order (componentCount() floats).
std::vector<float> semanticValue(SemanticBinding binding, const ValueType& type, const FrameContext& frame,
                                 glm::uvec2 viewportSize);

}  // namespace fxrt::gl
