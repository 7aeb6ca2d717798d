// fxrt parse: the effect-syntax parser over preprocessed tokens (D3D9 technique/pass,
// D3D10/11 technique10/11, parameters, annotations, textures, samplers, state blocks).
//
// It fills an EffectDesc and marks every token of effect-only syntax as removed, so the
// HLSL writer can emit the clean translation unit. Syntax errors stop the parse (the first
// error is the one users read); semantic errors (unknown state, bad value, unknown
// texture) are reported and parsing goes on. Errors are Diagnostics; nothing throws out.
#pragma once

#include "fxrt/parse/load_options.h"
#include "fxrt/parse/token.h"

namespace fxrt {

// Parses `source` into `effect` (techniques, parameters, ...; not hlsl). Returns false when
// a syntax error stopped it.
bool parseEffectTokens(PreprocessedSource& source, const LoadOptions& options, EffectDesc& effect,
                       Diagnostics& diagnostics);

}  // namespace fxrt
