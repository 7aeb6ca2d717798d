// fxrt CLI: the subcommands and what they share.
//
// Each subcommand lives in its own cmd_*.cpp and is a straight line of library stages
// (load -> compile -> ...) whose diagnostics go to one DiagnosticReporter. Exit codes are
// the same everywhere: 0 success, 1 the input had errors (or a check/test failed), 2 the
// command line was wrong, 3 fxrt itself failed (a bug: please report it).
#pragma once

#include <string>
#include <vector>

#include "arguments.h"
#include "diagnostics_output.h"
#include "fxrt/parse/load_options.h"

namespace fxrt::cli {

inline constexpr int kExitOk = 0;
inline constexpr int kExitError = 1;
inline constexpr int kExitUsage = 2;
inline constexpr int kExitInternal = 3;

struct Command {
    std::string name;
    std::string summary;   // one line for `fxrt --help`
    std::string usage;     // "fxrt check FILE... [options]"
    std::string details;   // paragraphs after the usage line in `fxrt CMD --help`
    std::vector<OptionSpec> options;
    int (*run)(const ParsedArgs& args);
};

const std::vector<Command>& allCommands();

// Options every command that loads an effect takes: -I, -D, --allow-outside-paths.
std::vector<OptionSpec> loadOptionSpecs();
LoadOptions loadOptionsFrom(const ParsedArgs& args);

// A usage error from inside a command: prints "fxrt CMD: error: message" and returns 2.
int usageError(const std::string& command, const std::string& message);

int runCheck(const ParsedArgs& args);
int runReflect(const ParsedArgs& args);
int runCompile(const ParsedArgs& args);
int runConvert(const ParsedArgs& args);
#ifdef FXRT_CLI_HAS_RUNTIME
int runRender(const ParsedArgs& args);
int runTest(const ParsedArgs& args);
int runBench(const ParsedArgs& args);
#endif

}  // namespace fxrt::cli
