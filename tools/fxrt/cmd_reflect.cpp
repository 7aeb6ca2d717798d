// `fxrt reflect`: what an effect declares and what each pass uses. The text form is
// rendered from the same JSON document --json prints, so the two can never disagree.
#include <fmt/format.h>

#include <cstdio>

#include "commands.h"
#include "diagnostics_output.h"
#include "fxrt/pipeline/build_effect.h"
#include "reflection_json.h"

namespace fxrt::cli {

namespace {

using Json = nlohmann::ordered_json;

std::string compact(const Json& j) { return j.dump(-1, ' ', false, Json::error_handler_t::replace); }

std::string annotationsText(const Json& annotations) {
    if (annotations.empty()) return "";
    std::string out = " <";
    for (size_t i = 0; i < annotations.size(); ++i) {
        const Json& a = annotations[i];
        out += fmt::format("{}{} {} = {}", i ? "; " : "", a["type"].get<std::string>(), a["name"].get<std::string>(),
                           compact(a["value"]));
    }
    return out + ">";
}

std::string statesText(const Json& object, const char* skip = nullptr) {
    std::string out;
    for (auto it = object.begin(); it != object.end(); ++it) {
        if (it.value().is_null() || (skip && it.key() == skip)) continue;
        if (it.key() == "annotations" || it.key() == "location" || it.key() == "name" || it.key() == "kind") continue;
        out += fmt::format(" {}={}", it.key(), it.value().is_string() ? it.value().get<std::string>() : compact(it.value()));
    }
    return out;
}

void printText(const Json& r) {
    std::printf("effect %s\n", r["file"].get<std::string>().c_str());
    std::printf("parameters (%zu):\n", r["parameters"].size());
    for (const Json& p : r["parameters"]) {
        std::string line = fmt::format("  {} {}", p["type"].get<std::string>(), p["name"].get<std::string>());
        if (!p["semantic"].get<std::string>().empty()) line += " : " + p["semantic"].get<std::string>();
        if (const Json& host = p["hostBinding"]; !host.is_null()) {
            std::string how = host["by"] == "name" ? ", by name" : "";
            if (host["by"] == "macro") how = ", by #define " + host["macro"].get<std::string>();
            const std::string components = host.contains("components") ? " in ." + host["components"].get<std::string>() : "";
            line += fmt::format("  [host: {}{}{}]", host["value"].get<std::string>(), components, how);
        }
        line += annotationsText(p["annotations"]);
        if (!p["default"].is_null()) line += " = " + compact(p["default"]);
        if (!p["constantBuffer"].get<std::string>().empty()) line += "  [cbuffer " + p["constantBuffer"].get<std::string>() + "]";
        line += p["usedBy"].empty() ? "  (unused)" : "  used by " + compact(p["usedBy"]);
        std::printf("%s\n", line.c_str());
    }
    std::printf("textures (%zu):\n", r["textures"].size());
    for (const Json& t : r["textures"]) {
        std::string line = fmt::format("  {} {}", t["kind"].get<std::string>(), t["name"].get<std::string>());
        if (!t["semantic"].get<std::string>().empty()) line += " : " + t["semantic"].get<std::string>();
        if (!t["file"].get<std::string>().empty()) line += "  file " + t["file"].get<std::string>();
        if (!t["renderTarget"].is_null()) line += "  render target" + statesText(t["renderTarget"]);
        std::printf("%s\n", line.c_str());
    }
    std::printf("samplers (%zu):\n", r["samplers"].size());
    for (const Json& s : r["samplers"]) {
        std::string line = fmt::format("  {} {}", s["kind"].get<std::string>(), s["name"].get<std::string>());
        line += statesText(s);
        std::printf("%s\n", line.c_str());
    }
    if (!r["sas"].is_null())
        std::printf("SAS: ScriptClass %s, ScriptOrder %s, technique %s\n", r["sas"]["scriptClass"].get<std::string>().c_str(),
                    r["sas"]["scriptOrder"].get<std::string>().c_str(),
                    r["sas"]["technique"].is_null() ? "(first runnable)" : r["sas"]["technique"].get<std::string>().c_str());
    std::printf("techniques (%zu):\n", r["techniques"].size());
    for (const Json& t : r["techniques"]) {
        std::printf("  %s (%s, %s)\n", t["name"].get<std::string>().c_str(), t["syntax"].get<std::string>().c_str(),
                    t["runnable"].get<bool>() ? "runnable" : "NOT runnable");
        if (!t["script"].empty()) {
            std::printf("    script:");
            for (const Json& step : t["script"]) std::printf(" %s;", step.get<std::string>().c_str());
            std::printf("\n");
        }
        for (const Json& p : t["passes"]) {
            std::printf("    pass %s%s%s\n", p["name"].get<std::string>().c_str(),
                        p["runnable"].get<bool>() ? "" : " (NOT runnable)",
                        p["draw"] == "buffer"             ? " (draws a full-screen quad)"
                        : p["draw"] == "nothing"          ? " (draws nothing)"
                        : p["screenSpace"] == "clipSpace" ? " (screen-space vertex shader: draws a full-screen quad in clip space)"
                        : p["screenSpace"] == "pixels"    ? " (screen-space vertex shader: draws a full-screen quad in pixels)"
                        : p["screenSpace"] == "vertexId"  ? " (vertex shader reads no vertex input: draws 4 vertices as a strip)"
                                                          : "");
            for (const Json& why : p["reasons"])
                std::printf("      not runnable: %s:%u:%u: %s\n", why["file"].get<std::string>().c_str(),
                            why["line"].get<unsigned>(), why["column"].get<unsigned>(),
                            why["reason"].get<std::string>().c_str());
            for (const Json& s : p["shaders"])
                std::printf("      %s shader: %s %s\n", s["stage"].get<std::string>().c_str(),
                            s["profile"].get<std::string>().c_str(), s["entry"].get<std::string>().c_str());
            if (!p["renderState"].empty()) std::printf("      states:%s\n", statesText(p["renderState"]).c_str());
            if (p["targets"].is_null())
                std::printf("      draws to: the host framebuffer\n");
            else
                std::printf("      targets:%s\n", statesText(p["targets"]).c_str());
            for (const Json& v : p["vertexInputs"])
                std::printf("      input %s %s %s @ location %u\n", v["semantic"].get<std::string>().c_str(),
                            v["type"].get<std::string>().c_str(), v["name"].get<std::string>().c_str(),
                            v["location"].get<unsigned>());
            for (const Json& s : p["samplers"])
                std::printf("      sampler %s -> unit %u (%s, texture %s)\n",
                            s["sampler"].is_null() ? "?" : s["sampler"].get<std::string>().c_str(),
                            s["textureUnit"].get<unsigned>(), s["kind"].get<std::string>().c_str(),
                            s["texture"].is_null() ? "none" : s["texture"].get<std::string>().c_str());
        }
    }
    std::printf("blocks (%zu):\n", r["blocks"].size());
    for (const Json& b : r["blocks"]) {
        std::printf("  %s (GLSL %s) binding %u, %u bytes\n", b["name"].get<std::string>().c_str(),
                    b["glslName"].get<std::string>().c_str(), b["binding"].get<unsigned>(), b["size"].get<unsigned>());
        for (const Json& m : b["members"])
            std::printf("    @%-5u %s %s (%u bytes%s)\n", m["offset"].get<unsigned>(), m["type"].get<std::string>().c_str(),
                        m["name"].get<std::string>().c_str(), m["size"].get<unsigned>(),
                        m["rowMajor"].get<bool>() ? ", row_major" : "");
    }
}

}  // namespace

int runReflect(const ParsedArgs& args) {
    if (args.positionals.size() != 1) return usageError("reflect", "give exactly one effect file");
    DiagnosticReporter reporter(DiagnosticsFormat::Gcc);
    BuildOptions options;
    options.load = loadOptionsFrom(args);
    const BuildResult r = buildEffect(args.positionals[0], options);
    reporter.report(r.diagnostics);
    // A partly failed compile still has a model worth showing (which passes broke and
    // why), but the exit code says it failed.
    if (const CompiledEffect* compiled = r.compiled()) {
        const Json doc = reflectionToJson(*compiled);
        if (args.has("json"))
            std::printf("%s\n", doc.dump(2, ' ', false, Json::error_handler_t::replace).c_str());
        else
            printText(doc);
    }
    return r.succeeded() ? kExitOk : kExitError;
}

}  // namespace fxrt::cli
