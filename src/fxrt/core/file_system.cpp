#include "fxrt/core/file_system.h"

#include <filesystem>
#include <fstream>
#include <sstream>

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

std::optional<std::string> MemoryFileSystem::readFile(const std::string& path) {
    auto it = m_files.find(path);
    if (it == m_files.end()) return std::nullopt;
    return it->second;
}

}  // namespace fxrt
