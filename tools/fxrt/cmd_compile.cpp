// `fxrt compile`: the GLSL and SPIR-V fxrt generates, per technique/pass/stage, to look at
// or to feed other tools (spirv-val, glslangValidator).
#include <fmt/format.h>

#include <cstdio>
#include <filesystem>
#include <set>

#include "commands.h"
#include "fxrt/core/output_policy.h"
#include "fxrt/image/image_io.h"
#include "diagnostics_output.h"
#include "fxrt/pipeline/build_effect.h"
#include "reflection_json.h"

namespace fxrt::cli {

namespace {

// Technique and pass names come from the effect file: keep them from escaping DIR or
// producing names a shell or another OS chokes on.
std::string safeName(const std::string& name) {
    std::string out;
    for (unsigned char c : name) out += (std::isalnum(c) || c == '_' || c == '-') ? char(c) : '_';
    return out.empty() ? std::string("_") : out;
}

std::string stageName(ShaderStage stage) {
    std::string s(toString(stage));
    for (char& c : s) c = char(std::tolower(static_cast<unsigned char>(c)));
    return s;
}

}  // namespace

int runCompile(const ParsedArgs& args) {
    namespace fs = std::filesystem;
    if (args.positionals.size() != 1) return usageError("compile", "give exactly one effect file");
    const auto outDir = args.value("out");
    if (!outDir || outDir->empty()) return usageError("compile", "no output folder given (--out DIR)");
    DiagnosticsFormat format = DiagnosticsFormat::Gcc;
    if (auto f = args.value("diagnostics-format")) {
        auto parsed = parseDiagnosticsFormat(*f);
        if (!parsed) return usageError("compile", fmt::format("--diagnostics-format must be gcc, json or github, not '{}'", *f));
        format = *parsed;
    }
    DiagnosticReporter reporter(format);
    BuildOptions options;
    options.load = loadOptionsFrom(args);
    options.compile.techniques = args.all("technique");
    const BuildResult r = buildEffect(args.positionals[0], options);
    reporter.report(r.diagnostics);
    if (!r.succeeded()) {
        std::fprintf(stderr, "fxrt compile: nothing written (the effect has errors)\n");
        return kExitError;
    }
    std::error_code ec;
    fs::create_directories(*outDir, ec);
    if (ec) {
        reporter.report(Diagnostic{Severity::Error, {*outDir, 0, 0}, "cannot create folder: " + ec.message()});
        return kExitError;
    }
    const CompiledEffect& effect = *r.compiled();
    Diagnostics writeDiagnostics;
    size_t written = 0;
    auto write = [&](const fs::path& path, std::string_view bytes) {
        if (auto refusal = outputRefusal(path.string(), effect.desc.hlsl.files)) {  // never onto the effect or an include
            writeDiagnostics.error({path.string(), 0, 0}, *refusal);
            return;
        }
        if (writeFileAtomically(path.string(), bytes, writeDiagnostics)) {
            std::printf("%s\n", path.c_str());
            ++written;
        }
    };
    // safeName() maps "a b" and "a_b" to one name: later ones get -2, -3 ... so none is overwritten.
    std::set<std::string> bases;
    for (const auto& technique : effect.techniques) {
        for (const auto& pass : technique.passes) {
            for (uint32_t index : pass.shaders) {
                if (index >= effect.shaders.size()) continue;
                const CompiledShader& shader = effect.shaders[index];
                const std::string wanted =
                    fmt::format("{}.{}.{}", safeName(technique.name), safeName(pass.name), stageName(shader.stage));
                std::string base = wanted;
                for (int n = 2; !bases.insert(base).second; ++n)
                    base = fmt::format("{}.{}-{}.{}", safeName(technique.name), safeName(pass.name), n, stageName(shader.stage));
                if (base != wanted)
                    std::fprintf(stderr, "fxrt compile: technique '%s' pass '%s' writes %s.* (%s.* is taken by another "
                                         "technique or pass)\n",
                                 technique.name.c_str(), pass.name.c_str(), base.c_str(), wanted.c_str());
                write(fs::path(*outDir) / (base + ".glsl"), shader.glsl);
                write(fs::path(*outDir) / (base + ".spv"),
                      std::string_view(reinterpret_cast<const char*>(shader.spirv.data()),
                                       shader.spirv.size() * sizeof(uint32_t)));
            }
        }
    }
    write(fs::path(*outDir) / "reflection.json",
          reflectionToJson(effect).dump(2, ' ', false, nlohmann::ordered_json::error_handler_t::replace) + "\n");
    reporter.report(writeDiagnostics);
    return writeDiagnostics.hasErrors() ? kExitError : kExitOk;
}

}  // namespace fxrt::cli
