#include "pipeline.h"

#include "fxrt/parse/load_effect.h"

namespace fxrt::cli {

PipelineResult loadAndCompile(const std::string& path, const LoadOptions& options, bool strict,
                              DiagnosticReporter& reporter, const std::vector<std::string>& techniques) {
    PipelineResult result;
    LoadResult loaded = loadEffectFile(path, options);
    if (strict) loaded.diagnostics.promoteWarningsToErrors();
    reporter.report(loaded.diagnostics);
    if (!loaded.effect || loaded.diagnostics.hasErrors()) {
        result.hasErrors = true;
        return result;
    }
    CompileOptions compileOptions;
    compileOptions.strict = strict;
    compileOptions.techniques = techniques;
    CompileResult compiled = compileEffect(*loaded.effect, compileOptions);
    if (strict) compiled.diagnostics.promoteWarningsToErrors();
    reporter.report(compiled.diagnostics);
    result.hasErrors = compiled.diagnostics.hasErrors() || !compiled.effect;
    result.effect = std::move(compiled.effect);
    result.stats = compiled.stats;
    return result;
}

}  // namespace fxrt::cli
