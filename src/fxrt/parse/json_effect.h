// fxrt parse: the JSON form of an effect (schema: effects/fxrt-effect.schema.json).
//
// It describes the same EffectDesc as a .fx file: parameters, textures, samplers,
// techniques, passes, states, render targets, and the HLSL code inline or by file.
// writeJsonEffect(parseFx(x)) loaded by parseJsonEffect gives back the same model.
#pragma once

#include <string>
#include <string_view>

#include "fxrt/parse/load_options.h"

namespace fxrt {

LoadResult parseJsonEffect(std::string_view text, const std::string& path, const LoadOptions& options = {});

// Pretty-printed JSON (2-space indent, trailing newline). Total: every EffectDesc field
// that is set is written; unset optionals are omitted.
std::string writeJsonEffect(const EffectDesc& effect);

// One pass's render state as writeJsonEffect writes it (only the states the file set, one
// spelling of each), for the other writers of the model (`fxrt reflect`) to embed.
std::string writeJsonRenderState(const RenderState& state);

}  // namespace fxrt
