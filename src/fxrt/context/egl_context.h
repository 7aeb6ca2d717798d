// fxrt context: EGL headless context on Mesa without any surface: platform
// EGL_MESA_platform_surfaceless first, EGL_EXT_platform_device second; made current with
// EGL_NO_SURFACE, so there is no usable framebuffer 0: render into a gl::HostTarget.
#pragma once

#include "fxrt/context/graphics_context.h"

namespace fxrt {

ContextResult createEglContext(uint32_t width, uint32_t height);

}  // namespace fxrt
