// fxrt context (internal): GL_RENDERER/GL_VERSION through a context's own entry points.
#pragma once

#include <string>

#include "fxrt/context/graphics_context.h"

namespace fxrt::detail {

std::string rendererString(const GraphicsContext& context);
// Major*10+minor of the current context, 0 when unknown.
int currentGlVersion(const GraphicsContext& context);

}  // namespace fxrt::detail
