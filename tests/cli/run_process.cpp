#include "run_process.h"

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>

extern char** environ;

namespace {

std::string slurp(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    std::stringstream ss;
    ss << in.rdbuf();
    return ss.str();
}

}  // namespace

namespace {

ProcessResult spawn(const std::string& program, const std::vector<std::string>& args, bool merge) {
    // Output goes to files rather than pipes so a chatty child can never deadlock us.
    char outPath[] = "/tmp/fxrt-cli-test-out-XXXXXX";
    char errPath[] = "/tmp/fxrt-cli-test-err-XXXXXX";
    const int outFd = mkstemp(outPath);
    const int errFd = mkstemp(errPath);
    ProcessResult result;
    if (outFd < 0 || errFd < 0) return result;

    posix_spawn_file_actions_t actions;
    posix_spawn_file_actions_init(&actions);
    posix_spawn_file_actions_addopen(&actions, 0, "/dev/null", O_RDONLY, 0);
    posix_spawn_file_actions_adddup2(&actions, outFd, 1);
    posix_spawn_file_actions_adddup2(&actions, merge ? outFd : errFd, 2);

    std::vector<std::string> argvStrings = {program};
    argvStrings.insert(argvStrings.end(), args.begin(), args.end());
    std::vector<char*> argv;
    for (auto& s : argvStrings) argv.push_back(s.data());
    argv.push_back(nullptr);

    pid_t pid = 0;
    if (posix_spawn(&pid, program.c_str(), &actions, nullptr, argv.data(), environ) == 0) {
        int status = 0;
        waitpid(pid, &status, 0);
        if (WIFEXITED(status)) result.exitCode = WEXITSTATUS(status);
        if (WIFSIGNALED(status)) result.signal = WTERMSIG(status);
    }
    posix_spawn_file_actions_destroy(&actions);
    close(outFd);
    close(errFd);
    result.out = slurp(outPath);
    result.err = slurp(errPath);
    std::remove(outPath);
    std::remove(errPath);
    return result;
}

}  // namespace

// Test programs that only run other tools (python3 validators) are built without the CLI's path.
#ifdef FXRT_CLI_PATH
ProcessResult runFxrt(const std::vector<std::string>& args) { return spawn(FXRT_CLI_PATH, args, false); }
ProcessResult runFxrtMerged(const std::vector<std::string>& args) { return spawn(FXRT_CLI_PATH, args, true); }
#endif
ProcessResult runProgram(const std::string& program, const std::vector<std::string>& args) {
    return spawn(program, args, false);
}
