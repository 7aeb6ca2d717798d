// Runs the fxrt CLI as a child process and captures what it printed, for the CLI tests.
#pragma once

#include <string>
#include <vector>

struct ProcessResult {
    int exitCode = -1;   // -1: did not exit normally (killed by a signal = a crash)
    int signal = 0;
    std::string out;
    std::string err;
};

// Runs FXRT_CLI_PATH with `args` (no shell involved), stdin from /dev/null.
ProcessResult runFxrt(const std::vector<std::string>& args);
// The same with stderr going to stdout's file, as `fxrt ... 2>&1 | tee log` in CI sees it
// (ProcessResult::out holds both, in the order they were written).
ProcessResult runFxrtMerged(const std::vector<std::string>& args);
// Any program (python3, xmllint), found as given (an absolute path).
ProcessResult runProgram(const std::string& program, const std::vector<std::string>& args);
