// fxrt CLI: load + compile one effect, reporting every diagnostic on the way.
#pragma once

#include <optional>
#include <string>

#include "diagnostics_output.h"
#include "fxrt/compile/compiler.h"
#include "fxrt/parse/load_options.h"

namespace fxrt::cli {

struct PipelineResult {
    std::optional<CompiledEffect> effect;  // present when loading succeeded and compiling produced a value
    bool hasErrors = true;
    CompileStats stats;
};

// Loads `path` (any front end) and compiles it. With `strict`, warnings count as errors.
PipelineResult loadAndCompile(const std::string& path, const LoadOptions& options, bool strict,
                              DiagnosticReporter& reporter);

}  // namespace fxrt::cli
