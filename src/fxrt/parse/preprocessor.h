// fxrt parse: the C preprocessor pass of the .fx front end (Boost.Wave).
//
// Expands #include / #define / #if over the effect text and returns tokens that each keep
// the file:line:col they were written at (a macro's tokens get the call site). Includes are
// read through LoadOptions::fileSystem, searched in the including file's folder and then
// LoadOptions::includeDirs, and refused outside the sandbox (parse/path_sandbox.h). Every
// preprocessor error (Wave's exceptions included) becomes a positioned Diagnostic; the
// function never throws. Wave is confined to preprocessor.cpp.
#pragma once

#include <string>
#include <string_view>

#include "fxrt/parse/load_options.h"
#include "fxrt/parse/token.h"

namespace fxrt {

// On error the returned source holds what was read so far; check diagnostics.hasErrors().
PreprocessedSource preprocess(std::string_view text, const std::string& path, const LoadOptions& options,
                              Diagnostics& diagnostics);

}  // namespace fxrt
