// fxrt core: how the library reads user files.
//
// Front ends never call fopen directly: they ask a FileSystem, so tests can serve files
// from memory, the hot-reload watcher can learn every file an effect read, and the
// sandbox (include/asset folders only, see parse/load_options.h) lives in one place.
#pragma once

#include <cstdint>
#include <map>
#include <optional>
#include <string>

namespace fxrt {

class FileSystem {
public:
    virtual ~FileSystem() = default;
    // The whole file, or nullopt when it cannot be read.
    virtual std::optional<std::string> readFile(const std::string& path) = 0;
    virtual bool exists(const std::string& path) = 0;
    // The size in bytes of a regular file, without reading it (nullopt: not a regular file,
    // or not known). Checked against a limit before readFile so a huge or sparse file is
    // never read whole. The default reads the file.
    virtual std::optional<uint64_t> fileSize(const std::string& path);
    // The existing file whose path equals `path` when ASCII letter case is ignored, for
    // Windows-authored effects (`#include "shader/Math.fxh"` for `Shader/math.fxh`); nullopt
    // when there is none. The default finds none.
    virtual std::optional<std::string> findIgnoringCase(const std::string& path);
};

// The real disk.
class DiskFileSystem final : public FileSystem {
public:
    std::optional<std::string> readFile(const std::string& path) override;
    bool exists(const std::string& path) override;
    std::optional<std::string> findIgnoringCase(const std::string& path) override;
    std::optional<uint64_t> fileSize(const std::string& path) override;
};

// Files held in memory, keyed by path (for tests and for editors' unsaved buffers).
class MemoryFileSystem final : public FileSystem {
public:
    void set(std::string path, std::string contents) { m_files[std::move(path)] = std::move(contents); }
    std::optional<std::string> readFile(const std::string& path) override;
    bool exists(const std::string& path) override { return m_files.count(path) != 0; }
    std::optional<std::string> findIgnoringCase(const std::string& path) override;

private:
    std::map<std::string, std::string> m_files;
};

}  // namespace fxrt
