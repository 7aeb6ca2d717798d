// `fxrt check`: does each effect load and compile? Diagnostics to stderr, one line per file to stdout.
#include <fmt/format.h>

#include <cstdio>

#include "commands.h"
#include "diagnostics_output.h"
#include "fxrt/pipeline/build_effect.h"

namespace fxrt::cli {

int runCheck(const ParsedArgs& args) {
    if (args.positionals.empty()) return usageError("check", "no effect file given");
    DiagnosticsFormat format = DiagnosticsFormat::Gcc;
    if (auto f = args.value("diagnostics-format")) {
        auto parsed = parseDiagnosticsFormat(*f);
        if (!parsed) return usageError("check", fmt::format("--diagnostics-format must be gcc, json or github, not '{}'", *f));
        format = *parsed;
    }
    BuildOptions options;
    options.load = loadOptionsFrom(args);
    options.strict = args.has("strict");
    options.compile.techniques = args.all("technique");
    DiagnosticReporter reporter(format);
    size_t failed = 0;
    for (const std::string& path : args.positionals) {
        const size_t errorsBefore = reporter.errorCount();
        const size_t warningsBefore = reporter.warningCount();
        const BuildResult r = buildEffect(path, options);
        reporter.report(r.diagnostics);
        const size_t errors = reporter.errorCount() - errorsBefore;
        const size_t warnings = reporter.warningCount() - warningsBefore;
        if (!r.succeeded()) {
            ++failed;
            std::printf("FAIL %s (%zu error%s, %zu warning%s)\n", path.c_str(), errors, errors == 1 ? "" : "s",
                        warnings, warnings == 1 ? "" : "s");
            continue;
        }
        const CompiledEffect& effect = *r.compiled();
        size_t runnable = 0, compiled = 0;
        for (const auto& t : effect.techniques) {
            runnable += t.runnable ? 1 : 0;
            compiled += t.compiled ? 1 : 0;
        }
        const std::string skipped = compiled == effect.techniques.size()
                                        ? std::string()
                                        : fmt::format(", {} not compiled", effect.techniques.size() - compiled);
        std::printf("OK   %s (%zu technique%s, %zu runnable%s, %zu warning%s)\n", path.c_str(),
                    effect.techniques.size(), effect.techniques.size() == 1 ? "" : "s", runnable, skipped.c_str(),
                    warnings, warnings == 1 ? "" : "s");
    }
    std::fflush(stdout);
    reporter.finish();
    return failed == 0 ? kExitOk : kExitError;
}

}  // namespace fxrt::cli
