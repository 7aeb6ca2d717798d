// fxrt reload: a FileSystem that remembers every path a load asked for.
//
// The reloader loads through it so the watch set is exactly what the last load
// depended on: files it read (with a hash of what it read, to catch an edit that raced
// the load) and files it looked for and did not find (an include that does not exist yet
// must be watched so that creating it triggers a reload). Forwards to another FileSystem.
#pragma once

#include <cstdint>
#include <map>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include "fxrt/core/file_system.h"

namespace fxrt {

// One file a build depended on. `contentHash` is the hash of the bytes it read, or empty
// when it looked for the file and found none (or when the reader could not tell).
struct FileDependency {
    std::string path;
    std::optional<uint64_t> contentHash;
    bool existed = false;
    friend bool operator==(const FileDependency&, const FileDependency&) = default;
};

// 64-bit FNV-1a: cheap, stable, enough to tell "the file changed since it was read".
uint64_t hashContent(std::string_view bytes);

class RecordingFileSystem final : public FileSystem {
public:
    explicit RecordingFileSystem(FileSystem& inner) : m_inner(inner) {}

    std::optional<std::string> readFile(const std::string& path) override;
    bool exists(const std::string& path) override;
    // The spelling found is recorded when it is read.
    std::optional<std::string> findIgnoringCase(const std::string& path) override { return m_inner.findIgnoringCase(path); }
    std::optional<uint64_t> fileSize(const std::string& path) override { return m_inner.fileSize(path); }

    // Every path asked about, in first-asked order (paths as the loader spelled them).
    std::vector<FileDependency> dependencies() const;

private:
    FileSystem& m_inner;
    mutable std::mutex m_mutex;
    std::vector<FileDependency> m_order;
    std::map<std::string, size_t> m_index;
    void record(const std::string& path, const std::optional<std::string>& contents, bool probedOnly, bool found);
};

}  // namespace fxrt
