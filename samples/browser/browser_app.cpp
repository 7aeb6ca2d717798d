#include "samples/browser/browser_app.h"

// The GL runtime brings its own GL declarations (glcorearb.h); GLFW must not add GL/gl.h.
#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>
#include <imgui.h>
#include <imgui_impl_glfw.h>
#include <imgui_impl_opengl3.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <memory>
#include <optional>
#include <thread>

#include <nlohmann/json.hpp>

#include "fxrt/context/glfw_window_context.h"
#include "fxrt/gl/device.h"
#include "fxrt/gl/host_target.h"
#include "fxrt/image/image.h"
#include "fxrt/image/image_io.h"
#include "samples/browser/browser_script.h"
#include "samples/browser/live_effect.h"
#include "samples/browser/parameter_panel.h"
#include "samples/browser/sample_definition.h"
#include "samples/browser/sample_renderer.h"

namespace fxrt::samples {

namespace {

using Clock = std::chrono::steady_clock;
using namespace std::chrono_literals;

std::string executableDir() {
    std::error_code ec;
    std::filesystem::path self = std::filesystem::read_symlink("/proc/self/exe", ec);
    return ec ? std::string(".") : self.parent_path().string();
}

std::string firstExisting(std::initializer_list<std::string> candidates) {
    std::error_code ec;
    for (const std::string& c : candidates)
        if (!c.empty() && std::filesystem::exists(c, ec)) return std::filesystem::path(c).lexically_normal().string();
    return {};
}

// A sample for an effect file given on the command line: its first technique on a sphere.
SampleDefinition sampleForEffect(const std::string& effectPath) {
    SampleDefinition s;
    s.path = effectPath;
    s.name = std::filesystem::path(effectPath).filename().string();
    s.description = "effect opened directly";
    s.scene = SceneKind::Mesh;
    SampleEffect e;
    e.file = std::filesystem::absolute(effectPath).lexically_normal().string();
    s.effects.push_back(e);
    s.camera.distance = 3.5f;
    s.camera.pitch = 0.3f;
    return s;
}

bool saveBytes(const std::string& source, const std::string& destination, bool viaRename, Diagnostics& d,
               const SourceLocation& where) {
    std::ifstream in(source, std::ios::binary);
    if (!in) {
        d.error(where, "cannot read '" + source + "'");
        return false;
    }
    std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    std::string target = viaRename ? destination + ".fxrt-save~" : destination;
    {
        std::ofstream out(target, std::ios::binary | std::ios::trunc);
        out << bytes;
        if (!out) {
            d.error(where, "cannot write '" + target + "'");
            return false;
        }
    }
    if (viaRename) {
        std::error_code ec;
        std::filesystem::rename(target, destination, ec);
        if (ec) {
            d.error(where, "cannot rename onto '" + destination + "': " + ec.message());
            return false;
        }
    }
    return true;
}

class BrowserApp {
public:
    explicit BrowserApp(BrowserOptions options) : m_options(std::move(options)) {}
    ~BrowserApp() { shutdown(); }

    BrowserRun run();

private:
    bool start();
    void shutdown();
    bool openSample(const SampleDefinition& sample);
    void openSampleFile(const std::string& path);
    void reopenEffect();
    void applyWarmup(LiveEffectOptions& options);
    void drawFrame();
    void requireDrawnTechniques();
    void handleInput();
    void drawUi();
    void drawDiagnosticsOverlay();
    bool runScriptCommand(const ScriptCommand& command);
    void writeStatus(const std::string& path);
    bool writeWindowScreenshot(const std::string& path);
    bool writeSceneScreenshot(const std::string& path);
    bool waitForFirstBuild();

    BrowserOptions m_options;
    std::string m_warmupMode;  // draw, link or off (auto resolved)
    BrowserRun m_result;
    GlfwWindowContext* m_window = nullptr;
    std::unique_ptr<GraphicsContext> m_context;
    std::unique_ptr<gl::Device> m_device;
    bool m_imgui = false;
    std::unique_ptr<LiveEffect> m_clear;
    std::unique_ptr<LiveEffect> m_live;
    std::unique_ptr<LiveEffect> m_environment;  // environment samples whose scene effect is another file
    std::unique_ptr<SampleRenderer> m_renderer;
    std::optional<gl::HostTarget> m_frameTarget;
    std::vector<std::string> m_sampleFiles, m_sampleNames;
    int m_sampleIndex = -1;
    SampleDefinition m_sample;
    FrameSettings m_settings;
    bool m_animate = true;
    int m_tessellationUi = 32;
    Clock::time_point m_start = Clock::now(), m_lastFrame = Clock::now();
    uint64_t m_frameNumber = 0;  // frames drawn: the clock of scripted runs
    double m_frameMs = 0.0;
    FrameStats m_stats;
    uint64_t m_frames = 0;
    Diagnostics m_drawDiagnostics;
    bool m_swappedThisFrame = false;
    std::string m_pendingWindowShot;
    bool m_quit = false;
    uint64_t m_editMark = 0;  // reloader attempts when the script last edited a file
    int m_shotCounter = 0;
    std::string m_message;  // last UI notice (screenshot written, ...)
};

bool BrowserApp::start() {
    ContextResult ctx = createGlfwWindowContext("fxrt browser", m_options.width, m_options.height, m_options.visible);
    m_result.diagnostics.append(ctx.diagnostics);
    if (!ctx.context) return false;
    m_context = std::move(ctx.context);
    m_window = static_cast<GlfwWindowContext*>(m_context.get());
    m_context->makeCurrent();
    glfwSwapInterval(0);  // scripted runs and frame times should not wait for vsync

    GraphicsContext* context = m_context.get();
    gl::DeviceResult dev = gl::Device::create([context](const char* name) { return context->getProcAddress(name); });
    m_result.diagnostics.append(dev.diagnostics);
    if (!dev.device) return false;
    m_device = std::move(dev.device);

    IMGUI_CHECKVERSION();
    ImGui::CreateContext();
    ImGui::GetIO().IniFilename = nullptr;  // layout is code, not a file left in the cwd
    ImGui::StyleColorsDark();
    ImGui_ImplGlfw_InitForOpenGL(m_window->window(), true);
    ImGui_ImplOpenGL3_Init("#version 450");
    m_imgui = true;

    std::string dataDir = m_options.dataDir.empty() ? defaultDataDir() : m_options.dataDir;
    std::string clearFx = (std::filesystem::path(dataDir) / "clear.fx").string();
    m_clear = std::make_unique<LiveEffect>(*m_device, clearFx);
    m_renderer = std::make_unique<SampleRenderer>(*m_device);

    std::string samplesDir = m_options.samplesDir.empty() ? defaultSamplesDir() : m_options.samplesDir;
    m_sampleFiles = listSampleFiles(samplesDir);
    for (const std::string& f : m_sampleFiles) {
        SampleResult r = loadSampleFile(f);
        m_sampleNames.push_back(r.sample ? r.sample->name : std::filesystem::path(f).stem().string() + " (broken)");
    }

    std::string target = m_options.target;
    if (target.empty()) target = (std::filesystem::path(samplesDir) / "dual_paraboloid.json").string();
    if (std::filesystem::path(target).extension() == ".json") {
        SampleResult r = loadSampleFile(target);
        m_result.diagnostics.append(r.diagnostics);
        if (!r.sample) return false;
        for (size_t i = 0; i < m_sampleFiles.size(); ++i)
            if (std::filesystem::equivalent(m_sampleFiles[i], target)) m_sampleIndex = int(i);
        if (!openSample(*r.sample)) return false;
    } else {
        std::error_code ec;
        if (!std::filesystem::is_regular_file(target, ec)) {
            m_result.diagnostics.error({target, 0, 0}, "no such sample or effect file");
            return false;
        }
        if (!openSample(sampleForEffect(target))) return false;
    }
    return waitForFirstBuild();
}

bool BrowserApp::waitForFirstBuild() {
    // The first build runs on the reloader's thread; scripted runs must not screenshot
    // before it, and an interactive start is only a few hundred milliseconds later.
    bool ok = m_live->waitForAttempts(1, 120s) && m_clear->waitForAttempts(1, 120s) &&
              (!m_environment || m_environment->waitForAttempts(1, 120s));
    if (!ok) m_result.diagnostics.error({m_live->path(), 0, 0}, "the first build did not finish in 120 s");
    return ok;
}

void BrowserApp::shutdown() {
    m_live.reset();
    m_environment.reset();
    m_clear.reset();
    m_renderer.reset();
    m_frameTarget.reset();
    if (m_imgui) {
        ImGui_ImplOpenGL3_Shutdown();
        ImGui_ImplGlfw_Shutdown();
        ImGui::DestroyContext();
        m_imgui = false;
    }
    m_device.reset();
    m_context.reset();
    m_window = nullptr;
    terminateGlfwAtExit();  // the browser is GLFW's only user in its process
}

bool BrowserApp::openSample(const SampleDefinition& sample) {
    const SampleEffect* which = sample.currentEffect();
    if (!which) {
        m_result.diagnostics.error({sample.path, 0, 0}, "the sample names no effect to draw");
        return false;
    }
    m_live.reset();  // its GL objects go before the new effect's are made
    m_environment.reset();
    m_sample = sample;
    Diagnostics meshProblems;
    m_renderer->setSample(m_sample, meshProblems);
    const bool meshLoaded = !meshProblems.hasErrors();
    m_result.diagnostics.append(meshProblems);
    if (!meshLoaded) return false;
    m_tessellationUi = int(m_renderer->tessellation());
    m_settings = {};
    m_settings.camera = OrbitCamera(sample.camera.target, sample.camera.distance, sample.camera.yaw, sample.camera.pitch);
    m_animate = sample.rotateReflector;
    reopenEffect();
    return true;
}

// MESA_SHADER_CACHE_DISABLE (or the older MESA_GLSL_CACHE_DISABLE) set to true/1/yes.
static bool mesaShaderCacheDisabled() {
    for (const char* name : {"MESA_SHADER_CACHE_DISABLE", "MESA_GLSL_CACHE_DISABLE"}) {
        const char* v = std::getenv(name);
        if (!v) continue;
        const std::string value = v;
        return value == "true" || value == "1" || value == "yes";
    }
    return false;
}

// New programs are linked (and drawn once) on the reloader's shared context, a hidden window.
void BrowserApp::applyWarmup(LiveEffectOptions& options) {
    std::string mode = m_options.reloadWarmup;
    if (mode == "auto") {
        // Mesa gives llvmpipe and softpipe one compiled variant per context (no
        // PIPE_CAP_SHAREABLE_SHADERS): the worker's warm-up draw helps the render context only
        // through Mesa's shader cache, where it leaves the variant the render context then
        // loads instead of compiling. With the cache off it only costs the worker time
        // (reload_bench: pixel+warmup vs pixel+link, cache off and on).
        const std::string renderer = m_context->renderer();
        const bool perContextVariants =
            renderer.find("llvmpipe") != std::string::npos || renderer.find("softpipe") != std::string::npos;
        mode = perContextVariants && mesaShaderCacheDisabled() ? "link" : "draw";
    }
    m_warmupMode = mode;
    if (mode == "off") return;
    options.warmupContext = [this] { return m_context->createSharedContext(); };
    options.warmupDraw = mode == "draw";
}

void BrowserApp::reopenEffect() {
    const SampleEffect* which = m_sample.currentEffect();
    m_live.reset();
    m_settings.technique.clear();
    LiveEffectOptions options;
    options.defines = which->defines;
    options.techniques = m_sample.techniquesDrawnFrom(which->file);
    options.onBuild = [] { glfwPostEmptyEvent(); };
    applyWarmup(options);
    m_live = std::make_unique<LiveEffect>(*m_device, which->file, options);
    for (const ParameterValue& p : m_sample.parameters) m_live->setOverride(p.name, p.numbers);

    // The environment's own effect, unless the mapping's file already is it.
    const bool separate = m_sample.scene == SceneKind::Environment && m_sample.environment &&
                          m_sample.environment->file != which->file;
    if (!separate) {
        m_environment.reset();
    } else if (!m_environment || m_environment->path() != m_sample.environment->file) {
        m_environment.reset();
        LiveEffectOptions env;
        env.defines = m_sample.environment->defines;
        env.techniques = m_sample.techniquesDrawnFrom(m_sample.environment->file);
        env.onBuild = [] { glfwPostEmptyEvent(); };
        applyWarmup(env);
        m_environment = std::make_unique<LiveEffect>(*m_device, m_sample.environment->file, env);
        for (const ParameterValue& p : m_sample.parameters) m_environment->setOverride(p.name, p.numbers);
    }
}

void BrowserApp::openSampleFile(const std::string& path) {
    SampleResult r = loadSampleFile(path);
    if (!r.sample) {
        m_drawDiagnostics = r.diagnostics;
        return;
    }
    openSample(*r.sample);
}

void BrowserApp::handleInput() {
    ImGuiIO& io = ImGui::GetIO();
    if (!io.WantCaptureMouse) {
        if (ImGui::IsMouseDragging(ImGuiMouseButton_Left)) {
            ImVec2 d = io.MouseDelta;
            m_settings.camera.orbit(-d.x * 0.008f, d.y * 0.008f);
        }
        if (io.MouseWheel != 0.0f) m_settings.camera.zoom(io.MouseWheel > 0 ? 0.9f : 1.1f);
    }
    // ImGui 1.86 (Debian 12) indexes keys by the GLFW backend's key codes.
    if (!io.WantCaptureKeyboard) {
        if (ImGui::IsKeyPressed(GLFW_KEY_F12) || ImGui::IsKeyPressed(GLFW_KEY_P)) {
            std::string name = "fxrt-browser-" + std::to_string(++m_shotCounter) + ".png";
            m_pendingWindowShot = name;
        }
        if (ImGui::IsKeyPressed(GLFW_KEY_W)) m_settings.wireframe = !m_settings.wireframe;
        if (ImGui::IsKeyPressed(GLFW_KEY_R)) m_live->reloader().requestReload();
        if (ImGui::IsKeyPressed(GLFW_KEY_ESCAPE)) m_quit = true;
    }
}

void BrowserApp::drawUi() {
    const ImGuiIO& io = ImGui::GetIO();
    ImGui::SetNextWindowPos(ImVec2(8, 8), ImGuiCond_FirstUseEver);
    ImGui::SetNextWindowSize(ImVec2(360, io.DisplaySize.y - 16), ImGuiCond_FirstUseEver);
    ImGui::Begin("fxrt browser");

    // Samples.
    const char* current = m_sampleIndex >= 0 ? m_sampleNames[size_t(m_sampleIndex)].c_str() : m_sample.name.c_str();
    if (ImGui::BeginCombo("Sample", current)) {
        for (size_t i = 0; i < m_sampleFiles.size(); ++i) {
            if (ImGui::Selectable(m_sampleNames[i].c_str(), int(i) == m_sampleIndex)) {
                m_sampleIndex = int(i);
                openSampleFile(m_sampleFiles[i]);
            }
        }
        ImGui::EndCombo();
    }
    if (!m_sample.description.empty()) ImGui::TextWrapped("%s", m_sample.description.c_str());

    gl::Effect* effect = m_live->effect();
    if (m_sample.scene == SceneKind::Environment) {
        ImGui::Text("Mapping");
        for (uint32_t i = 0; i < kMappingCount; ++i) {
            ImGui::SameLine();
            const bool available = m_sample.mappings[i].has_value();
            if (!available) ImGui::BeginDisabled();
            if (ImGui::RadioButton(std::string(toString(EnvironmentMapping(i))).c_str(), m_sample.mapping == EnvironmentMapping(i)) &&
                m_sample.mapping != EnvironmentMapping(i)) {
                m_sample.mapping = EnvironmentMapping(i);
                reopenEffect();
                effect = m_live->effect();
            }
            if (!available) ImGui::EndDisabled();
        }
        ImGui::Checkbox("Wireframe maps (W)", &m_settings.wireframe);
        ImGui::Checkbox("Spin reflector", &m_animate);
        ImGui::SliderFloat("Reflector rotation", &m_settings.reflectorSeconds, 0.0f, 120.0f, "%.1f s");
        ImGui::SliderInt("Tessellation", &m_tessellationUi, 3, 128);
        if (ImGui::IsItemDeactivatedAfterEdit()) m_renderer->setTessellation(uint32_t(m_tessellationUi));
        ImGui::TextDisabled("%u environment triangles", m_renderer->environmentTriangles());
    } else if (effect) {
        const SampleEffect* which = m_sample.currentEffect();
        std::string active = m_settings.technique.empty() ? which->technique : m_settings.technique;
        if (active.empty() && effect->techniqueCount()) active = effect->technique(0).name();
        if (ImGui::BeginCombo("Technique", active.c_str())) {
            for (uint32_t t = 0; t < effect->techniqueCount(); ++t) {
                gl::Technique& tech = effect->technique(t);
                // Not compiled yet: the reload compiles only what is drawn; picking it compiles it.
                std::string label = tech.name() + (!tech.compiled() ? "" : tech.runnable() ? "" : " (not runnable)");
                if (ImGui::Selectable(label.c_str(), tech.name() == active)) m_settings.technique = tech.name();
            }
            ImGui::EndCombo();
        }
        if (m_sample.mesh == MeshKind::Sphere) {
            ImGui::SliderInt("Tessellation", &m_tessellationUi, 3, 128);
            if (ImGui::IsItemDeactivatedAfterEdit()) m_renderer->setTessellation(uint32_t(m_tessellationUi));
        }
    }

    // Timings.
    ImGui::Separator();
    ImGui::Text("Frame %.1f ms (%.0f fps), %u draws", m_frameMs, m_frameMs > 0 ? 1000.0 / m_frameMs : 0.0, m_stats.draws);
    const SwapTiming& swap = m_live->lastSwap();
    if (m_live->swaps() > 1 && swap.frameDrawn) {
        ImGui::Text("Reload %.1f ms save->frame", swap.saveToFrameMilliseconds);
        ImGui::TextDisabled("  detect %.1f  parse %.1f%s  compile %.1f  GL %.1f ms", swap.attempt.detectMilliseconds(),
                            swap.attempt.loadMilliseconds, swap.attempt.preprocessSpliced ? " (spliced)" : "",
                            swap.attempt.compileMilliseconds, swap.glCreateMilliseconds);
        ImGui::TextDisabled("  shaders compiled %u, reused %u; GL programs linked %u, reused %u", swap.attempt.shadersCompiled,
                            swap.attempt.shadersReused, swap.programsLinked, swap.programsReused);
        if (m_live->warmupActive())
            ImGui::TextDisabled("  warm-up (%s) %.1f ms on the reloader's context (%u programs)", m_warmupMode.c_str(),
                                swap.warmupMilliseconds,
                                swap.programsWarmed);
    } else {
        ImGui::TextDisabled("Reload: edit %s to see it", std::filesystem::path(m_live->path()).filename().c_str());
    }
    if (const std::string off = m_live->warmupUnavailable(); !off.empty())
        ImGui::TextDisabled("Reload warm-up off: %s", off.c_str());
    ImGui::TextDisabled("Builds %llu, effects swapped %llu, GL objects %llu",
                        (unsigned long long)m_live->attemptsSeen(), (unsigned long long)m_live->swaps(),
                        (unsigned long long)m_device->liveObjects());
    if (ImGui::Button("Reload (R)")) m_live->reloader().requestReload();
    ImGui::SameLine();
    if (ImGui::Button("Screenshot (F12)")) m_pendingWindowShot = "fxrt-browser-" + std::to_string(++m_shotCounter) + ".png";
    if (!m_message.empty()) ImGui::TextDisabled("%s", m_message.c_str());

    ImGui::Separator();
    if (ImGui::CollapsingHeader("Parameters", ImGuiTreeNodeFlags_DefaultOpen)) drawParameterPanel(*m_live);
    ImGui::End();

    // The maps beside the frame.
    const SampleEffect* which = m_sample.currentEffect();
    if (effect && which && !which->showTargets.empty()) {
        const float side = std::min(260.0f, (io.DisplaySize.y - 40.0f) / float(which->showTargets.size()) - 30.0f);
        ImGui::SetNextWindowPos(ImVec2(io.DisplaySize.x - side - 24, 8), ImGuiCond_Always);
        ImGui::Begin("Maps", nullptr, ImGuiWindowFlags_AlwaysAutoResize | ImGuiWindowFlags_NoMove);
        for (const std::string& name : which->showTargets) {
            uint32_t texture = effect->textureObject(name);
            ImGui::Text("%s", name.c_str());
            if (texture) ImGui::Image(reinterpret_cast<ImTextureID>(uintptr_t(texture)), ImVec2(side, side));
            else ImGui::TextDisabled("(not a texture of this effect)");
        }
        ImGui::End();
    }
    drawDiagnosticsOverlay();
}

void BrowserApp::drawDiagnosticsOverlay() {
    const Diagnostics& build = m_live->diagnostics();
    if (!build.hasErrors() && !m_drawDiagnostics.hasErrors()) return;
    const ImGuiIO& io = ImGui::GetIO();
    ImGui::SetNextWindowPos(ImVec2(380, io.DisplaySize.y - 8), ImGuiCond_Always, ImVec2(0.0f, 1.0f));
    ImGui::SetNextWindowSizeConstraints(ImVec2(200, 0), ImVec2(io.DisplaySize.x - 400, io.DisplaySize.y * 0.4f));
    ImGui::SetNextWindowBgAlpha(0.85f);
    ImGui::Begin("Diagnostics", nullptr, ImGuiWindowFlags_AlwaysAutoResize | ImGuiWindowFlags_NoMove);
    if (m_live->failing()) ImGui::TextColored(ImVec4(1, 0.8f, 0.3f, 1), "Reload failed: still drawing the last good effect");
    for (const Diagnostics* list : std::initializer_list<const Diagnostics*>{&build, &m_drawDiagnostics}) {
        for (const Diagnostic& d : list->items()) {
            ImVec4 colour = d.severity == Severity::Error ? ImVec4(1, 0.45f, 0.45f, 1)
                            : d.severity == Severity::Warning ? ImVec4(1, 0.85f, 0.4f, 1) : ImVec4(0.7f, 0.7f, 0.7f, 1);
            ImGui::TextColored(colour, "%s", formatGcc(d).c_str());
        }
    }
    ImGui::End();
}

// Reloads compile only what the frame draws; a technique picked in the UI is compiled on demand.
void BrowserApp::requireDrawnTechniques() {
    std::vector<std::string> names = m_sample.techniquesDrawnFrom(m_live->path(), m_settings.technique);
    // A mesh sample that names no technique draws the effect's first one.
    if (names.empty() && m_sample.scene == SceneKind::Mesh && m_live->effect() && m_live->effect()->techniqueCount() > 0)
        names.push_back(m_live->effect()->technique(0).name());
    m_live->require(std::move(names));
    if (m_environment) m_environment->require(m_sample.techniquesDrawnFrom(m_environment->path()));
}

void BrowserApp::drawFrame() {
    glfwPollEvents();
    if (m_window->shouldClose()) m_quit = true;
    requireDrawnTechniques();
    m_clear->update();
    if (m_environment) m_environment->update();
    m_swappedThisFrame = m_live->update();

    const uint32_t width = std::max(1u, m_window->width()), height = std::max(1u, m_window->height());
    if (!m_frameTarget || m_frameTarget->width() != width || m_frameTarget->height() != height) {
        m_frameTarget.reset();
        m_frameTarget.emplace(gl::HostTarget::create(*m_device, width, height));
    }

    Clock::time_point now = Clock::now();
    const float dt = std::chrono::duration<float>(now - m_lastFrame).count();
    m_lastFrame = now;
    // Scripted runs (--script, --frames) advance TIME by a fixed 1/60 s a frame, not by wall
    // time, so their screenshots repeat exactly; so does the reflector's spin.
    const bool scripted = !m_options.script.empty() || m_options.frames >= 0;
    m_settings.time = scripted ? float(m_frameNumber) / 60.0f : std::chrono::duration<float>(now - m_start).count();
    ++m_frameNumber;
    if (m_animate && m_sample.scene == SceneKind::Environment)
        m_settings.reflectorSeconds += m_options.script.empty() && m_options.frames < 0 ? dt : 0.0f;

    auto drawStart = Clock::now();
    m_drawDiagnostics = {};
    SampleRenderer::Effects effects;
    effects.clear = m_clear->effect();
    effects.effect = m_live->effect();
    effects.which = m_sample.currentEffect();
    effects.environment = m_environment ? m_environment->effect() : m_live->effect();
    if (m_sample.environment) effects.environmentTechnique = m_sample.environment->technique;
    m_stats = m_renderer->draw(effects, m_settings, *m_frameTarget, m_drawDiagnostics);
    m_device->presentToDefaultFramebuffer(*m_frameTarget, width, height);

    ImGui_ImplOpenGL3_NewFrame();
    ImGui_ImplGlfw_NewFrame();
    ImGui::NewFrame();
    handleInput();
    drawUi();
    ImGui::Render();
    ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
    // ImGui drew with its own GL calls: the runtime's state cache no longer knows the truth.
    m_device->state().invalidate();

    if (!m_pendingWindowShot.empty()) {
        m_message = writeWindowScreenshot(m_pendingWindowShot) ? "wrote " + m_pendingWindowShot
                                                               : "could not write " + m_pendingWindowShot;
        m_pendingWindowShot.clear();
    }
    m_context->swapBuffers();
    m_live->frameDrawn();  // records save->frame once, for the first frame after a swap
    const double ms = std::chrono::duration<double, std::milli>(Clock::now() - drawStart).count();
    m_frameMs = m_frames == 0 ? ms : m_frameMs * 0.9 + ms * 0.1;
    ++m_frames;
}

bool BrowserApp::writeWindowScreenshot(const std::string& path) {
    const uint32_t w = m_window->width(), h = m_window->height();
    Image image(w, h);
    image.bytes() = gl::readFramebufferRgba8(*m_device, 0, w, h);
    // The window's framebuffer holds the picture bottom row first (it was presented flipped).
    image.flipVertically();
    for (size_t i = 3; i < image.bytes().size(); i += 4) image.bytes()[i] = 255;
    return writePngFile(image, path, m_result.diagnostics);
}

bool BrowserApp::writeSceneScreenshot(const std::string& path) {
    if (!m_frameTarget) return false;
    Image image(m_frameTarget->width(), m_frameTarget->height());
    image.bytes() = m_frameTarget->readRgba8();
    return writePngFile(image, path, m_result.diagnostics);
}

void BrowserApp::writeStatus(const std::string& path) {
    using nlohmann::json;
    json status;
    status["sample"] = m_sample.path;
    status["effect"] = m_live->path();
    status["frames"] = m_frames;
    status["attempts"] = m_live->attemptsSeen();
    status["swaps"] = m_live->swaps();
    status["failing"] = m_live->failing();
    status["hasEffect"] = m_live->effect() != nullptr;
    json techniques = json::array();
    if (gl::Effect* effect = m_live->effect())
        for (uint32_t t = 0; t < effect->techniqueCount(); ++t)
            techniques.push_back({{"name", effect->technique(t).name()},
                                  {"compiled", effect->technique(t).compiled()},
                                  {"runnable", effect->technique(t).runnable()}});
    status["techniques"] = techniques;
    json diags = json::array();
    for (const Diagnostics* list : std::initializer_list<const Diagnostics*>{&m_live->diagnostics(), &m_drawDiagnostics}) {
        for (const Diagnostic& d : list->items()) {
            diags.push_back({{"severity", std::string(toString(d.severity))},
                             {"file", d.location.file},
                             {"line", d.location.line},
                             {"column", d.location.column},
                             {"message", d.message}});
        }
    }
    status["diagnostics"] = diags;
    json objects;
    objects["total"] = m_device->liveObjects();
    for (uint32_t k = 0; k < gl::kObjectKindCount; ++k)
        objects[std::string(gl::toString(gl::ObjectKind(k)))] = m_device->liveObjects(gl::ObjectKind(k));
    status["glObjects"] = objects;
    const SwapTiming& swap = m_live->lastSwap();
    status["lastSwap"] = {{"saveToFrameMs", swap.saveToFrameMilliseconds},
                          {"detectMs", swap.attempt.detectMilliseconds()},
                          {"loadMs", swap.attempt.loadMilliseconds},
                          {"preprocessSpliced", swap.attempt.preprocessSpliced},
                          {"compileMs", swap.attempt.compileMilliseconds},
                          {"shadersCompiled", swap.attempt.shadersCompiled},
                          {"shadersReused", swap.attempt.shadersReused},
                          {"programsLinked", swap.programsLinked},
                          {"programsReused", swap.programsReused},
                          {"glCreateMs", swap.glCreateMilliseconds},
                          {"warmupMs", swap.warmupMilliseconds},
                          {"programsWarmed", swap.programsWarmed},
                          {"frameDrawn", swap.frameDrawn}};
    status["warmup"] = {{"mode", m_warmupMode},
                        {"active", m_live->warmupActive()},
                        {"unavailable", m_live->warmupUnavailable()}};
    status["frameMs"] = m_frameMs;
    std::ofstream out(path, std::ios::trunc);
    out << status.dump(2) << "\n";
    if (!out) m_result.diagnostics.error({path, 0, 0}, "cannot write the status file");
}

bool BrowserApp::runScriptCommand(const ScriptCommand& c) {
    Diagnostics& d = m_result.diagnostics;
    switch (c.op) {
        case ScriptOp::Frames:
            for (int i = 0; i < int(c.numbers[0]) && !m_quit; ++i) drawFrame();
            return true;
        case ScriptOp::Screenshot: return writeSceneScreenshot(c.args[0]);
        case ScriptOp::WindowScreenshot: return writeWindowScreenshot(c.args[0]);
        case ScriptOp::Copy:
        case ScriptOp::Write:
            m_editMark = m_live->reloader().attempts();
            return saveBytes(c.args[0], c.args[1], c.op == ScriptOp::Copy, d, c.location);
        case ScriptOp::Remove: {
            m_editMark = m_live->reloader().attempts();
            std::error_code ec;
            if (!std::filesystem::remove(c.args[0], ec)) d.error(c.location, "cannot remove '" + c.args[0] + "'");
            return !ec;
        }
        case ScriptOp::WaitReload: {
            // Keep drawing while the reloader works, as the interactive loop does, so the
            // swap happens in a frame and save->frame latency is what a user would see.
            const auto timeout = std::chrono::milliseconds(int(c.numbers.empty() ? 10000 : c.numbers[0]));
            const auto deadline = Clock::now() + timeout;
            while (m_live->reloader().attempts() <= m_editMark && Clock::now() < deadline && !m_quit) {
                drawFrame();
                std::this_thread::sleep_for(1ms);
            }
            if (m_live->reloader().attempts() <= m_editMark) {
                d.error(c.location, "no rebuild within " + std::to_string(timeout.count()) + " ms of the edit");
                return false;
            }
            // A save can arrive as two batches (a slow writer); let a second one land too.
            const auto settle = Clock::now() + 150ms;
            do {
                drawFrame();
                std::this_thread::sleep_for(1ms);
            } while (Clock::now() < settle && !m_quit);
            m_editMark = m_live->reloader().attempts();
            return true;
        }
        case ScriptOp::Reload: {
            m_editMark = m_live->reloader().attempts();
            m_live->reloader().requestReload();
            return true;
        }
        case ScriptOp::Status: writeStatus(c.args[0]); return true;
        case ScriptOp::Set: m_live->setOverride(c.args[0], c.numbers); return true;
        case ScriptOp::Reset: m_live->clearOverride(c.args[0]); return true;
        case ScriptOp::Technique: {
            // Switch, and (as a person would see) keep drawing until a technique that was not
            // compiled yet has been: its rebuild was requested by requireDrawnTechniques().
            m_settings.technique = c.args[0];
            const auto deadline = Clock::now() + 60s;
            auto ready = [&] {
                gl::Technique* t = m_live->effect() ? m_live->effect()->findTechnique(c.args[0]) : nullptr;
                return t && t->compiled();
            };
            const uint64_t attemptsBefore = m_live->reloader().attempts();
            do {
                drawFrame();
                std::this_thread::sleep_for(1ms);
            } while (!ready() && !(m_live->failing() && m_live->reloader().attempts() > attemptsBefore) &&
                     Clock::now() < deadline && !m_quit);
            m_editMark = m_live->reloader().attempts();
            return true;
        }
        case ScriptOp::Mapping:
            for (uint32_t i = 0; i < kMappingCount; ++i) {
                if (c.args[0] != toString(EnvironmentMapping(i))) continue;
                if (!m_sample.mappings[i]) break;
                m_sample.mapping = EnvironmentMapping(i);
                reopenEffect();
                return m_live->waitForAttempts(1, 120s);
            }
            d.error(c.location, "this sample has no '" + c.args[0] + "' mapping");
            return false;
        case ScriptOp::Wireframe: m_settings.wireframe = c.args[0] == "on"; return true;
        case ScriptOp::Tessellation: m_renderer->setTessellation(uint32_t(c.numbers[0])); return true;
        case ScriptOp::Camera:
            m_settings.camera = OrbitCamera(m_settings.camera.target(), c.numbers[2], glm::radians(c.numbers[0]),
                                            glm::radians(c.numbers[1]));
            return true;
        case ScriptOp::Quit: m_quit = true; return true;
    }
    return false;
}

BrowserRun BrowserApp::run() {
    if (!start()) {
        m_result.exitCode = 2;
        return m_result;
    }
    if (!m_options.script.empty()) {
        ScriptResult script = loadScriptFile(m_options.script);
        m_result.diagnostics.append(script.diagnostics);
        if (script.diagnostics.hasErrors()) {
            m_result.exitCode = 1;
            return m_result;
        }
        for (const ScriptCommand& c : script.commands) {
            if (m_quit) break;
            if (!runScriptCommand(c)) {
                m_result.exitCode = 1;
                break;
            }
        }
    } else if (m_options.frames >= 0) {
        for (int i = 0; i < m_options.frames && !m_quit; ++i) drawFrame();
    } else {
        while (!m_quit) drawFrame();
    }
    if (!m_options.screenshot.empty() && !writeWindowScreenshot(m_options.screenshot)) m_result.exitCode = 1;
    if (!m_options.sceneScreenshot.empty() && !writeSceneScreenshot(m_options.sceneScreenshot)) m_result.exitCode = 1;
    return m_result;
}

}  // namespace

std::string defaultSamplesDir() {
    if (const char* env = std::getenv("FXRT_SAMPLES_DIR")) return env;
    std::string exe = executableDir();
    return firstExisting({
#ifdef FXRT_SAMPLES_SOURCE_DIR
        FXRT_SAMPLES_SOURCE_DIR,
#endif
        exe + "/../share/fxrt/samples"});
}

std::string defaultDataDir() {
    std::string exe = executableDir();
    return firstExisting({
#ifdef FXRT_BROWSER_SOURCE_DIR
        FXRT_BROWSER_SOURCE_DIR,
#endif
        exe + "/../share/fxrt/browser"});
}

BrowserRun runBrowser(const BrowserOptions& options) {
    BrowserApp app(options);
    return app.run();
}

}  // namespace fxrt::samples
