#include "fxrt/parse/path_sandbox.h"

#include <filesystem>

namespace fxrt {
namespace fs = std::filesystem;

static std::string absoluteNormal(const std::string& path) {
    std::error_code ec;
    fs::path p = fs::absolute(fs::path(path.empty() ? "." : path), ec);
    if (ec) p = fs::path(path);
    return p.lexically_normal().generic_string();
}

PathSandbox::PathSandbox(const std::string& effectPath, const std::vector<std::string>& folders, bool allowOutside)
    : m_allowOutside(allowOutside) {
    m_roots.push_back(absoluteNormal(folderOf(effectPath)));
    for (const auto& f : folders) m_roots.push_back(absoluteNormal(f));
}

bool PathSandbox::allows(const std::string& path) const {
    if (m_allowOutside) return true;
    std::string p = absoluteNormal(path);
    for (auto root : m_roots) {
        if (!root.empty() && root.back() == '/') root.pop_back();
        if (p.size() > root.size() && p.compare(0, root.size(), root) == 0 && p[root.size()] == '/') return true;
    }
    return false;
}

std::string PathSandbox::join(const std::string& dir, const std::string& name) {
    if (isAbsolute(name) || dir.empty()) return fs::path(name).lexically_normal().generic_string();
    return (fs::path(dir) / fs::path(name)).lexically_normal().generic_string();
}

std::string PathSandbox::folderOf(const std::string& path) {
    return fs::path(path).parent_path().generic_string();
}

bool PathSandbox::isAbsolute(const std::string& path) {
    return !path.empty() && (path[0] == '/' || path[0] == '\\' || (path.size() > 1 && path[1] == ':'));
}

}  // namespace fxrt
