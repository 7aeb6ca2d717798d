// fxrt samples: ImGui widgets for an effect's parameters, generated from reflection and
// the standard annotations (UIName, UIMin, UIMax, UIStep, UIWidget; SasUiControl), with a
// reset to the file's default.
//
//   UIWidget "Color" / SasUiControl "ColorPicker"  colour picker (float3/float4)
//   bool                                           checkbox
//   UIMin + UIMax                                  slider (else a drag with UIStep)
//   matrices, and parameters the host binds by semantic   read-only
//   UIWidget "None", textures, samplers, strings   not shown
// Edits go to LiveEffect::setOverride, so they survive hot reloads.
#pragma once

#include "samples/browser/live_effect.h"

namespace fxrt::samples {

void drawParameterPanel(LiveEffect& live);

}  // namespace fxrt::samples
