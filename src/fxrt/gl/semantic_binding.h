// fxrt gl: the values of host-bound parameters, computed from the host's FrameContext.
//
// Which parameters are host-bound, and to what, is the model's rule (model/host_semantics.h:
// by semantic, else by the name D3D hosts set it by, or by a macro naming its components). Values are GLM matrices
// (frame_context.h): WORLDVIEWPROJECTION = P*V*W; a TRANSPOSE variant uploads the
// transpose, so mul(WVPT, v) == mul(v, WVP) as in D3D.
#pragma once

#include <span>
#include <vector>

#include <glm/glm.hpp>

#include "fxrt/gl/frame_context.h"
#include "fxrt/model/effect_desc.h"
#include "fxrt/model/host_semantics.h"

namespace fxrt::gl {

// The value for `parameter`'s type in HLSL order (componentCount() floats).
std::vector<float> semanticValue(const HostBinding& binding, const ValueType& type, const FrameContext& frame,
                                 glm::uvec2 viewportSize);
// What a host-bound parameter of `type` holds after the host sets it: semanticValue, or for a
// binding of some components (`#define ViewportSize P.xy`) `current` (its value as it is, as
// float bits) with the host's value in those components only.
std::vector<float> hostBoundValue(const HostBinding& binding, const ValueType& type, std::span<const uint32_t> current,
                                  const FrameContext& frame, glm::uvec2 viewportSize);

}  // namespace fxrt::gl
