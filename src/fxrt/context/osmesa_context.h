// fxrt context: OSMesa headless context (GL 4.5 core through OSMesaCreateContextAttribs),
// rendering into a client-memory RGBA8 buffer that is framebuffer 0.
#pragma once

#include "fxrt/context/graphics_context.h"

namespace fxrt {

ContextResult createOsMesaContext(uint32_t width, uint32_t height);

}  // namespace fxrt
