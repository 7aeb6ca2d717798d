// fxrt: the command line front of the library (check, reflect, compile, convert, ...).
//
// Dispatches to one subcommand; see commands.h for the exit-code contract. No exception
// escapes: the library does not throw across its API, and anything else (out of memory)
// is reported as an internal error with exit code 3 instead of an abort.
#include <fmt/format.h>

#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <exception>
#include <string>
#include <vector>

#include "commands.h"
#include "fxrt/compile/compiler.h"

#ifndef FXRT_VERSION
#define FXRT_VERSION "unknown"
#endif

using namespace fxrt;
using namespace fxrt::cli;

namespace {

void printMainHelp(std::FILE* out) {
    std::fprintf(out,
                 "fxrt %s - Direct3D-style effect files (.fx, JSON) on OpenGL 4.5\n\n"
                 "usage: fxrt COMMAND [options]\n"
                 "       fxrt COMMAND --help\n"
                 "       fxrt --version\n\ncommands:\n",
                 FXRT_VERSION);
    for (const auto& c : allCommands()) std::fprintf(out, "  %-10s %s\n", c.name.c_str(), c.summary.c_str());
    std::fprintf(out,
                 "\nexit codes: 0 success, 1 the input has errors, 2 bad command line, 3 internal error\n"
                 "diagnostics go to stderr as 'path:line:col: error|warning: message'\n");
}

void printCommandHelp(const Command& c) {
    std::printf("usage: %s\n\n%s\noptions:\n%s  -h, --help  show this help\n", c.usage.c_str(), c.details.c_str(),
                formatOptions(c.options).c_str());
}

// Effects are untrusted and glslang has crashed on valid HLSL before: the command runs in
// a forked child, so a crash in any library ends in a positioned diagnostic and exit 3
// instead of a signal (fork costs well under a millisecond; FXRT_IN_PROCESS=1 skips it,
// e.g. under a debugger). The child writes straight to our stdout and stderr.
int runIsolated(const Command& command, const ParsedArgs& parsed) {
    std::fflush(nullptr);
    const pid_t child = fork();
    if (child < 0) return command.run(parsed);  // no process to spare: run here
    if (child == 0) {
        int code = kExitInternal;
        // The CLI tests prove the parent's side with a real signal.
        if (std::getenv("FXRT_TEST_CRASH_CHILD")) std::raise(SIGSEGV);
        try {
            code = command.run(parsed);
        } catch (const std::exception& e) {
            std::fprintf(stderr, "fxrt: internal error: %s\n", e.what());
        } catch (...) {
            std::fprintf(stderr, "fxrt: internal error\n");
        }
        std::fflush(nullptr);
        std::_Exit(code);
    }
    int status = 0;
    while (waitpid(child, &status, 0) < 0 && errno == EINTR) {
    }
    if (WIFEXITED(status)) return WEXITSTATUS(status);
    const int signal = WIFSIGNALED(status) ? WTERMSIG(status) : 0;
    // Name the input: the effect (or manifest) the command was given.
    std::string input = parsed.positionals.empty() ? std::string("<command line>") : parsed.positionals.front();
    std::fprintf(stderr,
                 "%s:1:1: error: 'fxrt %s' crashed (signal %d, %s) while processing this input; this is a bug "
                 "in fxrt or a library it uses (glslang, SPIRV-Cross, Mesa): please report it with the file\n",
                 input.c_str(), command.name.c_str(), signal, strsignal(signal));
    return kExitInternal;
}

int run(const std::vector<std::string>& args) {
    if (args.empty()) {
        printMainHelp(stderr);
        return kExitUsage;
    }
    const std::string& first = args[0];
    if (first == "--help" || first == "-h" || first == "help") {
        if (first == "help" && args.size() > 1) {
            for (const auto& c : allCommands())
                if (c.name == args[1]) {
                    printCommandHelp(c);
                    return kExitOk;
                }
        }
        printMainHelp(stdout);
        return kExitOk;
    }
    if (first == "--version") {
        std::printf("fxrt %s\n%s\n%s\n", FXRT_VERSION, compilerVersionString().c_str(),
                    compilerProcessDescription().c_str());
        return kExitOk;
    }
    const Command* command = nullptr;
    for (const auto& c : allCommands())
        if (c.name == first) command = &c;
    if (!command) {
        std::vector<std::string_view> names;
        for (const auto& c : allCommands()) names.push_back(c.name);
        const std::string best = closestMatch(first, names);
        std::fprintf(stderr, "fxrt: error: unknown command '%s'%s\n(see 'fxrt --help')\n", first.c_str(),
                     best.empty() ? "" : fmt::format(" (did you mean '{}'?)", best).c_str());
        return kExitUsage;
    }
    std::vector<OptionSpec> specs = command->options;
    specs.push_back({"help", 'h', false, "", "show this help"});
    ParsedArgs parsed = parseArguments(std::vector<std::string>(args.begin() + 1, args.end()), specs);
    if (parsed.has("help")) {
        printCommandHelp(*command);
        return kExitOk;
    }
    if (!parsed.error.empty()) return usageError(command->name, parsed.error);
    if (command->name == "bench" || std::getenv("FXRT_IN_PROCESS")) return command->run(parsed);
    return runIsolated(*command, parsed);
}

}  // namespace

int main(int argc, char** argv) {
    try {
        return run(std::vector<std::string>(argv + 1, argv + argc));
    } catch (const std::exception& e) {
        std::fprintf(stderr, "fxrt: internal error: %s\n", e.what());
    } catch (...) {
        std::fprintf(stderr, "fxrt: internal error\n");
    }
    return kExitInternal;
}
