// `fxrt convert`: any effect -> fxrt's JSON form. Never overwrites without --force.
#include <fmt/format.h>

#include <cstdio>
#include <filesystem>

#include "commands.h"
#include "fxrt/core/output_policy.h"
#include "fxrt/image/image_io.h"
#include "fxrt/parse/json_effect.h"
#include "fxrt/parse/load_effect.h"

namespace fxrt::cli {

int runConvert(const ParsedArgs& args) {
    namespace fs = std::filesystem;
    if (args.positionals.size() != 1) return usageError("convert", "give exactly one effect file");
    const auto out = args.value("output");
    if (!out || out->empty()) return usageError("convert", "no output file given (-o OUT.json)");
    const std::string& input = args.positionals[0];
    DiagnosticReporter reporter(DiagnosticsFormat::Gcc);

    std::error_code ec;
    if (fs::exists(*out, ec)) {
        // The input itself is never a valid target, even with --force: a failed round
        // trip would destroy the user's only copy.
        if (fs::equivalent(input, *out, ec)) {
            reporter.report(Diagnostic{Severity::Error, {*out, 0, 0}, "output file is the input file; choose another name"});
            return kExitError;
        }
        if (!args.has("force")) {
            reporter.report(
                Diagnostic{Severity::Error, {*out, 0, 0}, "output file exists; pass --force to overwrite it"});
            return kExitError;
        }
    }
    LoadResult loaded = loadEffectFile(input, loadOptionsFrom(args));
    reporter.report(loaded.diagnostics);
    if (!loaded.effect || loaded.diagnostics.hasErrors()) {
        std::fprintf(stderr, "fxrt convert: nothing written (the input has errors)\n");
        return kExitError;
    }
    if (auto refusal = outputRefusal(*out, loaded.effect->hlsl.files)) {  // an include is an input too
        reporter.report(Diagnostic{Severity::Error, {*out, 0, 0}, *refusal});
        return kExitError;
    }
    Diagnostics writeDiagnostics;
    if (!writeFileAtomically(*out, writeJsonEffect(*loaded.effect), writeDiagnostics)) {
        reporter.report(writeDiagnostics);
        return kExitError;
    }
    std::printf("wrote %s\n", out->c_str());
    return kExitOk;
}

}  // namespace fxrt::cli
