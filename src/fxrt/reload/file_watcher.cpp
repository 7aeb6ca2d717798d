#include "fxrt/reload/file_watcher.h"

#include <poll.h>
#include <sys/eventfd.h>
#include <sys/inotify.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <filesystem>

namespace fxrt {

namespace {

using Clock = std::chrono::steady_clock;

// Directory events that can change what a file name refers to. IN_MOVE_SELF and
// IN_DELETE_SELF tell us the directory itself went away.
constexpr uint32_t kDirMask = IN_CLOSE_WRITE | IN_MODIFY | IN_MOVED_TO | IN_MOVED_FROM | IN_CREATE |
                              IN_DELETE | IN_ATTRIB | IN_DELETE_SELF | IN_MOVE_SELF | IN_ONLYDIR;

// How often directories that do not exist are looked for again.
constexpr std::chrono::milliseconds kRetryInterval{200};

std::string errnoText() { return std::strerror(errno); }

}  // namespace

FileWatcher::FileWatcher(WatchTiming timing) : m_timing(timing) {
    m_inotify = inotify_init1(IN_NONBLOCK | IN_CLOEXEC);
    if (m_inotify < 0) {
        m_diagnostics.error({}, "cannot watch files: inotify_init1 failed: " + errnoText());
        return;
    }
    m_wakeFd = eventfd(0, EFD_NONBLOCK | EFD_CLOEXEC);
    if (m_wakeFd < 0) m_diagnostics.warning({}, "eventfd failed (" + errnoText() + "): wake() will be late");
}

FileWatcher::~FileWatcher() {
    if (m_inotify >= 0) close(m_inotify);
    if (m_wakeFd >= 0) close(m_wakeFd);
}

std::string FileWatcher::normalize(const std::string& path) {
    std::error_code ec;
    std::filesystem::path absolute = std::filesystem::absolute(path, ec);
    if (ec) absolute = path;
    return absolute.lexically_normal().string();
}

bool FileWatcher::watchDirectory(const std::string& dir, Directory& entry, Diagnostics* diagnostics) {
    if (m_inotify < 0) return false;
    int wd = inotify_add_watch(m_inotify, dir.c_str(), kDirMask);
    if (wd < 0) {
        // A missing directory is normal (an include folder not created yet): it is
        // retried. Anything else (permissions, watch limit) is worth a warning.
        if (errno != ENOENT && errno != ENOTDIR && diagnostics)
            diagnostics->warning({dir, 0, 0}, "cannot watch directory: " + errnoText());
        entry.descriptor = -1;
        return false;
    }
    entry.descriptor = wd;
    m_byDescriptor[wd] = dir;
    return true;
}

Diagnostics FileWatcher::setFiles(const std::vector<std::string>& paths) {
    Diagnostics diagnostics;
    std::map<std::string, std::set<std::string>> wanted;
    for (const std::string& p : paths) {
        std::filesystem::path normal(normalize(p));
        if (!normal.has_filename()) continue;
        wanted[normal.parent_path().string()].insert(normal.filename().string());
    }

    for (auto it = m_dirs.begin(); it != m_dirs.end();) {
        if (wanted.count(it->first)) {
            ++it;
            continue;
        }
        if (it->second.descriptor >= 0) {
            // The kernel queues an IN_IGNORED for this descriptor; drain() skips it
            // because the descriptor is no longer in m_byDescriptor.
            inotify_rm_watch(m_inotify, it->second.descriptor);
            m_byDescriptor.erase(it->second.descriptor);
        }
        it = m_dirs.erase(it);
    }

    for (auto& [dir, names] : wanted) {
        auto [it, inserted] = m_dirs.try_emplace(dir);
        it->second.names = std::move(names);
        if (inserted || it->second.descriptor < 0) watchDirectory(dir, it->second, &diagnostics);
    }
    return diagnostics;
}

std::vector<std::string> FileWatcher::files() const {
    std::vector<std::string> out;
    for (const auto& [dir, entry] : m_dirs)
        for (const std::string& name : entry.names) out.push_back((std::filesystem::path(dir) / name).string());
    std::sort(out.begin(), out.end());
    return out;
}

std::vector<std::string> FileWatcher::directories() const {
    std::vector<std::string> out;
    for (const auto& [dir, entry] : m_dirs)
        if (entry.descriptor >= 0) out.push_back(dir);
    return out;
}

size_t FileWatcher::pendingDirectoryCount() const {
    return static_cast<size_t>(std::count_if(m_dirs.begin(), m_dirs.end(),
                                             [](const auto& d) { return d.second.descriptor < 0; }));
}

void FileWatcher::wake() {
    if (m_wakeFd < 0) return;
    uint64_t one = 1;
    [[maybe_unused]] ssize_t n = write(m_wakeFd, &one, sizeof one);
}

void FileWatcher::recordChange(ChangeBatch& batch, Clock::time_point& deadline, const std::string& path,
                               bool saveEnded) {
    Clock::time_point now = Clock::now();
    if (batch.files.empty() && !batch.overflowed) batch.firstEvent = now;
    batch.lastEvent = now;
    if (std::find(batch.files.begin(), batch.files.end(), path) == batch.files.end()) batch.files.push_back(path);
    // The latest event decides: a close after a delete means the new file is complete, a
    // modify after a close means someone is writing again.
    deadline = now + (saveEnded ? m_timing.settle : m_timing.debounce);
}

FileWatcher::Drain FileWatcher::drain(ChangeBatch& batch, Clock::time_point& deadline) {
    alignas(inotify_event) char buffer[16384];
    Drain result = Drain::Nothing;
    for (;;) {
        ssize_t n = read(m_inotify, buffer, sizeof buffer);
        if (n <= 0) break;  // EAGAIN: drained
        for (char* p = buffer; p < buffer + n;) {
            const auto* ev = reinterpret_cast<const inotify_event*>(p);
            p += sizeof(inotify_event) + ev->len;
            if (ev->mask & IN_Q_OVERFLOW) {
                // Events were lost: every watched file may have changed.
                bool first = batch.files.empty() && !batch.overflowed;
                for (const std::string& f : files()) recordChange(batch, deadline, f, false);
                if (first) batch.firstEvent = Clock::now();
                batch.overflowed = true;
                result = Drain::Events;
                continue;
            }
            auto dirIt = m_byDescriptor.find(ev->wd);
            if (dirIt == m_byDescriptor.end()) continue;  // a watch we already dropped
            const std::string dirPath = dirIt->second;
            Directory& dir = m_dirs[dirPath];

            if (ev->mask & (IN_IGNORED | IN_DELETE_SELF | IN_MOVE_SELF)) {
                // The directory went away (deleted, renamed, unmounted). A moved directory
                // keeps its watch on the old inode, so drop it explicitly and look for the
                // path again later.
                if (!(ev->mask & IN_IGNORED)) inotify_rm_watch(m_inotify, ev->wd);
                m_byDescriptor.erase(ev->wd);
                dir.descriptor = -1;
                for (const std::string& name : dir.names)
                    recordChange(batch, deadline, (std::filesystem::path(dirPath) / name).string(), false);
                result = Drain::Events;
                continue;
            }
            if (ev->len == 0) continue;
            std::string name(ev->name);
            if (!dir.names.count(name)) continue;  // another file in the same folder
            bool saveEnded = (ev->mask & (IN_CLOSE_WRITE | IN_MOVED_TO)) != 0;
            recordChange(batch, deadline, (std::filesystem::path(dirPath) / name).string(), saveEnded);
            result = Drain::Events;
        }
    }
    return result;
}

void FileWatcher::retryPendingDirectories(ChangeBatch& batch, Clock::time_point& deadline) {
    for (auto& [dir, entry] : m_dirs) {
        if (entry.descriptor >= 0) continue;
        if (!watchDirectory(dir, entry, nullptr)) continue;
        // The directory (re)appeared: whatever it holds now is new to whoever reads it.
        for (const std::string& name : entry.names) {
            std::string path = (std::filesystem::path(dir) / name).string();
            std::error_code ec;
            if (std::filesystem::exists(path, ec)) recordChange(batch, deadline, path, false);
        }
    }
}

std::optional<ChangeBatch> FileWatcher::wait(std::chrono::milliseconds timeout) {
    const Clock::time_point start = Clock::now();
    ChangeBatch batch;
    Clock::time_point deadline = Clock::time_point::max();
    Clock::time_point nextRetry = start;

    for (;;) {
        Clock::time_point now = Clock::now();
        if (pendingDirectoryCount() > 0 && now >= nextRetry) {
            retryPendingDirectories(batch, deadline);
            nextRetry = now + kRetryInterval;
        }
        bool haveBatch = !batch.files.empty() || batch.overflowed;
        Clock::time_point until;
        if (haveBatch) {
            if (now >= deadline || now - batch.firstEvent >= m_timing.maxBatch) break;
            until = std::min(deadline, batch.firstEvent + m_timing.maxBatch);
        } else {
            if (now - start >= timeout) return std::nullopt;
            until = start + timeout;
        }
        if (pendingDirectoryCount() > 0) until = std::min(until, nextRetry);
        auto waitMs = std::chrono::duration_cast<std::chrono::milliseconds>(until - now).count() + 1;

        pollfd fds[2] = {{m_inotify, POLLIN, 0}, {m_wakeFd, POLLIN, 0}};
        int nfds = m_wakeFd >= 0 ? 2 : 1;
        if (m_inotify < 0) {
            fds[0].fd = -1;  // poll ignores negative descriptors: just sleep
        }
        int ready = poll(fds, nfds, static_cast<int>(std::max<long long>(0, waitMs)));
        if (ready < 0 && errno != EINTR) return std::nullopt;
        if (ready <= 0) continue;
        if (nfds == 2 && (fds[1].revents & POLLIN)) {
            uint64_t count = 0;
            [[maybe_unused]] ssize_t n = read(m_wakeFd, &count, sizeof count);
            // Woken (stop, or a forced reload that rereads everything anyway): hand over
            // what was seen so far without waiting for it to settle.
            if (m_inotify >= 0) drain(batch, deadline);
            if (batch.files.empty() && !batch.overflowed) return std::nullopt;
            break;
        }
        if (fds[0].revents & POLLIN) drain(batch, deadline);
    }
    std::sort(batch.files.begin(), batch.files.end());
    return batch;
}

}  // namespace fxrt
