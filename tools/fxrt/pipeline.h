// fxrt CLI: load + compile one effect, reporting every diagnostic on the way.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "diagnostics_output.h"
#include "fxrt/compile/compiler.h"
#include "fxrt/parse/load_options.h"

namespace fxrt::cli {

struct PipelineResult {
    std::optional<CompiledEffect> effect;  // present when loading succeeded and compiling produced a value
    bool hasErrors = true;
    CompileStats stats;
};

// Loads `path` (any front end) and compiles it (only `techniques`, when not empty). With
// `strict`, warnings count as errors.
PipelineResult loadAndCompile(const std::string& path, const LoadOptions& options, bool strict,
                              DiagnosticReporter& reporter, const std::vector<std::string>& techniques = {});

}  // namespace fxrt::cli
