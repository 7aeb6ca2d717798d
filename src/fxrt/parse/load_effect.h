// fxrt parse: load an effect from a file or from text, in either form.
//
// loadEffectFile() picks the front end by extension: ".json" is the JSON form
// (parse/json_effect.h), anything else (.fx, .fxh, .hlsl) the effect syntax
// (D3D9 `technique`, D3D10/11 `technique10/11`). Both give the same EffectDesc.
#pragma once

#include <string>
#include <string_view>

#include "fxrt/parse/load_options.h"

namespace fxrt {

LoadResult loadEffectFile(const std::string& path, const LoadOptions& options = {});

// `.fx` text; `path` names it in diagnostics and anchors relative #include lookups.
LoadResult parseFxEffect(std::string_view text, const std::string& path, const LoadOptions& options = {});

}  // namespace fxrt
