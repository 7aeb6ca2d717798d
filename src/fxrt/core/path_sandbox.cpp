#include "fxrt/core/path_sandbox.h"

#include <filesystem>

namespace fxrt {
namespace fs = std::filesystem;

std::string PathSandbox::resolved(const std::string& path) {
    std::error_code ec;
    fs::path p = fs::absolute(fs::path(path.empty() ? "." : path), ec);
    if (ec) p = fs::path(path);
    fs::path canonical = fs::weakly_canonical(p, ec);
    if (!ec) p = canonical;
    std::string s = p.lexically_normal().generic_string();
    if (s.size() > 1 && s.back() == '/') s.pop_back();
    return s;
}

bool PathSandbox::isInside(const std::string& p, const std::string& folder) {
    if (folder == "/") return p.size() > 1 && p[0] == '/';
    return p.size() > folder.size() && p.compare(0, folder.size(), folder) == 0 && p[folder.size()] == '/';
}

std::string PathSandbox::defaultRoot(const std::string& effectPath) {
    std::error_code ec;
    const std::string effect = resolved(effectPath);
    const std::string folder = resolved(folderOf(effectPath));
    const fs::path cwd = fs::current_path(ec);
    if (!ec) {
        const std::string here = resolved(cwd.string());
        if (here != "/" && isInside(effect, here)) return here;
    }
    return folder;
}

PathSandbox::PathSandbox(const std::string& effectPath, const std::string& root,
                         const std::vector<std::string>& folders, bool allowOutside)
    : m_allowOutside(allowOutside) {
    m_roots.push_back(root.empty() ? defaultRoot(effectPath) : resolved(root));
    // The effect's own folder is always allowed, also when a root was given elsewhere.
    m_roots.push_back(resolved(folderOf(effectPath)));
    for (const auto& f : folders) m_roots.push_back(resolved(f));
}

bool PathSandbox::allows(const std::string& path) const {
    if (m_allowOutside) return true;
    const std::string p = resolved(path);
    for (const auto& root : m_roots)
        if (isInside(p, root)) return true;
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
