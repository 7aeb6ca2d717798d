// fxrt samples: one effect file kept live on the GPU — a Reloader (reload/) rebuilding it
// off the render thread, and the gl::Effect currently drawn.
//
// update(), called once per frame on the render thread, looks at the newest build. A
// successful one is turned into a gl::Effect; it replaces the current effect only when it
// linked (every technique the compiler found runnable is runnable on GL), otherwise the
// last good effect keeps drawing and the link errors are shown. Parameter values the user
// (or the sample file) set are carried over to each new effect; everything else takes the
// new file's defaults, so editing a default in the file shows up. The old effect's GL
// objects are freed on the swap (Device::liveObjects() proves it). Diagnostics of the
// latest attempt are kept for the overlay; a successful reload clears them.
//
// With LiveEffectOptions::warmupContext the reloader's thread also links the build's new
// programs (and, in draw mode, draws once with them) on a context sharing the render
// context's objects (gl/program_warmup.h); a pass that does not link there fails the build.
// update() adopts those programs into the render Device before gl::Effect::create, which
// then links nothing; the render context's current program keys go back to the worker, so
// an unchanged pass is not linked there again.
#pragma once

#include <atomic>

#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "fxrt/context/graphics_context.h"
#include "fxrt/gl/device.h"
#include "fxrt/gl/effect.h"
#include "fxrt/parse/preprocess_memo.h"
#include "fxrt/reload/effect_builder.h"
#include "fxrt/reload/reloader.h"

namespace fxrt::samples {

struct LiveEffectOptions {
    std::vector<std::string> defines;
    // The techniques to compile (CompileOptions::techniques); empty = all. Drawing a few
    // techniques of a large effect, a reload compiles and links only those; require()
    // changes the set.
    std::vector<std::string> techniques;
    // Keep compiled shaders across reloads (ShaderMemoryCache) and share unchanged passes'
    // linked programs with the previous effect; false = every reload starts cold.
    bool reuseShaders = true;
    bool sharePrograms = true;
    // Splice an edit of plain shader lines into the last preprocessing instead of running
    // Boost.Wave over every file again (PreprocessMemo); false = a full run each reload.
    bool incrementalPreprocess = true;
    std::string compileCacheDir;  // "" = no compile cache (reload timings then are honest)
    WatchTiming timing;
    std::function<void()> onBuild;  // called on the reloader's thread after each build (wake the UI)
    // Reload warm-up (gl/program_warmup.h): a context sharing the render context's objects,
    // for the reloader's thread; called once, here, on the constructing thread (the render
    // thread: GLFW makes windows there), e.g. [&] { return context.createSharedContext(); }.
    // Each build then links its new programs and draws once with them on that context; the
    // render thread adopts the linked programs and links nothing. Empty: no warm-up. When
    // the context or its Device cannot be made, every attempt carries a warning saying why
    // and reloads link on the render thread as without it. Needs sharePrograms.
    std::function<ContextResult()> warmupContext;
    glm::uvec2 warmupViewport{640, 480};  // viewport-ratio render targets' size in the warm-up frame
    bool warmupDraw = true;               // false: link on the worker, no warm-up draw (gl::WarmupOptions::draw)
};

// The timings of the newest swap, from the file event to the first frame drawn with it.
struct SwapTiming {
    ReloadAttempt attempt;            // what the reloader measured (detect, load, compile)
    double glCreateMilliseconds = 0;  // gl::Effect::create: GL compile + link + resources
    double warmupMilliseconds = 0;    // on the reloader's thread: link + warm-up draw (0: no warm-up)
    uint32_t programsWarmed = 0;      // linked and drawn there; adopted by the render context
    uint32_t programsLinked = 0, programsReused = 0;  // reused: the previous effect's, same GLSL
    double saveToFrameMilliseconds = 0;  // file event -> first frame finished (frameDrawn)
    bool frameDrawn = false;
};

class LiveEffect {
public:
    LiveEffect(gl::Device& device, std::string path, LiveEffectOptions options = {});
    ~LiveEffect();
    LiveEffect(const LiveEffect&) = delete;
    LiveEffect& operator=(const LiveEffect&) = delete;

    const std::string& path() const { return m_path; }

    // Render thread, once a frame. True when a new gl::Effect was swapped in.
    bool update();
    // Blocks (up to timeout) until the reloader finished `count` attempts; then update().
    bool waitForAttempts(uint64_t count, std::chrono::milliseconds timeout);

    gl::Effect* effect() { return m_effect.get(); }
    uint64_t swaps() const { return m_swaps; }            // effects swapped in so far
    uint64_t attemptsSeen() const { return m_attemptsSeen; }
    bool failing() const;                                  // latest attempt did not give a new effect
    // What the overlay shows: the latest attempt's build diagnostics plus link problems.
    const Diagnostics& diagnostics() const { return m_diagnostics; }
    Reloader& reloader() { return *m_reloader; }
    // Reload warm-up: requested (LiveEffectOptions::warmupContext) and not known to have failed.
    bool warmupActive() const;
    // Why the warm-up is off ("" while active or not requested).
    std::string warmupUnavailable() const;

    // Call after the first frame drawn with a newly swapped effect has finished.
    void frameDrawn();
    const SwapTiming& lastSwap() const { return m_lastSwap; }

    // The techniques the frame draws now ("" entries ignored; empty = all). A technique
    // not in the current effect (or not compiled in it) triggers a rebuild that includes it;
    // until it lands, that technique is not drawable. Cheap when nothing changed.
    void require(std::vector<std::string> techniques);
    std::vector<std::string> requiredTechniques() const;

    // Values set by the user or the sample (numbers in HLSL order); survive reloads.
    void setOverride(const std::string& name, std::vector<float> numbers);
    void clearOverride(const std::string& name);  // back to the file's default
    bool hasOverride(const std::string& name) const { return m_overrides.count(name) != 0; }
    const std::map<std::string, std::vector<float>>& overrides() const { return m_overrides; }

private:
    bool applyOverride(gl::Effect& effect, const std::string& name, const std::vector<float>& numbers, Diagnostics* out);
    void resetToDefault(gl::Effect& effect, const std::string& name);

    // Read by the build on the reloader's thread, written by require() on the render thread.
    struct TechniqueSelection {
        mutable std::mutex mutex;
        std::vector<std::string> techniques;
    };

    // The reloader thread's GL: the shared context and its Device (made on first build, torn
    // down when the thread ends) and the program keys the render context has (not re-linked).
    struct Warmup;
    std::shared_ptr<Warmup> m_warmup;  // null: no warm-up requested

    gl::Device& m_device;
    std::string m_path;
    std::shared_ptr<TechniqueSelection> m_selection;
    // Shaders an edit did not touch come back from here instead of glslang.
    std::shared_ptr<ShaderMemoryCache> m_shaderCache;  // null when !reuseShaders
    // The last preprocessing, for the next edit to be spliced into; used on the reloader's thread only.
    std::shared_ptr<PreprocessMemo> m_preprocessMemo;  // null when !incrementalPreprocess
    // One value for both sides of a reload: the reloader's load + compile and create() here.
    BuildOptions m_buildOptions;
    std::shared_ptr<std::atomic<bool>> m_cancel = std::make_shared<std::atomic<bool>>(false);
    std::unique_ptr<Reloader> m_reloader;
    std::unique_ptr<gl::Effect> m_effect;
    uint64_t m_attemptsSeen = 0;
    uint64_t m_generationSeen = 0;
    uint64_t m_swaps = 0;
    bool m_lastAttemptSwapped = false;
    Diagnostics m_diagnostics;
    SwapTiming m_lastSwap;
    std::map<std::string, std::vector<float>> m_overrides;
};

}  // namespace fxrt::samples
