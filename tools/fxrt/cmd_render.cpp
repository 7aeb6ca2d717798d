// `fxrt render`: one effect on a built-in scene, headless, to a PNG; prints the GL renderer
// and the frame time.
#include <fmt/format.h>

#include <cstdio>

#include "commands.h"
#include "fxrt/core/output_policy.h"
#include "fxrt/image/image_io.h"
#include "render_session.h"
#include "test_reports.h"

namespace fxrt::cli {

std::optional<std::pair<uint32_t, uint32_t>> parseSize(const std::string& text) {
    // Digits only, range-checked before any conversion (sscanf's %u wraps 4294967297 to 1).
    const size_t x = text.find_first_of("xX");
    auto number = [](std::string_view digits) -> std::optional<uint32_t> {
        if (digits.empty() || digits.size() > 5) return std::nullopt;
        uint32_t v = 0;
        for (char c : digits) {
            if (c < '0' || c > '9') return std::nullopt;
            v = v * 10 + uint32_t(c - '0');
        }
        return v;
    };
    if (x == std::string::npos) return std::nullopt;
    auto w = number(std::string_view(text).substr(0, x));
    auto h = number(std::string_view(text).substr(x + 1));
    if (!w || !h || *w == 0 || *h == 0 || *w > 16384 || *h > 16384) return std::nullopt;
    return std::make_pair(*w, *h);
}

std::optional<ContextKind> parseContextKind(const std::string& text) {
    if (text == "osmesa") return ContextKind::OSMesa;
    if (text == "egl") return ContextKind::EGL;
    return std::nullopt;
}

int runRender(const ParsedArgs& args) {
    if (args.positionals.size() != 1) return usageError("render", "give exactly one effect file");
    const auto out = args.value("output");
    if (!out || out->empty()) return usageError("render", "no output file given (-o out.png)");

    RenderRequest request;
    request.effectPath = args.positionals[0];
    request.loadOptions = loadOptionsFrom(args);
    request.technique = args.value("technique").value_or("");
    request.scene = args.value("scene").value_or("sphere");
    request.allowMissingTextures = args.has("allow-missing-textures");
    if (auto size = args.value("size")) {
        auto parsed = parseSize(*size);
        if (!parsed) return usageError("render", fmt::format("--size must be WxH (1..16384 each), not '{}'", *size));
        request.width = parsed->first;
        request.height = parsed->second;
    }
    ContextKind kind = ContextKind::OSMesa;
    if (auto c = args.value("context")) {
        auto parsed = parseContextKind(*c);
        if (!parsed) return usageError("render", fmt::format("--context must be osmesa or egl, not '{}'", *c));
        kind = *parsed;
    }
    request.timedFrames = 10;
    if (auto f = args.value("frames")) {
        char* end = nullptr;
        const long n = std::strtol(f->c_str(), &end, 10);
        if (end == f->c_str() || *end || n < 0 || n > 10000)
            return usageError("render", fmt::format("--frames must be 0..10000, not '{}'", *f));
        request.timedFrames = uint32_t(n);
    }
    const SourceLocation commandLine{"<command line>", 0, 0};
    for (const std::string& s : args.all("set")) {
        const auto eq = s.find('=');
        if (eq == std::string::npos || eq == 0) return usageError("render", fmt::format("--set needs NAME=VALUE, not '{}'", s));
        auto values = parseValueList(s.substr(eq + 1));
        if (!values)
            return usageError("render", fmt::format("--set {}: '{}' is not a list of numbers", s.substr(0, eq), s.substr(eq + 1)));
        request.parameters.push_back({s.substr(0, eq), *values, commandLine});
    }
    for (const std::string& t : args.all("texture")) {
        const auto eq = t.find('=');
        if (eq == std::string::npos || eq == 0 || eq + 1 == t.size())
            return usageError("render", fmt::format("--texture needs NAME=PATH, not '{}'", t));
        request.textures.push_back({t.substr(0, eq), t.substr(eq + 1), commandLine});
    }

    DiagnosticReporter reporter(DiagnosticsFormat::Gcc);
    Diagnostics setup;
    std::unique_ptr<RenderSession> session = RenderSession::create(kind, setup);
    reporter.report(setup);
    RenderOutput result;
    Diagnostics written;
    std::string wrote;
    // --json FILE: the frame's facts, written on every way out once the request is valid.
    auto finish = [&](int code) {
        const auto json = args.value("json");
        if (!json) return code;
        Diagnostics all = setup;
        all.append(result.diagnostics);
        all.append(written);
        Diagnostics io;
        std::vector<std::string> inputs = result.inputs;
        inputs.push_back(request.effectPath);
        writeReportFile(*json, renderRunJson(request, result, session ? session->renderer() : "", wrote, all, code),
                        inputs, io);
        reporter.report(io);
        return io.hasErrors() ? kExitError : code;
    };
    if (!session) return finish(kExitError);
    result = session->render(request);
    reporter.report(result.diagnostics);
    if (!result.image) return finish(kExitError);
    if (auto refusal = outputRefusal(*out, result.inputs)) {
        written.error({*out, 0, 0}, *refusal + "; nothing written");
        reporter.report(written);
        return finish(kExitError);
    }
    if (!writePngFile(*result.image, *out, written)) {
        reporter.report(written);
        return finish(kExitError);
    }
    wrote = *out;
    std::printf("renderer: %s\n", session->renderer().c_str());
    std::printf("technique: %s, scene: %s, %ux%u\n", result.technique.c_str(), request.scene.c_str(), request.width,
                request.height);
    if (request.timedFrames > 0)
        std::printf("frame time: %.2f ms median of %u frames (first frame %.2f ms, includes llvmpipe shader JIT)\n",
                    result.medianFrameMs, request.timedFrames, result.firstFrameMs);
    else
        std::printf("frame time: first frame %.2f ms (includes llvmpipe shader JIT)\n", result.firstFrameMs);
    std::printf("wrote %s\n", out->c_str());
    // The image is written either way (it shows the error texture); errors such as a missing
    // texture still fail the command.
    if (result.diagnostics.hasErrors()) return finish(kExitError);
    return finish(kExitOk);
}

}  // namespace fxrt::cli
