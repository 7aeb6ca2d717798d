// fxrt reload: rebuilds an effect when any file it depends on changes.
//
// A Reloader owns one worker thread. It builds the effect once at start(), then watches
// every file the last build read or looked for (FileWatcher) and rebuilds after each
// settled change. The build (load + compile, see reload/effect_builder.h, or any
// BuildFunction a test injects) runs on the worker, never on the render thread.
//
// What it publishes: the newest *successful* CompiledEffect (a failed build never
// replaces it: the last good effect is kept) and the diagnostics of the latest attempt.
// The render thread polls generation() each frame and, when it moved, takes snapshot()
// and swaps its GL effect. Every attempt is counted and can be observed through
// ReloadOptions::onAttempt, so no failure goes unreported. Nothing throws; a build
// function that throws is reported as a failed attempt.
#pragma once

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <functional>
#include <memory>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "fxrt/compile/compiled_effect.h"
#include "fxrt/core/diagnostic.h"
#include "fxrt/reload/file_watcher.h"
#include "fxrt/reload/recording_file_system.h"

namespace fxrt {

// What one build produced.
struct BuildOutput {
    std::shared_ptr<const CompiledEffect> effect;  // null: the build failed
    Diagnostics diagnostics;
    std::vector<FileDependency> dependencies;      // what it read or looked for
    double loadMilliseconds = 0.0;                 // parse (0 when the builder cannot tell)
    double compileMilliseconds = 0.0;              // glslang + SPIRV-Cross
    uint32_t shadersCompiled = 0;                  // went through glslang
    uint32_t shadersReused = 0;                    // from a shader cache (memory or disk)
    bool preprocessSpliced = false;                // the edit was spliced into the last preprocessing
    // What else the build made ready for the render thread, published with the effect (the
    // GL warm-up's linked programs: samples/browser/live_effect.h); opaque here.
    std::shared_ptr<void> prepared;
    double warmupMilliseconds = 0.0;               // GL link + warm-up draw on a shared context (0: none)
    uint32_t programsWarmed = 0;                   // programs linked and drawn there
};

using BuildFunction = std::function<BuildOutput(const std::string& effectPath)>;

using ReloadClock = std::chrono::steady_clock;

// One build attempt, as reported to ReloadOptions::onAttempt and in ReloadSnapshot.
struct ReloadAttempt {
    uint64_t number = 0;          // 1 = the initial build
    bool succeeded = false;
    uint64_t generation = 0;      // the generation published after this attempt
    Diagnostics diagnostics;
    std::vector<std::string> changedFiles;  // what triggered it (empty: initial or forced)
    bool forced = false;                    // initial build, requestReload(), or a race re-check
    ReloadClock::time_point firstEvent;     // first file event of the batch (= buildStart if forced)
    ReloadClock::time_point buildStart;
    ReloadClock::time_point buildEnd;
    double loadMilliseconds = 0.0;
    double compileMilliseconds = 0.0;
    uint32_t shadersCompiled = 0;
    uint32_t shadersReused = 0;
    bool preprocessSpliced = false;  // BuildOutput::preprocessSpliced
    double warmupMilliseconds = 0.0;  // BuildOutput::warmupMilliseconds
    uint32_t programsWarmed = 0;

    double detectMilliseconds() const;  // first event -> build start (debounce included)
    double buildMilliseconds() const;   // build start -> build end
};

struct ReloadSnapshot {
    std::shared_ptr<const CompiledEffect> effect;  // newest successful build, null until one
    std::shared_ptr<void> prepared;                // that build's BuildOutput::prepared
    uint64_t generation = 0;                       // number of successful builds
    uint64_t attempts = 0;
    uint64_t failures = 0;
    ReloadAttempt last;                            // the latest attempt (diagnostics, timing)
    std::vector<std::string> watchedFiles;
};

struct ReloadOptions {
    WatchTiming timing;
    // Called on the worker thread after each attempt is published (e.g. to wake a GLFW
    // event loop with glfwPostEmptyEvent, or to log). Must not call back into stop().
    std::function<void(const ReloadAttempt&)> onAttempt;
    // Called on the worker thread just before it ends (stop()): what a build set up on that
    // thread (a GL context made current there) is torn down here.
    std::function<void()> onWorkerExit;
};

class Reloader {
public:
    Reloader(std::string effectPath, BuildFunction build, ReloadOptions options = {});
    ~Reloader();  // stops the worker
    Reloader(const Reloader&) = delete;
    Reloader& operator=(const Reloader&) = delete;

    void start();  // builds once, then watches; no-op when running
    void stop();   // joins the worker; the last snapshot stays readable

    const std::string& effectPath() const { return m_path; }
    // Cheap per-frame checks (atomics).
    uint64_t generation() const { return m_generation.load(); }
    uint64_t attempts() const { return m_attempts.load(); }
    ReloadSnapshot snapshot() const;

    // Blocks until at least `count` attempts finished or `timeout` passed; true if reached.
    bool waitForAttempts(uint64_t count, std::chrono::milliseconds timeout) const;
    // Rebuilds now even though no file changed (the browser's "reload" button).
    void requestReload();

    // Diagnostics from the watcher (inotify unavailable, a folder that cannot be watched).
    Diagnostics watcherDiagnostics() const;

private:
    void run();
    void attempt(std::vector<std::string> changed, bool forced, ReloadClock::time_point firstEvent);
    // Points the watcher at what the build used; returns true when a file that was not
    // watched during the build changed since it was read (the edit raced the build).
    bool updateWatchSet(const std::vector<FileDependency>& dependencies);

    std::string m_path;
    BuildFunction m_build;
    ReloadOptions m_options;
    std::unique_ptr<FileWatcher> m_watcher;  // touched only by the worker once started

    mutable std::mutex m_mutex;
    mutable std::condition_variable m_attemptDone;
    ReloadSnapshot m_snapshot;
    Diagnostics m_watcherDiagnostics;
    std::atomic<uint64_t> m_generation{0};
    std::atomic<uint64_t> m_attempts{0};
    std::atomic<bool> m_stop{false};
    std::atomic<bool> m_forceRequested{false};
    std::thread m_worker;
};

}  // namespace fxrt
