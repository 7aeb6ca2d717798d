#include "arguments.h"

#include <fmt/format.h>

#include <algorithm>
#include <string_view>

#include "fxrt/core/diagnostic.h"

namespace fxrt::cli {

std::optional<std::string> ParsedArgs::value(const std::string& name) const {
    auto it = values.find(name);
    if (it == values.end() || it->second.empty()) return std::nullopt;
    return it->second.back();
}

std::vector<std::string> ParsedArgs::all(const std::string& name) const {
    auto it = values.find(name);
    return it == values.end() ? std::vector<std::string>{} : it->second;
}

ParsedArgs parseArguments(const std::vector<std::string>& args, const std::vector<OptionSpec>& specs) {
    ParsedArgs out;
    auto findLong = [&](std::string_view name) -> const OptionSpec* {
        for (const auto& s : specs)
            if (s.name == name) return &s;
        return nullptr;
    };
    auto findShort = [&](char c) -> const OptionSpec* {
        for (const auto& s : specs)
            if (s.shortName != 0 && s.shortName == c) return &s;
        return nullptr;
    };
    auto suggestion = [&](std::string_view word) {
        std::vector<std::string_view> names;
        for (const auto& s : specs) names.push_back(s.name);
        std::string best = closestMatch(word, names);
        return best.empty() ? std::string() : fmt::format(" (did you mean '--{}'?)", best);
    };

    bool optionsEnded = false;
    for (size_t i = 0; i < args.size(); ++i) {
        const std::string& arg = args[i];
        if (optionsEnded || arg.size() < 2 || arg[0] != '-') {
            out.positionals.push_back(arg);
            continue;
        }
        if (arg == "--") {
            optionsEnded = true;
            continue;
        }
        const OptionSpec* spec = nullptr;
        std::optional<std::string> inlineValue;
        std::string shown;
        if (arg.rfind("--", 0) == 0) {
            std::string name = arg.substr(2);
            if (auto eq = name.find('='); eq != std::string::npos) {
                inlineValue = name.substr(eq + 1);
                name.resize(eq);
            }
            spec = findLong(name);
            shown = "--" + name;
            if (!spec) {
                out.error = fmt::format("unknown option '{}'{}", shown, suggestion(name));
                return out;
            }
        } else {
            spec = findShort(arg[1]);
            shown = arg.substr(0, 2);
            if (!spec) {
                out.error = fmt::format("unknown option '{}'", arg);
                return out;
            }
            if (arg.size() > 2) {
                if (!spec->takesValue) {
                    out.error = fmt::format("option '{}' takes no value (in '{}')", shown, arg);
                    return out;
                }
                inlineValue = arg.substr(2);
            }
        }
        if (!spec->takesValue) {
            if (inlineValue) {
                out.error = fmt::format("option '{}' takes no value", shown);
                return out;
            }
            out.values[spec->name].push_back("");
            continue;
        }
        if (!inlineValue) {
            if (i + 1 >= args.size()) {
                out.error = fmt::format("option '{}' needs a value ({})", shown, spec->valueName);
                return out;
            }
            inlineValue = args[++i];
        }
        out.values[spec->name].push_back(*inlineValue);
    }
    return out;
}

std::string formatOptions(const std::vector<OptionSpec>& specs) {
    std::vector<std::string> left;
    size_t width = 0;
    for (const auto& s : specs) {
        std::string l = s.shortName ? fmt::format("-{}, --{}", s.shortName, s.name) : fmt::format("    --{}", s.name);
        if (s.takesValue) l += " " + s.valueName;
        width = std::max(width, l.size());
        left.push_back(std::move(l));
    }
    std::string out;
    for (size_t i = 0; i < specs.size(); ++i) out += fmt::format("  {:<{}}  {}\n", left[i], width, specs[i].help);
    return out;
}

}  // namespace fxrt::cli
