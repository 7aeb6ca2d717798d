// Checks the "preprocessed HLSL contract": every kept token of the user's files sits in
// EffectDesc::hlsl.text at its own file, line and column (under the #line directives).
#pragma once

#include <map>
#include <sstream>
#include <string>

#include "fxrt/parse/fx_parser.h"
#include "fxrt/parse/hlsl_writer.h"
#include "fxrt/parse/preprocessor.h"

namespace fxrt::test {

// (file, line) -> that line of the HLSL text, following `#line N "file"` directives.
inline std::map<std::pair<std::string, uint32_t>, std::string> linesByPosition(const std::string& hlsl) {
    std::map<std::pair<std::string, uint32_t>, std::string> out;
    std::istringstream in(hlsl);
    std::string text, file;
    uint32_t line = 1;
    while (std::getline(in, text)) {
        if (text.rfind("#line ", 0) == 0) {
            size_t quote = text.find('"');
            line = uint32_t(std::stoul(text.substr(6)));
            file = text.substr(quote + 1, text.rfind('"') - quote - 1);
            continue;
        }
        out[{file, line}] = text;
        ++line;
    }
    return out;
}

// "" when every kept token is where the user wrote it, else a description of the first miss.
inline std::string checkTokenPlacement(const PreprocessedSource& source, const std::string& hlsl) {
    auto lines = linesByPosition(hlsl);
    std::map<std::pair<uint32_t, uint32_t>, bool> lineHasMacro;
    size_t checked = 0;
    for (const Token& t : source.tokens) {
        if (t.generated) lineHasMacro[{t.file, t.line}] = true;
        if (t.removed || t.generated || t.kind == TokenKind::Pragma) continue;
        if (lineHasMacro.count({t.file, t.line})) continue;  // a macro expansion may shift the rest of its line
        auto it = lines.find({source.files[t.file], t.line});
        std::string where = source.files[t.file] + ":" + std::to_string(t.line) + ":" + std::to_string(t.column);
        if (it == lines.end()) return "no HLSL line for token '" + t.text + "' at " + where;
        if (it->second.size() < t.column - 1 + t.text.size() || it->second.compare(t.column - 1, t.text.size(), t.text) != 0)
            return "token '" + t.text + "' at " + where + " not found in HLSL line: \"" + it->second + "\"";
        ++checked;
    }
    if (checked == 0) return "no token checked";
    return "";
}

struct Pipeline {
    PreprocessedSource source;
    EffectDesc effect;
    Diagnostics diagnostics;
    std::string hlsl;
};

inline Pipeline runPipeline(const std::string& text, const std::string& path, LoadOptions options) {
    Pipeline p;
    p.effect.path = path;
    p.source = preprocess(text, path, options, p.diagnostics);
    if (!p.diagnostics.hasErrors()) parseEffectTokens(p.source, options, p.effect, p.diagnostics);
    p.hlsl = writeHlsl(p.source);
    return p;
}

}  // namespace fxrt::test
