// `fxrt bench`: the dual paraboloid measurements. The renderer and its timing live in the
// showcase (tools/showcase, the fxrt-showcase program installed beside fxrt); this command
// runs it rather than keeping a second copy of that code.
#include <fmt/format.h>

#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>

#include "commands.h"

namespace fxrt::cli {

int runBench(const ParsedArgs& args) {
    namespace fs = std::filesystem;
    if (!args.positionals.empty()) return usageError("bench", "takes no positional arguments");
    const auto out = args.value("out");
    if (!out || out->empty()) return usageError("bench", "no output folder given (--out DIR)");
    std::error_code ec;
    const fs::path self = fs::read_symlink("/proc/self/exe", ec);
    const fs::path showcase = self.parent_path() / "fxrt-showcase";
    if (ec || !fs::exists(showcase)) {
        std::fprintf(stderr, "fxrt bench: error: %s not found (the showcase is not part of this build/install)\n",
                     showcase.c_str());
        return kExitError;
    }
    std::vector<std::string> argv = {showcase.string(), "--out", *out};
    for (const char* name : {"size", "frames", "paraboloid", "cube"})
        if (auto v = args.value(name)) {
            argv.push_back(std::string("--") + name);
            argv.push_back(*v);
        }
    if (args.has("egl")) argv.push_back("--egl");
    std::vector<char*> raw;
    for (auto& a : argv) raw.push_back(a.data());
    raw.push_back(nullptr);
    std::fflush(stdout);
    execv(showcase.c_str(), raw.data());
    std::fprintf(stderr, "fxrt bench: error: cannot run %s: %s\n", showcase.c_str(), std::strerror(errno));
    return kExitError;
}

}  // namespace fxrt::cli
