// fxrt image: the picture a post-process effect reads when the host has no scene of its own.
//
// `fxrt render post.fx` without `--input` feeds this as the scene colour (ScriptExternal):
// a hue sweep left to right over a brightness ramp top to bottom, a grid every eighth of the
// picture, a white ring and three small over-bright discs (HDR values above 1 in RGBA32F, so
// bloom and tone-mapping effects have highlights to act on). The same pixels every run.
#pragma once

#include <cstdint>

#include "fxrt/image/image.h"

namespace fxrt {

Image makeTestCard(uint32_t width, uint32_t height);  // RGBA32F

}  // namespace fxrt
