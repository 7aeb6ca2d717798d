#include "fxrt/core/file_system.h"

#include "fxrt/core/diagnostic.h"

#include <filesystem>
#include <fstream>
#include <sstream>
#include <vector>
#include <algorithm>

namespace fxrt {

std::optional<std::string> DiskFileSystem::readFile(const std::string& path) {
    std::error_code ec;
    if (!std::filesystem::is_regular_file(path, ec)) return std::nullopt;
    std::ifstream in(path, std::ios::binary);
    if (!in) return std::nullopt;
    std::ostringstream out;
    out << in.rdbuf();
    if (in.bad()) return std::nullopt;
    return std::move(out).str();
}

bool DiskFileSystem::exists(const std::string& path) {
    std::error_code ec;
    return std::filesystem::exists(path, ec);
}

std::optional<std::string> FileSystem::findIgnoringCase(const std::string&) { return std::nullopt; }

std::optional<uint64_t> FileSystem::fileSize(const std::string& path) {
    auto text = readFile(path);
    if (!text) return std::nullopt;
    return text->size();
}

std::optional<uint64_t> DiskFileSystem::fileSize(const std::string& path) {
    std::error_code ec;
    if (!std::filesystem::is_regular_file(path, ec)) return std::nullopt;
    const auto size = std::filesystem::file_size(path, ec);
    if (ec) return std::nullopt;
    return uint64_t(size);
}

std::optional<std::string> DiskFileSystem::findIgnoringCase(const std::string& path) {
    namespace fs = std::filesystem;
    std::error_code ec;
    fs::path wanted = fs::path(path).lexically_normal();
    fs::path found = wanted.root_path();
    for (const auto& part : wanted.relative_path()) {
        const fs::path exact = found / part;
        if (part == "." || part == ".." || fs::exists(exact, ec)) {
            found = exact;
            continue;
        }
        // Directory entries in name order, so the choice between two spellings is stable.
        std::vector<fs::path> matches;
        for (fs::directory_iterator it(found.empty() ? fs::path(".") : found, ec), end; !ec && it != end;
             it.increment(ec))
            if (equalsIgnoreCase(it->path().filename().string(), part.string())) matches.push_back(it->path().filename());
        if (matches.empty()) return std::nullopt;
        std::sort(matches.begin(), matches.end());
        found /= matches.front();
    }
    if (!fs::is_regular_file(found, ec)) return std::nullopt;
    return found.generic_string();
}

std::optional<std::string> MemoryFileSystem::findIgnoringCase(const std::string& path) {
    for (const auto& [name, text] : m_files)
        if (equalsIgnoreCase(name, path)) return name;
    return std::nullopt;
}

std::optional<std::string> MemoryFileSystem::readFile(const std::string& path) {
    auto it = m_files.find(path);
    if (it == m_files.end()) return std::nullopt;
    return it->second;
}

}  // namespace fxrt
