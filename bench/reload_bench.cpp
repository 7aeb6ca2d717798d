// reload_bench: hot-reload latency — effect file saved to the first frame drawn with the
// new effect — for the shipped effects, with Mesa's shader cache off and on.
//
// Headless (OSMesa, llvmpipe). For each effect, the browser's own pieces (LiveEffect:
// inotify watcher + reloader thread + gl::Effect swap; SampleRenderer: the sample's whole
// frame) run on a copy of effects/ and samples/ in a temporary folder (Mesa's own cache
// decides only how cold llvmpipe's compile of a changed program is).
//
// Two kinds of edit, each saved the way editors do (write a temporary file, rename it over
// the original):
//   end-of-file  a comment appended to the effect file: no shader's source changes, so
//                every shader comes back from the reloader's in-memory shader cache;
//   pixel-shader a factor of 1.000d put into an expression of the drawn pixel shader (in
//                whichever file defines it): that shader's source and GLSL change, so glslang
//                recompiles the shaders that reach it and GL links that pass's program anew
//                (cold whether Mesa's cache is on or off: the GLSL is new, for up to 9
//                edits); every other pass shares the previous effect's linked program.
//   pixel+warmup the pixel-shader edit with the reload warm-up (gl/program_warmup.h): the
//                reloader's thread links the new program on a context sharing the render
//                context's objects and draws once with it there; the render thread adopts
//                the program and links nothing;
//   pixel+link   the same without the warm-up draw (link only on the reloader's thread);
//   cold-all     the end-of-file edit as every reload was before: all techniques compiled,
//                no shader reused, every pass linked anew, Boost.Wave over every file
//                (no PreprocessMemo) — the baseline, same run.
// Otherwise, like the browser, only the techniques the frame draws are compiled.
//
// Printed per effect and edit (medians over the edits): total save->frame, and its parts:
// detect (save -> build start: inotify + settle), parse (and how many edits were spliced
// into the last preprocessing instead of a full Wave run), compile (glslang + SPIRV-Cross,
// with the shaders compiled / reused), GL create (gl::Effect::create: GL compile + link +
// resources; programs linked: the rest are shared with the previous effect's identical
// passes), warmup (on the reloader's thread: link + warm-up draw), first frame (incl.
// llvmpipe's lazy shader JIT), a steady frame for comparison, blocked (the render thread's
// frame that swaps the effect in: update() + the first frame), and fxrt's share = save -> new effect swapped in, minus GL create: detect +
// parse + compile + publishing and swapping (the frame itself is not fxrt's reload work).
//
//   reload_bench [--edits N] [--effect NAME]... [--context osmesa|egl]
//                (runs itself twice: cache off, cache on; Mesa's and NVIDIA's disk caches)
#include <malloc.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <optional>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "fxrt/context/graphics_context.h"
#include "fxrt/gl/device.h"
#include "fxrt/gl/host_target.h"
#include "samples/browser/live_effect.h"
#include "samples/browser/sample_definition.h"
#include "samples/browser/sample_renderer.h"

namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;
using namespace fxrt;
using namespace fxrt::samples;

double ms(Clock::duration d) { return std::chrono::duration<double, std::milli>(d).count(); }

double median(std::vector<double> v) {
    if (v.empty()) return 0.0;
    std::sort(v.begin(), v.end());
    return v[v.size() / 2];
}

long minorFaults() {
    rusage u{};
    getrusage(RUSAGE_SELF, &u);
    return u.ru_minflt;
}

std::string readText(const fs::path& p) {
    std::ifstream in(p, std::ios::binary);
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
}

void saveViaRename(const fs::path& p, const std::string& text) {
    fs::path temp = p.string() + ".bench~";
    {
        std::ofstream out(temp, std::ios::binary | std::ios::trunc);
        out << text;
    }
    fs::rename(temp, p);
}

struct Case {
    std::string name;    // printed
    std::string sample;  // samples/<sample>.json
    std::optional<EnvironmentMapping> mapping;
    // The pixel-shader edit: `needle` in the drawn pixel shader's body becomes `replacement`
    // with %d = 1..9 (+10 per pixel-shader row; a factor of 1.000d: a new value, so new GLSL,
    // an invisible change).
    std::string needle, replacement;
};

struct Row {
    std::vector<double> total, detect, parse, compile, glCreate, firstFrame, share, faults, compiled, reused, linked;
    std::vector<double> warmup, blocked;  // worker-side link + warm-up draw; longest render-thread frame of the reload
    int spliced = 0;  // edits whose preprocessing was spliced in (PreprocessMemo), not a full Wave run
    double steadyFrame = 0;
    int failed = 0;
};

// Baseline: the end-of-file edit with every technique compiled, no shader reuse and no
// program sharing: what every reload cost before those existed, measured in the same run.
// PixelShaderWarm: the pixel-shader edit with the reload warm-up (a context sharing the render
// context's objects links the new program and draws once with it on the reloader's thread).
// PixelShaderLink: the same, linking on that context without the warm-up draw.
enum class EditKind { EndOfFile, PixelShader, PixelShaderWarm, PixelShaderLink, Baseline };

// The file defining `function` (the effect or one of the files beside it) and the offset of
// the end of the line holding its body's opening brace; nullopt when it cannot be found.
std::optional<std::pair<fs::path, size_t>> findFunctionBrace(const fs::path& effectFile, const std::string& function) {
    std::vector<fs::path> files{effectFile};
    for (const auto& e : fs::recursive_directory_iterator(effectFile.parent_path()))
        if (e.is_regular_file() && e.path() != effectFile) files.push_back(e.path());
    for (const fs::path& file : files) {
        const std::string text = readText(file);
        for (size_t at = text.find(function + "("); at != std::string::npos; at = text.find(function + "(", at + 1)) {
            if (at > 0 && (std::isalnum(static_cast<unsigned char>(text[at - 1])) || text[at - 1] == '_')) continue;
            size_t close = text.find(')', at);
            size_t brace = close == std::string::npos ? close : text.find_first_not_of(" \t\r\n", close + 1);
            // `F(...) : SEMANTIC {` or `F(...) {`
            if (brace != std::string::npos && text[brace] == ':') {
                brace = text.find_first_of("{;", brace);
            }
            if (brace == std::string::npos || text[brace] != '{') continue;
            size_t eol = text.find('\n', brace);
            return std::make_pair(file, eol == std::string::npos ? text.size() : eol);
        }
    }
    return std::nullopt;
}

bool drawFrame(SampleRenderer& renderer, LiveEffect& clear, LiveEffect& live, LiveEffect* env,
               const SampleDefinition& sample, const FrameSettings& settings, const gl::HostTarget& target,
               GraphicsContext& context) {
    SampleRenderer::Effects e;
    e.clear = clear.effect();
    e.effect = live.effect();
    e.which = sample.currentEffect();
    e.environment = env ? env->effect() : live.effect();
    if (sample.environment) e.environmentTechnique = sample.environment->technique;
    Diagnostics d;
    renderer.draw(e, settings, target, d);
    context.swapBuffers();  // headless: glFinish, so the frame is really drawn
    return !d.hasErrors();
}

Row runCase(const Case& c, const fs::path& root, int edits, EditKind kind, gl::Device& device, GraphicsContext& context,
            const std::string& clearFx) {
    Row row;
    SampleResult loaded = loadSampleFile((root / "samples" / (c.sample + ".json")).string());
    if (!loaded.sample) {
        std::fprintf(stderr, "%s: cannot load sample\n", c.name.c_str());
        row.failed = edits;
        return row;
    }
    SampleDefinition sample = *loaded.sample;
    if (c.mapping) sample.mapping = *c.mapping;
    const SampleEffect* which = sample.currentEffect();

    // As the browser does: compile only the techniques the frame draws.
    LiveEffect clear(device, clearFx);
    LiveEffectOptions liveOptions;
    if (kind == EditKind::Baseline) {
        liveOptions.reuseShaders = liveOptions.sharePrograms = false;  // and all techniques
        liveOptions.incrementalPreprocess = false;
    } else {
        liveOptions.techniques = sample.techniquesDrawnFrom(which->file);
    }
    if (kind == EditKind::PixelShaderWarm || kind == EditKind::PixelShaderLink) {
        liveOptions.warmupContext = [&context] { return context.createSharedContext(); };
        liveOptions.warmupViewport = {640, 480};
        liveOptions.warmupDraw = kind == EditKind::PixelShaderWarm;
    }
    LiveEffect live(device, which->file, liveOptions);
    std::unique_ptr<LiveEffect> env;
    if (sample.environment && sample.environment->file != which->file) {
        LiveEffectOptions envOptions;
        envOptions.techniques = sample.techniquesDrawnFrom(sample.environment->file);
        env = std::make_unique<LiveEffect>(device, sample.environment->file, envOptions);
    }
    clear.waitForAttempts(1, std::chrono::seconds(120));
    live.waitForAttempts(1, std::chrono::seconds(120));
    if (env) env->waitForAttempts(1, std::chrono::seconds(120));
    if ((kind == EditKind::PixelShaderWarm || kind == EditKind::PixelShaderLink) && !live.warmupActive()) {
        std::fprintf(stderr, "%s: reload warm-up is off: %s\n", c.name.c_str(), live.warmupUnavailable().c_str());
        row.failed = edits;
        return row;
    }
    if (!live.effect()) {
        std::fprintf(stderr, "%s: the effect did not build\n", c.name.c_str());
        row.failed = edits;
        return row;
    }

    SampleRenderer renderer(device);
    Diagnostics meshProblems;  // the benchmark's samples use built-in meshes
    renderer.setSample(sample, meshProblems);
    gl::HostTarget target = gl::HostTarget::create(device, 640, 480);
    FrameSettings settings;
    settings.camera = OrbitCamera(sample.camera.target, sample.camera.distance, sample.camera.yaw, sample.camera.pitch);
    std::vector<double> steady;
    for (int i = 0; i < 5; ++i) {
        auto t = Clock::now();
        drawFrame(renderer, clear, live, env.get(), sample, settings, target, context);
        if (i >= 2) steady.push_back(ms(Clock::now() - t));
    }
    row.steadyFrame = median(steady);

    // What the edit touches: the effect file's end, or the drawn pixel shader's body.
    fs::path editFile = which->file;
    size_t editAt = std::string::npos;  // npos: the end of the file
    if (kind == EditKind::PixelShader || kind == EditKind::PixelShaderWarm || kind == EditKind::PixelShaderLink) {
        std::string technique = which->techniques.reflector.empty() ? which->technique : which->techniques.reflector;
        gl::Technique* t = technique.empty() ? (live.effect()->techniqueCount() ? &live.effect()->technique(0) : nullptr)
                                             : live.effect()->findTechnique(technique);
        const ShaderDesc* ps = t && t->passCount() ? t->pass(0).desc().shader(ShaderStage::Pixel) : nullptr;
        auto found = ps ? findFunctionBrace(which->file, ps->entryPoint) : std::nullopt;
        if (!found) {
            std::fprintf(stderr, "%s: cannot find the drawn pixel shader's definition\n", c.name.c_str());
            row.failed = edits;
            return row;
        }
        editFile = found->first;
        editAt = readText(editFile).find(c.needle, found->second);
        if (editAt == std::string::npos) {
            std::fprintf(stderr, "%s: '%s' is not in %s's body\n", c.name.c_str(), c.needle.c_str(), ps->entryPoint.c_str());
            row.failed = edits;
            return row;
        }
    }
    const std::string original = readText(editFile);
    for (int i = 0; i < edits; ++i) {
        const uint64_t swapsBefore = live.swaps();
        const long faultsBefore = minorFaults();
        std::string edited;
        if (editAt == std::string::npos) {
            edited = original + "\n// reload_bench edit " + std::to_string(i) + "\n";
        } else {
            char replacement[256];
            // Each pixel-shader row its own factors (1..9, 11..19, 21..29), so no row finds the
            // GLSL of another in Mesa's cache (cache on): every row's edits are new to the driver.
            const int row = kind == EditKind::PixelShaderWarm ? 1 : kind == EditKind::PixelShaderLink ? 2 : 0;
            std::snprintf(replacement, sizeof replacement, c.replacement.c_str(), 10 * row + 1 + i % 9);
            edited = original.substr(0, editAt) + replacement + original.substr(editAt + c.needle.size());
        }
        const auto saved = Clock::now();
        saveViaRename(editFile, edited);
        bool swapped = false;
        Clock::time_point swapAt, updateStart;
        while (Clock::now() - saved < std::chrono::seconds(60)) {
            updateStart = Clock::now();
            if (live.update() || live.swaps() != swapsBefore) {
                swapped = true;
                swapAt = Clock::now();
                break;
            }
            if (live.attemptsSeen() > 0 && live.failing()) break;
            std::this_thread::sleep_for(std::chrono::microseconds(200));
        }
        if (!swapped) {
            ++row.failed;
            continue;
        }
        drawFrame(renderer, clear, live, env.get(), sample, settings, target, context);
        const auto done = Clock::now();
        // The render thread's frame that swaps: update() (GL create) + the first frame. The
        // reload's work before it ran on the reloader's thread while the render thread was
        // free to draw the last good effect; this is the one frame it was held up for.
        const double longest = ms(done - updateStart);
        const SwapTiming& s = live.lastSwap();
        const double total = ms(done - saved);
        const double first = ms(done - swapAt);
        row.total.push_back(total);
        row.detect.push_back(ms(s.attempt.buildStart - saved));
        row.parse.push_back(s.attempt.loadMilliseconds);
        row.spliced += s.attempt.preprocessSpliced;
        row.compile.push_back(s.attempt.compileMilliseconds);
        row.glCreate.push_back(s.glCreateMilliseconds);
        row.firstFrame.push_back(first);
        row.share.push_back(ms(swapAt - saved) - s.glCreateMilliseconds);
        row.compiled.push_back(s.attempt.shadersCompiled);
        row.reused.push_back(s.attempt.shadersReused);
        row.linked.push_back(s.programsLinked);
        row.warmup.push_back(s.warmupMilliseconds);
        row.blocked.push_back(longest);
        row.faults.push_back(double(minorFaults() - faultsBefore));
        // Let the watcher see the next edit as a new save.
        std::this_thread::sleep_for(std::chrono::milliseconds(30));
    }
    saveViaRename(editFile, original);
    return row;
}

int child(int edits, const std::vector<std::string>& only, ContextKind kind) {
    // Benchmarks pin malloc's thresholds: llvmpipe otherwise page-faults in bursts.
    mallopt(M_MMAP_THRESHOLD, 256 << 20);
    mallopt(M_TRIM_THRESHOLD, 512 << 20);
    ContextResult ctx = createHeadlessContext(kind, 640, 480);
    if (!ctx.context) {
        for (const auto& d : ctx.diagnostics.items()) std::fprintf(stderr, "%s\n", formatGcc(d).c_str());
        return 2;
    }
    GraphicsContext* context = ctx.context.get();
    gl::DeviceResult dev = gl::Device::create([context](const char* n) { return context->getProcAddress(n); });
    if (!dev.device) {
        for (const auto& d : dev.diagnostics.items()) std::fprintf(stderr, "%s\n", formatGcc(d).c_str());
        return 2;
    }

    std::printf("%s; GL_KHR/ARB_parallel_shader_compile: %s\n", context->renderer().c_str(),
                dev.device->hasParallelShaderCompile() ? "yes" : "no");
    // Work on copies: the benchmark edits the files.
    std::string pattern = (fs::temp_directory_path() / "fxrt-reload-bench-XXXXXX").string();
    if (!mkdtemp(pattern.data())) return 2;
    const fs::path root = pattern, src = FXRT_SOURCE_DIR;
    fs::copy(src / "effects", root / "effects", fs::copy_options::recursive);
    fs::create_directories(root / "samples");
    for (const auto& e : fs::directory_iterator(src / "samples"))
        if (e.path().extension() == ".json") fs::copy(e.path(), root / "samples" / e.path().filename());

    const std::vector<Case> cases = {
        {"dual_paraboloid_environment_map.fx", "dual_paraboloid", EnvironmentMapping::Paraboloid,
         "OUT.color = max(forward, backward);", "OUT.color = max(forward, backward) * 1.000%d;"},
        {"cube_environment_map.fx", "dual_paraboloid", EnvironmentMapping::Cube, "texCUBE(CubeSampler, R);",
         "texCUBE(CubeSampler, R) * 1.000%d;"},
        {"sphere_environment_map.fx", "dual_paraboloid", EnvironmentMapping::Sphere, "sphereMapCoords(R));",
         "sphereMapCoords(R)) * 1.000%d;"},
        {"basic_lit.fx", "basic_lit", std::nullopt, "* SpecularIntensity;", "* SpecularIntensity * 1.000%d;"},
    };
    std::printf("%-36s %-12s %7s %7s %7s %7s %7s %9s %7s %8s %7s %8s %7s %7s %7s %7s  (ms, medians of %d edits)\n",
                "effect", "edit", "total", "detect", "parse", "spliced", "compile", "shaders", "warmup", "GLcreate", "linked",
                "1stframe", "steady", "blocked", "fxrt", "faults", edits);
    for (const Case& c : cases) {
        if (!only.empty() && std::find(only.begin(), only.end(), c.name) == only.end()) continue;
        for (EditKind kind : {EditKind::Baseline, EditKind::EndOfFile, EditKind::PixelShader, EditKind::PixelShaderWarm,
                              EditKind::PixelShaderLink}) {
            Row r = runCase(c, root, edits, kind, *dev.device, *context, (src / "samples/browser/clear.fx").string());
            char shaders[32];
            std::snprintf(shaders, sizeof shaders, "%.0f+%.0f", median(r.compiled), median(r.reused));
            char spliced[32];
            std::snprintf(spliced, sizeof spliced, "%d/%zu", r.spliced, r.total.size());
            std::printf("%-36s %-12s %7.1f %7.1f %7.1f %7s %7.1f %9s %7.1f %8.1f %7.0f %8.1f %7.1f %7.1f %7.1f %7.0f%s\n",
                        c.name.c_str(),
                        kind == EditKind::Baseline      ? "cold-all"
                        : kind == EditKind::EndOfFile   ? "end-of-file"
                        : kind == EditKind::PixelShader     ? "pixel-shader"
                        : kind == EditKind::PixelShaderWarm ? "pixel+warmup"
                                                            : "pixel+link",
                        median(r.total), median(r.detect), median(r.parse), spliced, median(r.compile), shaders,
                        median(r.warmup), median(r.glCreate), median(r.linked), median(r.firstFrame), r.steadyFrame,
                        median(r.blocked), median(r.share), median(r.faults),
                        r.failed ? ("  (" + std::to_string(r.failed) + " edits not reloaded)").c_str() : "");
            std::fflush(stdout);
        }
    }
    std::printf("(spliced: edits whose preprocessing was spliced into the last one instead of a full Boost.Wave run;\n"
                " shaders: compiled by glslang + reused from the in-memory cache; linked: GL programs compiled and linked,\n"
                " the others shared with the previous effect's identical passes; per reload;\n"
                " warmup: on the reloader's thread, linking and drawing once with the new programs on a context sharing\n"
                " the render context's objects (pixel+warmup; pixel+link: linking only, no draw); blocked: the render thread's frame that swaps the\n"
                " new effect in, update() + draw (every frame before it draws the last good effect), to compare with steady)\n");
    dev.device.reset();
    ctx.context.reset();
    std::error_code ec;
    fs::remove_all(root, ec);
    return 0;
}

}  // namespace

int main(int argc, char** argv) {
    int edits = 8;
    bool isChild = false;
    ContextKind kind = ContextKind::OSMesa;
    std::vector<std::string> only;
    std::vector<std::string> passOn;
    for (int i = 1; i < argc; ++i) {
        std::string a = argv[i];
        if (a == "--child") {
            isChild = true;
        } else if (a == "--edits" && i + 1 < argc) {
            edits = std::max(1, std::atoi(argv[++i]));
            passOn.insert(passOn.end(), {"--edits", std::to_string(edits)});
        } else if (a == "--effect" && i + 1 < argc) {
            only.push_back(argv[++i]);
            passOn.insert(passOn.end(), {"--effect", only.back()});
        } else if (a == "--context" && i + 1 < argc && (std::string(argv[i + 1]) == "egl" || std::string(argv[i + 1]) == "osmesa")) {
            // egl: a GPU driver through EGL (the device machine); osmesa: llvmpipe (default).
            kind = std::string(argv[++i]) == "egl" ? ContextKind::EGL : ContextKind::OSMesa;
            passOn.insert(passOn.end(), {"--context", kind == ContextKind::EGL ? "egl" : "osmesa"});
        } else {
            std::fprintf(stderr, "usage: reload_bench [--edits N] [--effect NAME]... [--context osmesa|egl]\n");
            return 2;
        }
    }
    if (isChild) return child(edits, only, kind);

    // Mesa reads its cache settings at context creation: one process per setting.
    setenv("LP_NUM_THREADS", std::getenv("LP_NUM_THREADS") ? std::getenv("LP_NUM_THREADS") : "2", 1);
    std::string cacheDir = (fs::temp_directory_path() / ("fxrt-reload-bench-mesa-" + std::to_string(getpid()))).string();
    int status = 0;
    for (const bool cacheOn : {false, true}) {
        std::printf("\n== Mesa shader cache %s (LP_NUM_THREADS=%s)\n", cacheOn ? "ON" : "OFF", std::getenv("LP_NUM_THREADS"));
        std::fflush(stdout);
        pid_t pid = fork();
        if (pid == 0) {
            setenv("MESA_SHADER_CACHE_DISABLE", cacheOn ? "false" : "true", 1);
            setenv("__GL_SHADER_DISK_CACHE", cacheOn ? "1" : "0", 1);  // NVIDIA's own cache
            setenv("MESA_SHADER_CACHE_DIR", cacheDir.c_str(), 1);
            std::vector<char*> args{argv[0], const_cast<char*>("--child")};
            for (std::string& s : passOn) args.push_back(s.data());
            args.push_back(nullptr);
            execv("/proc/self/exe", args.data());
            _exit(127);
        }
        int st = 0;
        waitpid(pid, &st, 0);
        if (!WIFEXITED(st) || WEXITSTATUS(st) != 0) status = 1;
    }
    std::error_code ec;
    fs::remove_all(cacheDir, ec);
    return status;
}
