// fxrt parse: the model's rules that do not depend on the syntax an effect was written in.
//
// Both front ends (.fx and JSON) call finishEffect() on what they parsed, so a rule such as
// the render-target byte budget exists once (the format table is model/pixel_formats.h).
#pragma once

#include <vector>

#include "fxrt/core/diagnostic.h"
#include "fxrt/model/effect_desc.h"
#include "fxrt/parse/load_options.h"

namespace fxrt {

// Resolves what the host binds (resolveHostBindings, model/host_semantics.h; `macros` are the
// .fx file's object-like #defines, which can name a parameter's components by a host name;
// JSON effects have none), then checks `effect` against `options.limits` (render targets of
// fixed size, with their layers and mip chains, against maxRenderTargetBytes; viewport-sized
// ones are counted when the runtime creates them) and reports at each offending declaration.
void finishEffect(EffectDesc& effect, const LoadOptions& options, Diagnostics& diagnostics,
                  const std::vector<ObjectMacro>& macros = {});

}  // namespace fxrt
