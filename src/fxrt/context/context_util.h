// fxrt context (internal): GL_RENDERER/GL_VERSION through a context's own entry points.
#pragma once

#include <string>

#include "fxrt/context/graphics_context.h"

namespace fxrt::detail {

std::string rendererString(const GraphicsContext& context);
// Major*10+minor of the current context, 0 when unknown.
int currentGlVersion(const GraphicsContext& context);

// Marks every library loaded so far as never unloaded. Mesa unloads its driver when the last
// display closes (eglTerminate, glfwTerminate); what the driver keeps for the process then
// becomes "<unknown module>" leaks in LeakSanitizer's report, which no suppression can name.
// Pinned, it stays reachable and attributable, and a later context does not load it again.
void pinLoadedLibraries();

}  // namespace fxrt::detail
