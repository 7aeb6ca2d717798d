#include "commands.h"

#include <cstdio>

namespace fxrt::cli {

std::vector<OptionSpec> loadOptionSpecs() {
    return {
        {"include-dir", 'I', true, "DIR", "also search DIR for #include files (repeatable)"},
        {"define", 'D', true, "NAME[=VALUE]", "predefine a preprocessor macro (repeatable)"},
        {"allow-outside-paths", 0, false, "",
         "let #include and texture paths leave the effect's folder and the -I folders"},
    };
}

LoadOptions loadOptionsFrom(const ParsedArgs& args) {
    LoadOptions options;
    options.includeDirs = args.all("include-dir");
    options.defines = args.all("define");
    options.allowPathsOutside = args.has("allow-outside-paths");
    return options;
}

int usageError(const std::string& command, const std::string& message) {
    std::fprintf(stderr, "fxrt %s: error: %s\n(see 'fxrt %s --help')\n", command.c_str(), message.c_str(),
                 command.c_str());
    return kExitUsage;
}

static std::vector<OptionSpec> with(std::vector<OptionSpec> a, const std::vector<OptionSpec>& b) {
    a.insert(a.end(), b.begin(), b.end());
    return a;
}

const std::vector<Command>& allCommands() {
    static const std::vector<Command> commands = {
        {"check", "parse and compile effects, report every problem",
         "fxrt check FILE... [options]",
         "Loads each effect (.fx or .json), cross-compiles every technique and prints\n"
         "diagnostics to stderr as 'path:line:col: error|warning: message'. Prints one\n"
         "OK/FAIL line per file to stdout. Exit 0 when no file has errors, 1 otherwise.\n",
         with({{"strict", 0, false, "", "treat warnings (e.g. a technique that cannot run on GL) as errors"},
               {"diagnostics-format", 0, true, "gcc|json", "how diagnostics are written to stderr (default gcc)"}},
              loadOptionSpecs()),
         runCheck},
        {"reflect", "print what an effect declares and what its passes use",
         "fxrt reflect FILE [--json] [options]",
         "Prints parameters (type, semantic, annotations, default, which passes use them),\n"
         "textures and render targets, samplers with all states, techniques and passes\n"
         "(shaders, render states, targets, vertex inputs by semantic, sampler units,\n"
         "runnable or why not) and the parameter block layouts. --json prints the same as\n"
         "one JSON document (null = not set in the file; the runtime uses the D3D9 default).\n",
         with({{"json", 0, false, "", "print JSON instead of text"}}, loadOptionSpecs()), runReflect},
        {"compile", "write the generated GLSL and SPIR-V of every pass",
         "fxrt compile FILE --out DIR [options]",
         "Writes DIR/<technique>.<pass>.<stage>.glsl and .spv for every shader of every\n"
         "runnable pass, and DIR/reflection.json. Nothing is written when the effect has errors.\n",
         with({{"out", 'o', true, "DIR", "output folder (created if missing)"}}, loadOptionSpecs()), runCompile},
        {"convert", "write an effect in fxrt's JSON form",
         "fxrt convert FILE -o OUT.json [--force] [options]",
         "Loads FILE (.fx or .json) and writes the equivalent JSON effect (schema:\n"
         "effects/fxrt-effect.schema.json). An existing OUT is never overwritten unless\n"
         "--force is given; the file is written to a temporary name and renamed into place.\n",
         with({{"output", 'o', true, "OUT.json", "the JSON file to write"},
               {"force", 0, false, "", "overwrite OUT if it exists"}},
              loadOptionSpecs()),
         runConvert},
    };
    return commands;
}

}  // namespace fxrt::cli
