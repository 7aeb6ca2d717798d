#include "fxrt/reload/reloader.h"

#include <algorithm>
#include <exception>
#include <set>

namespace fxrt {

namespace {

double millisecondsBetween(ReloadClock::time_point a, ReloadClock::time_point b) {
    return std::chrono::duration<double, std::milli>(b - a).count();
}

// How long one watcher wait lasts before the worker looks at its stop flag again
// (stop() also wakes it, so this only bounds a lost wake-up).
constexpr std::chrono::milliseconds kWaitSlice{250};

}  // namespace

double ReloadAttempt::detectMilliseconds() const { return millisecondsBetween(firstEvent, buildStart); }
double ReloadAttempt::buildMilliseconds() const { return millisecondsBetween(buildStart, buildEnd); }

Reloader::Reloader(std::string effectPath, BuildFunction build, ReloadOptions options)
    : m_path(std::move(effectPath)), m_build(std::move(build)), m_options(std::move(options)),
      m_watcher(std::make_unique<FileWatcher>(m_options.timing)) {
    m_watcherDiagnostics.append(m_watcher->diagnostics());
}

Reloader::~Reloader() { stop(); }

void Reloader::start() {
    if (m_worker.joinable()) return;
    m_stop = false;
    m_worker = std::thread([this] { run(); });
}

void Reloader::stop() {
    if (!m_worker.joinable()) return;
    m_stop = true;
    m_watcher->wake();
    m_worker.join();
}

ReloadSnapshot Reloader::snapshot() const {
    std::lock_guard lock(m_mutex);
    return m_snapshot;
}

Diagnostics Reloader::watcherDiagnostics() const {
    std::lock_guard lock(m_mutex);
    return m_watcherDiagnostics;
}

bool Reloader::waitForAttempts(uint64_t count, std::chrono::milliseconds timeout) const {
    std::unique_lock lock(m_mutex);
    return m_attemptDone.wait_for(lock, timeout, [&] { return m_attempts.load() >= count; });
}

void Reloader::requestReload() {
    m_forceRequested = true;
    m_watcher->wake();
}

void Reloader::run() {
    attempt({}, true, ReloadClock::now());
    while (!m_stop) {
        std::optional<ChangeBatch> batch = m_watcher->wait(kWaitSlice);
        if (m_stop) break;
        if (m_forceRequested.exchange(false)) {
            attempt(batch ? batch->files : std::vector<std::string>{}, true,
                    batch ? batch->firstEvent : ReloadClock::now());
        } else if (batch) {
            attempt(batch->files, false, batch->firstEvent);
        }
    }
    if (m_options.onWorkerExit) m_options.onWorkerExit();
}

void Reloader::attempt(std::vector<std::string> changed, bool forced, ReloadClock::time_point firstEvent) {
    ReloadAttempt report;
    report.changedFiles = std::move(changed);
    report.forced = forced;
    report.firstEvent = firstEvent;
    report.buildStart = ReloadClock::now();

    BuildOutput output;
    try {
        output = m_build(m_path);
    } catch (const std::exception& e) {
        output = {};
        output.diagnostics.error({m_path, 0, 0}, std::string("effect build threw: ") + e.what());
    } catch (...) {
        output = {};
        output.diagnostics.error({m_path, 0, 0}, "effect build threw an unknown exception");
    }
    report.buildEnd = ReloadClock::now();
    report.loadMilliseconds = output.loadMilliseconds;
    report.compileMilliseconds = output.compileMilliseconds;
    report.shadersCompiled = output.shadersCompiled;
    report.shadersReused = output.shadersReused;
    report.preprocessSpliced = output.preprocessSpliced;
    report.warmupMilliseconds = output.warmupMilliseconds;
    report.programsWarmed = output.programsWarmed;
    // A build that returns no effect must say why; one that says nothing gets a message
    // here so the overlay never shows a silent failure.
    report.succeeded = output.effect != nullptr && !output.diagnostics.hasErrors();
    if (!report.succeeded && !output.diagnostics.hasErrors())
        output.diagnostics.error({m_path, 0, 0}, "effect build failed without a diagnostic");
    report.diagnostics = std::move(output.diagnostics);

    bool raced = updateWatchSet(output.dependencies);
    std::vector<std::string> watched = m_watcher->files();

    {
        std::lock_guard lock(m_mutex);
        m_snapshot.attempts += 1;
        report.number = m_snapshot.attempts;
        if (report.succeeded) {
            m_snapshot.effect = std::move(output.effect);
            m_snapshot.prepared = std::move(output.prepared);
            m_snapshot.generation += 1;
        } else {
            m_snapshot.failures += 1;
        }
        report.generation = m_snapshot.generation;
        m_snapshot.last = report;
        m_snapshot.watchedFiles = std::move(watched);
        m_generation = m_snapshot.generation;
        m_attempts = m_snapshot.attempts;
    }
    m_attemptDone.notify_all();
    if (m_options.onAttempt) m_options.onAttempt(report);
    if (raced) {
        m_forceRequested = true;
        m_watcher->wake();
    }
}

bool Reloader::updateWatchSet(const std::vector<FileDependency>& dependencies) {
    std::vector<std::string> before = m_watcher->files();
    std::set<std::string> previously(before.begin(), before.end());

    std::vector<std::string> paths{m_path};
    for (const FileDependency& dep : dependencies) paths.push_back(dep.path);
    Diagnostics warnings = m_watcher->setFiles(paths);
    if (!warnings.empty()) {
        std::lock_guard lock(m_mutex);
        m_watcherDiagnostics.append(warnings);
    }

    // Files that were not watched while the build read them: an edit between the read
    // and the new watch would be lost, so compare with what is on disk now that the
    // watch is in place.
    DiskFileSystem disk;
    for (const FileDependency& dep : dependencies) {
        if (previously.count(FileWatcher::normalize(dep.path))) continue;
        if (dep.contentHash) {
            std::optional<std::string> now = disk.readFile(dep.path);
            if (!now || hashContent(*now) != *dep.contentHash) return true;
        } else if (disk.exists(dep.path) != dep.existed) {
            return true;
        }
    }
    return false;
}

}  // namespace fxrt
