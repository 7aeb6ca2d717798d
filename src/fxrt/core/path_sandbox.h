// fxrt core: where an effect may read files from.
//
// Effects are untrusted: an #include, a JSON code file or a texture path must end inside the
// sandbox root or one of the configured folders, unless allowOutside is set. The root fits
// how shader projects are laid out (`#include "../Common.fxh"` from a sub-folder): by
// default the current directory when the effect lies inside it (a user checking files of
// the project they are in), else the effect's own folder. Paths are compared after
// resolving symlinks (weakly_canonical), so a link inside the root that points outside is
// refused; paths that do not exist on disk (a MemoryFileSystem) are compared lexically.
// Refusals are returned as text for the caller's diagnostic.
#pragma once

#include <string>
#include <vector>

namespace fxrt {

class PathSandbox {
public:
    // `effectPath` is the effect file; `root` the sandbox root ("" = defaultRoot(effectPath));
    // `folders` are the extra allowed folders (-I, asset folders).
    PathSandbox(const std::string& effectPath, const std::string& root, const std::vector<std::string>& folders,
                bool allowOutside);

    // True when `path` (as it would be opened) lies inside an allowed folder. Callers refuse
    // a path the user wrote as absolute themselves (isAbsolute) before resolving it.
    bool allows(const std::string& path) const;
    // The root in force (absolute, normalised), for diagnostics.
    const std::string& root() const { return m_roots.front(); }

    // The current directory when `effectPath` lies inside it (and it is not `/`), else the
    // effect's folder.
    static std::string defaultRoot(const std::string& effectPath);
    // "dir/name" normalised lexically; `name` itself when it is absolute.
    static std::string join(const std::string& dir, const std::string& name);
    // The folder part of a path ("" for a bare file name).
    static std::string folderOf(const std::string& path);
    static bool isAbsolute(const std::string& path);
    // Absolute, normalised, symlinks resolved where the path exists.
    static std::string resolved(const std::string& path);
    static bool isInside(const std::string& resolvedPath, const std::string& resolvedFolder);

private:
    std::vector<std::string> m_roots;  // resolved; [0] the root
    bool m_allowOutside;
};

}  // namespace fxrt
