// `fxrt render`: one effect on a built-in scene, headless, to a PNG; prints the GL renderer
// and the frame time.
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <sstream>

#include <glm/glm.hpp>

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

// "eye=0,1,3 target=0,0,0 up=0,1,0 fov=45" (any subset; items split by spaces or ';').
std::string parseCameraArgument(const std::string& text, CameraSpec& camera) {
    std::string normalised = text;
    for (char& c : normalised)
        if (c == ';' || c == '\t') c = ' ';
    std::istringstream items(normalised);
    std::string item;
    bool any = false;
    while (items >> item) {
        any = true;
        const auto eq = item.find('=');
        const std::string key = item.substr(0, eq);
        const auto values = eq == std::string::npos ? std::nullopt : parseValueList(item.substr(eq + 1));
        auto finite = [](const std::vector<double>& v) {
            return std::all_of(v.begin(), v.end(), [](double x) { return std::isfinite(x) && std::abs(x) < 1e6; });
        };
        if (key == "eye" || key == "target" || key == "up") {
            if (!values || values->size() != 3 || !finite(*values))
                return fmt::format("--camera {}= takes three numbers (X,Y,Z), not '{}'", key, item);
            const std::array<float, 3> v{float((*values)[0]), float((*values)[1]), float((*values)[2])};
            if (key == "eye") camera.eye = v;
            else if (key == "target") camera.target = v;
            else camera.up = v;
        } else if (key == "fov") {
            if (!values || values->size() != 1 || !((*values)[0] > 0 && (*values)[0] < 180))
                return fmt::format("--camera fov= takes the vertical field of view in degrees (0..180), not '{}'", item);
            camera.fovYDegrees = float((*values)[0]);
        } else {
            const std::string near = closestMatch(key, {"eye", "target", "up", "fov"});
            return fmt::format("--camera: unknown item '{}'{} (eye=X,Y,Z target=X,Y,Z up=X,Y,Z fov=DEGREES)", item,
                               near.empty() ? "" : fmt::format("; did you mean '{}'?", near));
        }
    }
    if (!any) return "--camera needs eye=X,Y,Z, target=X,Y,Z, up=X,Y,Z or fov=DEGREES";
    const glm::vec3 eye = camera.eye ? glm::vec3((*camera.eye)[0], (*camera.eye)[1], (*camera.eye)[2]) : glm::vec3(0, 0, 3);
    const glm::vec3 target(camera.target[0], camera.target[1], camera.target[2]), up(camera.up[0], camera.up[1], camera.up[2]);
    if (camera.eye && glm::length(eye - target) < 1e-6f) return "--camera: eye and target are the same point";
    if (glm::length(up) < 1e-6f) return "--camera: up must not be zero";
    if (camera.eye && glm::length(glm::cross(glm::normalize(target - eye), up)) < 1e-6f)
        return "--camera: up is parallel to the view direction";
    return {};
}

// One %d, %4d or %04d and no other '%'.
bool validFramePattern(const std::string& pattern) {
    const size_t p = pattern.find('%');
    if (p == std::string::npos || pattern.find('%', p + 1) != std::string::npos) return false;
    size_t i = p + 1;
    while (i < pattern.size() && std::isdigit(static_cast<unsigned char>(pattern[i])) && i - p <= 2) ++i;
    return i < pattern.size() && pattern[i] == 'd';
}

std::string framePath(const std::string& pattern, size_t index) {
    const size_t p = pattern.find('%');
    const size_t d = pattern.find('d', p);
    const std::string spec = pattern.substr(p + 1, d - p - 1);
    const int width = spec.empty() ? 0 : std::atoi(spec.c_str());
    std::string number = std::to_string(index);
    if (int(number.size()) < width) number.insert(0, size_t(width) - number.size(), spec[0] == '0' ? '0' : ' ');
    return pattern.substr(0, p) + number + pattern.substr(d + 1);
}

namespace {

// A whole number in [lo, hi], or nullopt.
std::optional<uint32_t> parseCount(const std::string& text, long lo, long hi) {
    char* end = nullptr;
    const long n = std::strtol(text.c_str(), &end, 10);
    if (end == text.c_str() || *end || n < lo || n > hi) return std::nullopt;
    return uint32_t(n);
}

// Each of these parses part of `fxrt render`'s command line into the request and returns the
// usage error, "" when that part is good.

std::string parseEffectAndTarget(const ParsedArgs& args, RenderRequest& request, ContextKind& kind) {
    request.effectPath = args.positionals[0];
    request.loadOptions = loadOptionsFrom(args);
    request.technique = args.value("technique").value_or("");
    request.scene = args.value("scene").value_or("sphere");
    request.allowMissingTextures = args.has("allow-missing-textures");
    request.previewValues = !args.has("no-preview-values");
    if (auto size = args.value("size")) {
        auto parsed = parseSize(*size);
        if (!parsed) return fmt::format("--size must be WxH (1..16384 each), not '{}'", *size);
        request.width = parsed->first;
        request.height = parsed->second;
    }
    if (auto c = args.value("context")) {
        auto parsed = parseContextKind(*c);
        if (!parsed) return fmt::format("--context must be osmesa or egl, not '{}'", *c);
        kind = *parsed;
    }
    return {};
}

std::string parseTiming(const ParsedArgs& args, RenderRequest& request) {
    request.timedFrames = 10;
    if (auto f = args.value("timed-frames")) {
        const auto n = parseCount(*f, 0, 10000);
        if (!n) return fmt::format("--timed-frames must be 0..10000, not '{}'", *f);
        request.timedFrames = *n;
    }
    if (auto f = args.value("frames")) {
        const auto n = parseCount(*f, 1, 10000);
        if (!n) return fmt::format("--frames must be 1..10000, not '{}'", *f);
        request.frameCount = *n;
        request.timedFrames = 0;  // a sequence is for looking at, not for timing
    }
    if (auto f = args.value("fps")) {
        const auto v = parseValueList(*f);
        if (!v || v->size() != 1 || !((*v)[0] > 0 && (*v)[0] <= 1000))
            return fmt::format("--fps must be a number in (0, 1000], not '{}'", *f);
        request.fps = float((*v)[0]);
    }
    if (auto t = args.value("time")) {
        const auto v = parseValueList(*t);
        if (!v || v->size() != 1 || !std::isfinite((*v)[0]) || std::abs((*v)[0]) > 1e7)
            return fmt::format("--time must be a number of seconds, not '{}'", *t);
        request.time = float((*v)[0]);
    }
    return {};
}

std::string parseScene(const ParsedArgs& args, RenderRequest& request) {
    for (const std::string& c : args.all("camera"))
        if (std::string error = parseCameraArgument(c, request.camera); !error.empty()) return error;
    if (auto input = args.value("input")) {
        if (input->empty()) return "--input needs an image file";
        request.inputImage = *input;
    }
    if (auto mesh = args.value("mesh")) {
        if (mesh->empty()) return "--mesh needs a .obj, .gltf or .glb file";
        request.meshPath = *mesh;
    }
    return {};
}

// A sequence writes frame_0000.png ... into -o when it is a folder, else fills -o's %d;
// `pattern` stays "" for a single frame.
std::string parseFramePattern(const std::string& out, const RenderRequest& request, std::string& pattern) {
    // The frames are read back before any is written: bound what that holds.
    if (uint64_t(request.frameCount) * request.width * request.height * 4 > (1ull << 30))
        return fmt::format("--frames {} at {}x{} would hold more than 1 GiB of images; render fewer frames or smaller ones",
                           request.frameCount, request.width, request.height);
    if (request.frameCount <= 1) return {};
    std::error_code ec;
    const bool folder = out.back() == '/' || std::filesystem::is_directory(out, ec);
    if (folder) pattern = (std::filesystem::path(out) / "frame_%04d.png").string();
    else if (out.find('%') != std::string::npos) pattern = out;
    else
        return fmt::format("with --frames {}, -o must be a folder or a pattern such as frame_%04d.png, not '{}'",
                           request.frameCount, out);
    if (!validFramePattern(pattern))
        return fmt::format("-o pattern '{}' must hold exactly one %d or %0Nd and no other %", pattern);
    return {};
}

std::string parseOverrides(const ParsedArgs& args, RenderRequest& request) {
    const SourceLocation commandLine{"<command line>", 0, 0};
    for (const std::string& s : args.all("set")) {
        const auto eq = s.find('=');
        if (eq == std::string::npos || eq == 0) return fmt::format("--set needs NAME=VALUE, not '{}'", s);
        auto values = parseValueList(s.substr(eq + 1));
        if (!values) return fmt::format("--set {}: '{}' is not a list of numbers", s.substr(0, eq), s.substr(eq + 1));
        request.parameters.push_back({s.substr(0, eq), *values, commandLine});
    }
    for (const std::string& t : args.all("texture")) {
        const auto eq = t.find('=');
        if (eq == std::string::npos || eq == 0 || eq + 1 == t.size())
            return fmt::format("--texture needs NAME=PATH, not '{}'", t);
        request.textures.push_back({t.substr(0, eq), t.substr(eq + 1), commandLine});
    }
    return {};
}

// Where each rendered image goes: -o, or the pattern's frames 0, 1, ...
std::vector<std::pair<std::string, const Image*>> imageOutputs(const std::string& out, const std::string& pattern,
                                                               const RenderOutput& result) {
    std::vector<std::pair<std::string, const Image*>> outputs;
    if (pattern.empty()) {
        outputs.emplace_back(out, &*result.image);
        return outputs;
    }
    if (!std::filesystem::path(pattern).parent_path().empty()) {
        std::error_code ec;
        std::filesystem::create_directories(std::filesystem::path(pattern).parent_path(), ec);
    }
    outputs.emplace_back(framePath(pattern, 0), &*result.image);
    for (size_t i = 0; i < result.sequence.size(); ++i) outputs.emplace_back(framePath(pattern, i + 1), &result.sequence[i]);
    return outputs;
}

// Writes every image, stopping at the first that cannot be written (an input is never
// replaced); the errors are in `written`.
bool writeImages(const std::vector<std::pair<std::string, const Image*>>& outputs, const std::vector<std::string>& inputs,
                 Diagnostics& written) {
    for (const auto& [path, image] : outputs) {
        if (auto refusal = outputRefusal(path, inputs)) {
            written.error({path, 0, 0}, *refusal + "; nothing written");
            return false;
        }
        if (!writePngFile(*image, path, written)) return false;
    }
    return true;
}

void printRenderSummary(const RenderRequest& request, const RenderOutput& result, const std::string& renderer,
                        const std::string& out, const std::vector<std::pair<std::string, const Image*>>& outputs,
                        bool sequence) {
    std::printf("renderer: %s\n", renderer.c_str());
    const std::string scene = !result.drewMesh           ? std::string("none (every pass draws a full-screen quad or nothing)")
                              : request.meshPath.empty() ? request.scene
                                                         : request.meshPath;
    std::printf("technique: %s, scene: %s, %ux%u\n", result.technique.c_str(), scene.c_str(), request.width, request.height);
    if (request.timedFrames > 0)
        std::printf("frame time: %.2f ms median of %u frames (first frame %.2f ms, includes llvmpipe shader JIT)\n",
                    result.medianFrameMs, request.timedFrames, result.firstFrameMs);
    else
        std::printf("frame time: first frame %.2f ms (includes llvmpipe shader JIT)\n", result.firstFrameMs);
    if (!sequence)
        std::printf("wrote %s\n", out.c_str());
    else
        std::printf("wrote %zu frames (%s .. %s) at %g fps from TIME %g s\n", outputs.size(), outputs.front().first.c_str(),
                    outputs.back().first.c_str(), double(request.fps), double(request.time));
}

// Renders the checked request and writes its images; --json FILE gets the frame's facts on
// every way out.
int renderAndWrite(const ParsedArgs& args, const RenderRequest& request, ContextKind kind, const std::string& out,
                   const std::string& pattern) {
    DiagnosticReporter reporter(DiagnosticsFormat::Gcc);
    Diagnostics setup;
    std::unique_ptr<RenderSession> session = RenderSession::create(kind, setup);
    reporter.report(setup);
    RenderOutput result;
    Diagnostics written;
    std::string wrote;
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
    const auto outputs = imageOutputs(out, pattern, result);
    if (!writeImages(outputs, result.inputs, written)) {
        reporter.report(written);
        return finish(kExitError);
    }
    wrote = outputs.front().first;
    printRenderSummary(request, result, session->renderer(), out, outputs, !pattern.empty());
    // The image is written either way (it shows the error texture); errors such as a missing
    // texture still fail the command.
    if (result.diagnostics.hasErrors()) return finish(kExitError);
    return finish(kExitOk);
}

}  // namespace

int runRender(const ParsedArgs& args) {
    if (args.positionals.size() != 1) return usageError("render", "give exactly one effect file");
    const auto out = args.value("output");
    if (!out || out->empty()) return usageError("render", "no output file given (-o out.png)");
    RenderRequest request;
    ContextKind kind = ContextKind::OSMesa;
    std::string pattern;
    std::string error = parseEffectAndTarget(args, request, kind);
    if (error.empty()) error = parseTiming(args, request);
    if (error.empty()) error = parseScene(args, request);
    if (error.empty()) error = parseFramePattern(*out, request, pattern);
    if (error.empty()) error = parseOverrides(args, request);
    if (!error.empty()) return usageError("render", error);
    return renderAndWrite(args, request, kind, *out, pattern);
}

}  // namespace fxrt::cli
