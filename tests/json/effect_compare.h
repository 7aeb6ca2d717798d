// tests/json: model equality for round-trip tests.
//
// Two EffectDescs are "the same effect" when every field matches except where they came
// from (SourceLocations, EffectDesc::path, HlslSource::files) and the HLSL text is equal
// modulo #line directives and whitespace layout (normalizeHlsl). describeDifference names
// the first field that differs, so a failing round trip says what broke.
#pragma once

#include <string>
#include <string_view>

#include "fxrt/model/effect_desc.h"

namespace fxrt::test {

// Drops #line lines and blank lines, trims each line, collapses whitespace runs to one
// space and removes spaces before ';', ',', ')' and ']'.
std::string normalizeHlsl(std::string_view text);

// "" when equal, else e.g. "techniques[0].passes[1].renderState.cullMode: CW vs CCW".
std::string describeDifference(const EffectDesc& a, const EffectDesc& b);

}  // namespace fxrt::test
