// fxrt CLI: command-line option parsing for the subcommands.
//
// Hand-written (about 150 lines) rather than a dependency: Debian 12's CLI libraries are
// not among fxrt's build dependencies and the CLI needs little: long options with a value
// (`--out DIR`, `--out=DIR`), compiler-style short ones (`-I dir`, `-Idir`, `-DNAME=V`,
// `-o file`), repeated options, `--` to end options. An unknown option is a usage error
// with a "did you mean" suggestion; the caller turns it into exit code 2.
#pragma once

#include <map>
#include <optional>
#include <string>
#include <vector>

namespace fxrt::cli {

struct OptionSpec {
    std::string name;        // long name without dashes ("out"); the key in ParsedArgs
    char shortName = 0;      // 'I', 'D', 'o' (0: none)
    bool takesValue = false;
    std::string valueName;   // "DIR", shown in help
    std::string help;
};

struct ParsedArgs {
    std::vector<std::string> positionals;
    std::map<std::string, std::vector<std::string>> values;  // flags map to {""}
    std::string error;  // non-empty: a usage error, to print and exit 2

    bool has(const std::string& name) const { return values.count(name) != 0; }
    // The last value given for an option (later ones win, as in compilers).
    std::optional<std::string> value(const std::string& name) const;
    std::vector<std::string> all(const std::string& name) const;
};

ParsedArgs parseArguments(const std::vector<std::string>& args, const std::vector<OptionSpec>& specs);

// The options part of a command's --help text, one per line, aligned.
std::string formatOptions(const std::vector<OptionSpec>& specs);

}  // namespace fxrt::cli
