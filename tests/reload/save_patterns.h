// Test helpers for tests/reload: a temporary folder and the ways editors save a file.
#pragma once

#include <fcntl.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <thread>

namespace fxrt::test {

class TempDir {
public:
    TempDir() {
        std::string pattern = (std::filesystem::temp_directory_path() / "fxrt-reload-XXXXXX").string();
        m_path = mkdtemp(pattern.data()) ? pattern : std::string();
    }
    ~TempDir() {
        std::error_code ec;
        if (!m_path.empty()) std::filesystem::remove_all(m_path, ec);
    }
    TempDir(const TempDir&) = delete;
    TempDir& operator=(const TempDir&) = delete;
    const std::string& path() const { return m_path; }
    std::string file(const std::string& name) const { return (std::filesystem::path(m_path) / name).string(); }

private:
    std::string m_path;
};

// The save patterns of common editors.
enum class SavePattern { InPlace, TruncateThenWrite, TempThenRename, DeleteThenCreate };

inline const char* toString(SavePattern p) {
    switch (p) {
        case SavePattern::InPlace: return "InPlace";
        case SavePattern::TruncateThenWrite: return "TruncateThenWrite";
        case SavePattern::TempThenRename: return "TempThenRename";
        case SavePattern::DeleteThenCreate: return "DeleteThenCreate";
    }
    return "?";
}

inline bool writeRaw(const std::string& path, const std::string& contents, int flags) {
    int fd = ::open(path.c_str(), flags, 0644);
    if (fd < 0) return false;
    bool ok = ::write(fd, contents.data(), contents.size()) == static_cast<ssize_t>(contents.size());
    return ::close(fd) == 0 && ok;
}

inline bool writeFile(const std::string& path, const std::string& contents) {
    return writeRaw(path, contents, O_WRONLY | O_CREAT | O_TRUNC);
}

// `gap`: how long the editor pauses in the middle of a save (shorter than the watcher's
// debounce, as a real editor's is).
inline bool save(SavePattern pattern, const std::string& path, const std::string& contents,
                 std::chrono::milliseconds gap = std::chrono::milliseconds(3)) {
    switch (pattern) {
        case SavePattern::InPlace:
            return writeFile(path, contents);
        case SavePattern::TruncateThenWrite: {
            // Truncate, pause (a slow writer), then write the new contents, one descriptor.
            int fd = ::open(path.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
            if (fd < 0) return false;
            std::this_thread::sleep_for(gap);
            size_t half = contents.size() / 2;
            bool ok = ::write(fd, contents.data(), half) == static_cast<ssize_t>(half);
            std::this_thread::sleep_for(gap);
            ok = ok && ::write(fd, contents.data() + half, contents.size() - half) ==
                           static_cast<ssize_t>(contents.size() - half);
            return ::close(fd) == 0 && ok;
        }
        case SavePattern::TempThenRename: {
            std::string temp = path + ".tmp~";
            if (!writeFile(temp, contents)) return false;
            return ::rename(temp.c_str(), path.c_str()) == 0;
        }
        case SavePattern::DeleteThenCreate: {
            ::unlink(path.c_str());
            std::this_thread::sleep_for(gap);
            return writeFile(path, contents);
        }
    }
    return false;
}

inline std::string readAll(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

// The soaks' effect: line 5 holds the colour; a broken version puts an undeclared name on
// line 8; `include` adds an #include of inc.fxh on line 1.
inline std::string soakEffectText(int colour, bool broken, bool include) {
    return std::string(include ? "#include \"inc.fxh\"\n" : "// no include\n") +
           "float4x4 WorldViewProjection : WORLDVIEWPROJECTION;\n"
           "float4 VS(float3 p : POSITION) : POSITION { return mul(float4(p, 1), WorldViewProjection); }\n"
           "// the colour the soak checks\n"
           "float4 Colour = {" + std::to_string(colour) + ", 0, 0, 1};\n"
           "float4 PS() : COLOR0\n"
           "{\n" +
           (broken ? "    return Colour * notDeclared;\n" : "    return Colour;\n") +
           "}\n"
           "technique T { pass P { VertexShader = compile vs_3_0 VS(); PixelShader = compile ps_3_0 PS(); } }\n";
}

}  // namespace fxrt::test
