// A stand-in build function for the reloader tests: a tiny line language, so tests can
// make valid, invalid, truncated and garbage "effects" and know what each should give.
//
//   colour <word>        the effect's tag (stored in CompiledEffect::desc.hlsl.text)
//   #include "<file>"    reads <file> next to the effect; it must hold a line "ok"
//   error                an error at this line, column 1
//   end                  must be the last line (a truncated file fails)
// Any byte outside printable ASCII/newline is an error at its line and column.
#pragma once

#include <filesystem>
#include <mutex>
#include <sstream>
#include <string>
#include <vector>

#include "fxrt/reload/reloader.h"

namespace fxrt::test {

class FakeBuilder {
public:
    struct Attempt {
        std::string signature;  // what it read: contents of the effect and its includes
        bool succeeded = false;
    };

    BuildOutput build(const std::string& path) {
        DiskFileSystem disk;
        RecordingFileSystem recorder(disk);
        BuildOutput out;
        std::string signature;
        std::string tag = parse(path, recorder, out.diagnostics, signature);
        out.dependencies = recorder.dependencies();
        if (!out.diagnostics.hasErrors()) {
            auto effect = std::make_shared<CompiledEffect>();
            effect->desc.path = path;
            effect->desc.hlsl.text = tag;
            out.effect = effect;
        }
        std::lock_guard lock(m_mutex);
        m_attempts.push_back({signature, out.effect != nullptr});
        return out;
    }

    BuildFunction function() {
        return [this](const std::string& path) { return build(path); };
    }

    // The signature a build of the files as they are on disk now would have.
    static std::string signatureNow(const std::string& path) {
        DiskFileSystem disk;
        RecordingFileSystem recorder(disk);
        Diagnostics ignored;
        std::string signature;
        parse(path, recorder, ignored, signature);
        return signature;
    }

    std::vector<Attempt> attempts() const {
        std::lock_guard lock(m_mutex);
        return m_attempts;
    }
    size_t count() const {
        std::lock_guard lock(m_mutex);
        return m_attempts.size();
    }

private:
    static std::string parse(const std::string& path, FileSystem& fs, Diagnostics& diagnostics, std::string& signature) {
        std::optional<std::string> text = fs.readFile(path);
        if (!text) {
            signature = "<missing>";
            diagnostics.error({path, 0, 0}, "cannot read the effect file");
            return {};
        }
        signature = *text;
        std::string tag;
        std::istringstream lines(*text);
        std::string line, last;
        uint32_t number = 0;
        while (std::getline(lines, line)) {
            ++number;
            for (size_t i = 0; i < line.size(); ++i) {
                unsigned char c = static_cast<unsigned char>(line[i]);
                if (c < 0x20 || c > 0x7e) {
                    diagnostics.error({path, number, static_cast<uint32_t>(i + 1)}, "invalid character");
                    return {};
                }
            }
            if (line.rfind("colour ", 0) == 0) tag = line.substr(7);
            if (line == "error") diagnostics.error({path, number, 1}, "error requested by the test");
            if (line.rfind("#include \"", 0) == 0 && line.size() > 11) {
                std::string name = line.substr(10, line.size() - 11);
                std::string file = (std::filesystem::path(path).parent_path() / name).string();
                std::optional<std::string> inc = fs.readFile(file);
                signature += "|" + name + "=" + (inc ? *inc : "<missing>");
                if (!inc)
                    diagnostics.error({path, number, 10}, "cannot open include file \"" + name + "\"");
                else if (inc->find("ok") == std::string::npos)
                    diagnostics.error({file, 1, 1}, "include is not ok");
            }
            if (!line.empty()) last = line;
        }
        if (last != "end") diagnostics.error({path, number, 1}, "unexpected end of file");
        return tag;
    }

    mutable std::mutex m_mutex;
    std::vector<Attempt> m_attempts;
};

// Polls until `done()` or `timeout`.
template <typename F>
bool eventually(F done, std::chrono::milliseconds timeout = std::chrono::milliseconds(3000)) {
    auto until = std::chrono::steady_clock::now() + timeout;
    while (std::chrono::steady_clock::now() < until) {
        if (done()) return true;
        std::this_thread::sleep_for(std::chrono::milliseconds(1));
    }
    return done();
}

}  // namespace fxrt::test
