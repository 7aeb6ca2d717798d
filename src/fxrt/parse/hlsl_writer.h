// fxrt parse: lays the kept tokens out as the HLSL text glslang compiles.
//
// Implements the "preprocessed HLSL contract": each kept token goes to its original line
// and column (removed effect syntax leaves spaces, newlines stay), and a `#line N "file"`
// directive is written wherever the file or the line sequence jumps (includes, macro
// expansions), so a glslang message at (line, col) of the text is a place in a user file.
#pragma once

#include <string>

#include "fxrt/parse/token.h"

namespace fxrt {

std::string writeHlsl(const PreprocessedSource& source);

}  // namespace fxrt
