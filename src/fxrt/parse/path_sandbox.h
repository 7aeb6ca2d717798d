// fxrt parse: where an effect may read files from.
//
// Effects are untrusted: an #include or a texture path must stay inside the effect's own
// folder or one of the configured folders, unless LoadOptions::allowPathsOutside is set.
// Checks are lexical (after normalising `.` and `..`), so they need no disk access and work
// the same on a MemoryFileSystem. Refusals are returned as text for the caller's diagnostic.
#pragma once

#include <string>
#include <vector>

namespace fxrt {

class PathSandbox {
public:
    // `effectPath` is the effect file; `folders` are the extra allowed folders.
    PathSandbox(const std::string& effectPath, const std::vector<std::string>& folders, bool allowOutside);

    // True when `path` (as it would be opened) lies inside an allowed folder. Callers refuse
    // a path the user wrote as absolute themselves (isAbsolute) before resolving it.
    bool allows(const std::string& path) const;

    // "dir/name" normalised lexically; `name` itself when it is absolute.
    static std::string join(const std::string& dir, const std::string& name);
    // The folder part of a path ("" for a bare file name).
    static std::string folderOf(const std::string& path);
    static bool isAbsolute(const std::string& path);

private:
    std::vector<std::string> m_roots;  // absolute, normalised
    bool m_allowOutside;
};

}  // namespace fxrt
