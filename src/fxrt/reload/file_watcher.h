// fxrt reload: watches a set of files for changes (Linux inotify), with debounce.
//
// The watcher watches the *directories* of the files, never the files themselves, so it
// sees every way an editor saves: write in place, truncate then write, write a temporary
// file and rename it over the original, delete then create. A batch of events settles
// before it is reported: quickly (`settle`) after an event that ends a save (a writer
// closed the file, or a file was renamed onto it), slowly (`debounce`) after one that can
// be the middle of a save (a bare modify, create or delete), so one save is one batch.
//
// A FileWatcher is used from one thread (the reloader's worker); only wake() may be
// called from any thread. Errors (no inotify, a directory that cannot be watched)
// surface as Diagnostics; a directory that disappears is re-watched when it comes back.
#pragma once

#include <chrono>
#include <cstdint>
#include <map>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "fxrt/core/diagnostic.h"

namespace fxrt {

struct WatchTiming {
    // After a save-ending event little can follow (an editor's chmod at most, and a second
    // batch only reloads from the caches), so the settle is short: it is reload latency.
    std::chrono::milliseconds settle{1};      // quiet time after a save-ending event
    std::chrono::milliseconds debounce{60};   // quiet time after any other event
    std::chrono::milliseconds maxBatch{1000}; // report anyway when events never stop
};

// What a wait() saw: the watched files that changed, and when the first event arrived
// (the reloader measures save-to-frame latency from it).
struct ChangeBatch {
    std::vector<std::string> files;  // sorted, absolute, lexically normal
    std::chrono::steady_clock::time_point firstEvent;
    std::chrono::steady_clock::time_point lastEvent;
    bool overflowed = false;  // the kernel dropped events: treat every file as changed
};

class FileWatcher {
public:
    explicit FileWatcher(WatchTiming timing = {});
    ~FileWatcher();
    FileWatcher(const FileWatcher&) = delete;
    FileWatcher& operator=(const FileWatcher&) = delete;

    // False when inotify could not be set up (diagnostics() says why); wait() then
    // only sleeps.
    bool valid() const { return m_inotify >= 0; }
    const Diagnostics& diagnostics() const { return m_diagnostics; }

    // Replaces the watched set. Directories no longer needed are unwatched, new ones
    // watched; a directory that does not exist (yet) is retried on every wait().
    // Returns warnings for directories that could not be watched.
    Diagnostics setFiles(const std::vector<std::string>& paths);

    std::vector<std::string> files() const;        // the watched set, normalised
    std::vector<std::string> directories() const;  // directories with a live inotify watch
    size_t pendingDirectoryCount() const;          // directories waiting to (re)appear

    // Blocks until a watched file changed and the change settled, or `timeout` passed
    // without any event (nullopt), or wake() was called (nullopt unless a batch settled).
    std::optional<ChangeBatch> wait(std::chrono::milliseconds timeout);

    // Makes a blocked wait() return early. Thread-safe.
    void wake();

    // Absolute, lexically normal form of a path, as files() reports it.
    static std::string normalize(const std::string& path);

private:
    struct Directory {
        int descriptor = -1;      // -1: not watched (missing or failed)
        std::set<std::string> names;  // watched file names inside it
    };

    enum class Drain { Nothing, Events, Woken };
    // Reads every pending inotify event; adds changed files to `batch`.
    Drain drain(ChangeBatch& batch, std::chrono::steady_clock::time_point& deadline);
    void recordChange(ChangeBatch& batch, std::chrono::steady_clock::time_point& deadline,
                      const std::string& path, bool saveEnded);
    void retryPendingDirectories(ChangeBatch& batch, std::chrono::steady_clock::time_point& deadline);
    bool watchDirectory(const std::string& dir, Directory& entry, Diagnostics* diagnostics);

    WatchTiming m_timing;
    int m_inotify = -1;
    int m_wakeFd = -1;
    std::map<std::string, Directory> m_dirs;      // by absolute directory path
    std::map<int, std::string> m_byDescriptor;
    Diagnostics m_diagnostics;
};

}  // namespace fxrt
