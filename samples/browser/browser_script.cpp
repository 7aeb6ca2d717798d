#include "samples/browser/browser_script.h"

#include <fstream>
#include <sstream>

namespace fxrt::samples {

namespace {

struct OpInfo {
    const char* name;
    ScriptOp op;
    int minArgs, maxArgs;
    bool numeric;  // arguments after the first `textArgs` are numbers
    int textArgs;
};

constexpr OpInfo kOps[] = {
    {"frames", ScriptOp::Frames, 1, 1, true, 0},
    {"screenshot", ScriptOp::Screenshot, 1, 1, false, 1},
    {"window-screenshot", ScriptOp::WindowScreenshot, 1, 1, false, 1},
    {"copy", ScriptOp::Copy, 2, 2, false, 2},
    {"write", ScriptOp::Write, 2, 2, false, 2},
    {"remove", ScriptOp::Remove, 1, 1, false, 1},
    {"wait-reload", ScriptOp::WaitReload, 0, 1, true, 0},
    {"reload", ScriptOp::Reload, 0, 0, false, 0},
    {"status", ScriptOp::Status, 1, 1, false, 1},
    {"set", ScriptOp::Set, 2, 17, true, 1},
    {"reset", ScriptOp::Reset, 1, 1, false, 1},
    {"technique", ScriptOp::Technique, 1, 1, false, 1},
    {"mapping", ScriptOp::Mapping, 1, 1, false, 1},
    {"wireframe", ScriptOp::Wireframe, 1, 1, false, 1},
    {"tessellation", ScriptOp::Tessellation, 1, 1, true, 0},
    {"camera", ScriptOp::Camera, 3, 3, true, 0},
    {"quit", ScriptOp::Quit, 0, 0, false, 0},
};

}  // namespace

ScriptResult parseScript(const std::string& text, const std::string& path) {
    ScriptResult result;
    std::istringstream lines(text);
    std::string line;
    uint32_t number = 0;
    std::vector<std::string_view> names;
    for (const OpInfo& op : kOps) names.push_back(op.name);
    while (std::getline(lines, line)) {
        ++number;
        if (size_t hash = line.find('#'); hash != std::string::npos) line.resize(hash);
        std::istringstream words(line);
        std::string word;
        std::vector<std::string> tokens;
        while (words >> word) tokens.push_back(word);
        if (tokens.empty()) continue;
        SourceLocation where{path, number, uint32_t(line.find(tokens[0]) + 1)};
        const OpInfo* info = nullptr;
        for (const OpInfo& op : kOps)
            if (tokens[0] == op.name) info = &op;
        if (!info) {
            std::string hint = closestMatch(tokens[0], names);
            result.diagnostics.error(where, "unknown script command '" + tokens[0] + "'" +
                                                (hint.empty() ? "" : " (did you mean '" + hint + "'?)"));
            continue;
        }
        const int argc = int(tokens.size()) - 1;
        if (argc < info->minArgs || argc > info->maxArgs) {
            result.diagnostics.error(where, std::string("'") + info->name + "' takes " + std::to_string(info->minArgs) +
                                                (info->maxArgs != info->minArgs ? " to " + std::to_string(info->maxArgs) : "") +
                                                " argument(s), not " + std::to_string(argc));
            continue;
        }
        ScriptCommand cmd;
        cmd.op = info->op;
        cmd.location = where;
        bool ok = true;
        for (int i = 1; i <= argc; ++i) {
            if (!info->numeric || i <= info->textArgs) {
                cmd.args.push_back(tokens[size_t(i)]);
                continue;
            }
            try {
                size_t used = 0;
                float v = std::stof(tokens[size_t(i)], &used);
                if (used != tokens[size_t(i)].size()) throw std::invalid_argument("trailing");
                cmd.numbers.push_back(v);
            } catch (const std::exception&) {
                result.diagnostics.error(where, "'" + tokens[size_t(i)] + "' is not a number");
                ok = false;
            }
        }
        if (ok) result.commands.push_back(std::move(cmd));
    }
    return result;
}

ScriptResult loadScriptFile(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    if (!in) {
        ScriptResult result;
        result.diagnostics.error({path, 0, 0}, "cannot read the script");
        return result;
    }
    std::ostringstream text;
    text << in.rdbuf();
    return parseScript(text.str(), path);
}

}  // namespace fxrt::samples
