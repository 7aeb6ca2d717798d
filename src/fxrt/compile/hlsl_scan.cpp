#include "fxrt/compile/hlsl_scan.h"

#include <unordered_map>

#include <algorithm>
#include <cctype>
#include <cstdint>
#include <cstdlib>

namespace fxrt::detail {
namespace {

enum class TokKind : uint8_t { Ident, Number, Punct, String };

struct Token {
    TokKind kind;
    std::string_view text;
    size_t offset;
    uint32_t line;
};

bool isIdentStart(char c) { return std::isalpha(static_cast<unsigned char>(c)) || c == '_'; }
bool isIdentChar(char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_'; }

std::vector<Token> tokenize(std::string_view s) {
    std::vector<Token> out;
    uint32_t line = 1;
    bool lineStart = true;
    size_t i = 0;
    while (i < s.size()) {
        char c = s[i];
        if (c == '\n') { ++line; lineStart = true; ++i; continue; }
        if (c == ' ' || c == '\t' || c == '\r' || c == '\f' || c == '\v') { ++i; continue; }
        if (c == '#' && lineStart) {  // preprocessor line (#line, #pragma): skip, with continuations
            while (i < s.size() && s[i] != '\n') {
                if (s[i] == '\\' && i + 1 < s.size() && s[i + 1] == '\n') { ++line; ++i; }
                ++i;
            }
            continue;
        }
        lineStart = false;
        if (c == '/' && i + 1 < s.size() && s[i + 1] == '/') {
            while (i < s.size() && s[i] != '\n') ++i;
            continue;
        }
        if (c == '/' && i + 1 < s.size() && s[i + 1] == '*') {
            i += 2;
            while (i + 1 < s.size() && !(s[i] == '*' && s[i + 1] == '/')) { if (s[i] == '\n') ++line; ++i; }
            i = std::min(s.size(), i + 2);
            continue;
        }
        size_t start = i;
        if (isIdentStart(c)) {
            while (i < s.size() && isIdentChar(s[i])) ++i;
            out.push_back({TokKind::Ident, s.substr(start, i - start), start, line});
        } else if (std::isdigit(static_cast<unsigned char>(c)) || (c == '.' && i + 1 < s.size() && std::isdigit(static_cast<unsigned char>(s[i + 1])))) {
            while (i < s.size() && (isIdentChar(s[i]) || s[i] == '.')) ++i;
            out.push_back({TokKind::Number, s.substr(start, i - start), start, line});
        } else if (c == '"') {
            ++i;
            while (i < s.size() && s[i] != '"' && s[i] != '\n') { if (s[i] == '\\') ++i; ++i; }
            if (i < s.size() && s[i] == '"') ++i;
            out.push_back({TokKind::String, s.substr(start, i - start), start, line});
        } else {
            ++i;
            out.push_back({TokKind::Punct, s.substr(start, 1), start, line});
        }
    }
    return out;
}

bool isPunct(const Token& t, char c) { return t.kind == TokKind::Punct && t.text[0] == c; }

// Index of the token closing the bracket opened at `open` (or tokens.size()).
size_t matchClose(const std::vector<Token>& toks, size_t open, char o, char c) {
    int depth = 0;
    for (size_t i = open; i < toks.size(); ++i) {
        if (isPunct(toks[i], o)) ++depth;
        else if (isPunct(toks[i], c) && --depth == 0) return i;
    }
    return toks.size();
}

std::string trim(std::string_view s) {
    size_t b = 0, e = s.size();
    while (b < e && std::isspace(static_cast<unsigned char>(s[b]))) ++b;
    while (e > b && std::isspace(static_cast<unsigned char>(s[e - 1]))) --e;
    return std::string(s.substr(b, e - b));
}

// One parameter's tokens [b, e): the name is the last identifier before ':', '=' or '['.
HlslParameter makeParameter(std::string_view text, const std::vector<Token>& toks, size_t b, size_t e) {
    HlslParameter p;
    size_t declEnd = e;
    for (size_t i = b; i < e; ++i) {
        if (isPunct(toks[i], '=')) {
            declEnd = i;
            size_t valueEnd = toks[e - 1].offset + toks[e - 1].text.size();
            p.defaultValue = trim(text.substr(toks[i].offset + 1, valueEnd - toks[i].offset - 1));
            break;
        }
    }
    for (size_t i = b; i < declEnd; ++i) {
        if (toks[i].kind == TokKind::Ident) {
            if (toks[i].text == "uniform") p.isUniform = true;
            p.name = std::string(toks[i].text);
        }
        if (isPunct(toks[i], ':') || isPunct(toks[i], '[')) break;
    }
    if (declEnd > b) {
        size_t end = toks[declEnd - 1].offset + toks[declEnd - 1].text.size();
        p.text = trim(text.substr(toks[b].offset, end - toks[b].offset));
    }
    return p;
}

// The sampler type a parameter is declared with (`uniform samplerCUBE s`), Unspecified for none.
TextureKind parameterSamplerKind(std::string_view declaration) {
    const std::vector<Token> toks = tokenize(declaration);
    for (const Token& t : toks) {
        if (t.kind != TokKind::Ident) continue;
        if (t.text == "sampler1D") return TextureKind::Texture1D;
        if (t.text == "sampler2D") return TextureKind::Texture2D;
        if (t.text == "sampler3D") return TextureKind::Texture3D;
        if (t.text == "samplerCUBE") return TextureKind::TextureCube;
    }
    return TextureKind::Unspecified;
}

// A sampler no intrinsic samples by its own name may be passed to a user function whose
// parameter is typed (DigitalRune's `GetShadowCube(depth, dir, ShadowMapSampler)` takes a
// samplerCUBE): the parameter's type is the sampler's, as fxc would require it to match.
// Overloads are told apart by their number of parameters.
void addSamplersPassedToTypedParameters(HlslScan& scan, const std::vector<Token>& toks) {
    // Overloads by name, once: a hostile file's many calls must not each walk every function.
    std::unordered_map<std::string_view, std::vector<const HlslFunction*>> overloads;
    for (const auto& f : scan.functions) overloads[f.name].push_back(&f);
    for (size_t i = 0; i + 1 < toks.size(); ++i) {
        if (toks[i].kind != TokKind::Ident || !isPunct(toks[i + 1], '(')) continue;
        const auto named = overloads.find(toks[i].text);
        if (named == overloads.end()) continue;
        const size_t close = matchClose(toks, i + 1, '(', ')');
        if (close >= toks.size()) continue;
        // Arguments at top-level commas; those that are a lone identifier.
        std::vector<std::string_view> lone;
        size_t begin = i + 2, count = 0;
        int nest = 0;
        for (size_t k = i + 2; k <= close; ++k) {
            if (isPunct(toks[k], '(') || isPunct(toks[k], '[') || isPunct(toks[k], '{')) ++nest;
            else if ((isPunct(toks[k], ')') || isPunct(toks[k], ']') || isPunct(toks[k], '}')) && k != close) --nest;
            if (k == close || (nest == 0 && isPunct(toks[k], ','))) {
                if (k > begin) {
                    lone.push_back(k == begin + 1 && toks[begin].kind == TokKind::Ident ? toks[begin].text : std::string_view());
                    ++count;
                }
                begin = k + 1;
            }
        }
        for (const HlslFunction* f : named->second) {
            if (f->parameters.size() != count) continue;
            for (size_t a = 0; a < count; ++a) {
                if (lone[a].empty() || scan.usedKind(lone[a]) != TextureKind::Unspecified) continue;
                const TextureKind k = parameterSamplerKind(f->parameters[a].text);
                if (k != TextureKind::Unspecified) scan.samplerUses.emplace_back(std::string(lone[a]), k);
            }
        }
    }
}

TextureKind intrinsicKind(std::string_view name) {
    // tex2Dlod, tex2Dproj, tex2Dbias, tex2Dgrad, texCUBElod, ...: the prefix decides.
    auto starts = [&](std::string_view p) { return name.substr(0, p.size()) == p; };
    if (starts("texCUBE")) return TextureKind::TextureCube;
    if (starts("tex1D")) return TextureKind::Texture1D;
    if (starts("tex2D")) return TextureKind::Texture2D;
    if (starts("tex3D")) return TextureKind::Texture3D;
    return TextureKind::Unspecified;
}

}  // namespace

const HlslFunction* HlslScan::findFunction(std::string_view name) const {
    for (const auto& f : functions)
        if (f.name == name) return &f;
    return nullptr;
}

TextureKind HlslScan::usedKind(std::string_view sampler) const {
    for (const auto& [name, kind] : samplerUses)
        if (name == sampler) return kind;
    return TextureKind::Unspecified;
}

HlslScan scanHlsl(std::string_view text) {
    HlslScan scan;
    std::vector<Token> toks = tokenize(text);
    int depth = 0;          // brace depth
    size_t declStart = 0;   // first token of the current top-level declaration
    // Token indices of the braces of the last function body seen (none yet: nothing is inside).
    size_t bodyOpen = SIZE_MAX, bodyClose = 0;
    bool topLevelCallAdded = false;  // the current token was recorded as a top-level call
    for (size_t i = 0; i < toks.size(); ++i) {
        const Token& t = toks[i];
        if (isPunct(t, '{')) { ++depth; continue; }
        if (isPunct(t, '}')) { if (depth > 0) --depth; if (depth == 0) declStart = i + 1; continue; }
        if (depth == 0 && isPunct(t, ';')) { declStart = i + 1; continue; }

        if (t.kind == TokKind::Ident && t.text == "struct" && i + 2 < toks.size() && toks[i + 1].kind == TokKind::Ident &&
            isPunct(toks[i + 2], '{')) {
            size_t close = matchClose(toks, i + 2, '{', '}');
            for (size_t k = i + 3; k + 1 < close; ++k) {
                if (!isPunct(toks[k], ':') || toks[k + 1].kind != TokKind::Ident) continue;
                std::string semantic(toks[k + 1].text);
                for (char& c : semantic) c = char(std::toupper(static_cast<unsigned char>(c)));
                if (semantic.rfind("SV_CLIPDISTANCE", 0) == 0 || semantic.rfind("SV_CULLDISTANCE", 0) == 0) {
                    scan.structsWithClipDistances.emplace_back(toks[i + 1].text);
                    break;
                }
            }
            int nest = 0;
            for (size_t k = i + 3; k < close; ++k) {
                if (isPunct(toks[k], '{') || isPunct(toks[k], '(')) ++nest;
                else if (isPunct(toks[k], '}') || isPunct(toks[k], ')')) --nest;
                else if (nest == 0 && isPunct(toks[k], '[')) {
                    scan.structsWithArrays.emplace_back(toks[i + 1].text);
                    break;
                }
            }
        }
        if (t.kind == TokKind::Ident && (t.text == "cbuffer" || t.text == "tbuffer") && i + 1 < toks.size() &&
            toks[i + 1].kind == TokKind::Ident) {
            scan.cbuffers.emplace_back(toks[i + 1].text);
        }
        topLevelCallAdded = false;
        const bool inBody = i > bodyOpen && i < bodyClose;
        if (!inBody && t.kind == TokKind::Ident && i + 1 < toks.size() && isPunct(toks[i + 1], '(') &&
            std::find(scan.topLevelCalls.begin(), scan.topLevelCalls.end(), t.text) == scan.topLevelCalls.end()) {
            scan.topLevelCalls.emplace_back(t.text);
            topLevelCallAdded = true;
        }
        // Sampling calls anywhere: tex2D(S, ...), Obj.Sample(S, ...).
        if (t.kind == TokKind::Ident && i + 2 < toks.size() && isPunct(toks[i + 1], '(') &&
            toks[i + 2].kind == TokKind::Ident) {
            TextureKind k = intrinsicKind(t.text);
            if (k != TextureKind::Unspecified && scan.usedKind(toks[i + 2].text) == TextureKind::Unspecified)
                scan.samplerUses.emplace_back(std::string(toks[i + 2].text), k);
            if (i >= 2 && isPunct(toks[i - 1], '.') && toks[i - 2].kind == TokKind::Ident &&
                (t.text.substr(0, 6) == "Sample" || t.text.substr(0, 6) == "Gather")) {
                std::pair<std::string, std::string> pair{std::string(toks[i - 2].text), std::string(toks[i + 2].text)};
                bool seen = false;
                for (const auto& p : scan.samplePairs) seen = seen || p == pair;
                if (!seen) scan.samplePairs.push_back(std::move(pair));
            }
        }
        // A function definition at top level: Name ( ... ) [: SEM] {. A name after ':' is a
        // binding (`cbuffer B : register(b0) {`), not a function.
        if (depth == 0 && t.kind == TokKind::Ident && i > declStart && i + 1 < toks.size() && isPunct(toks[i + 1], '(') &&
            !isPunct(toks[i - 1], ':')) {
            size_t close = matchClose(toks, i + 1, '(', ')');
            if (close >= toks.size()) continue;
            size_t after = close + 1;
            std::string semantic;
            if (after + 1 < toks.size() && isPunct(toks[after], ':') && toks[after + 1].kind == TokKind::Ident) {
                semantic = std::string(toks[after + 1].text);
                after += 2;
            }
            if (after >= toks.size() || !isPunct(toks[after], '{')) continue;
            HlslFunction f;
            f.name = std::string(t.text);
            f.semantic = semantic;
            f.line = t.line;
            f.begin = declStart < toks.size() ? toks[declStart].offset : t.offset;
            if (topLevelCallAdded) scan.topLevelCalls.pop_back();  // a definition, not a call
            bodyOpen = after;
            bodyClose = matchClose(toks, after, '{', '}');
            f.end = bodyClose < toks.size() ? toks[bodyClose].offset + 1 : text.size();
            for (size_t k = after + 1; k + 1 < bodyClose && k + 1 < toks.size(); ++k)
                if (toks[k].kind == TokKind::Ident && isPunct(toks[k + 1], '(') &&
                    std::find(f.calls.begin(), f.calls.end(), toks[k].text) == f.calls.end())
                    f.calls.emplace_back(toks[k].text);
            // Leading [attribute(...)] groups, then the return type (with modifiers).
            size_t b = declStart;
            size_t attrBegin = b;
            while (b < i && isPunct(toks[b], '[')) b = matchClose(toks, b, '[', ']') + 1;
            if (b > attrBegin && b <= i) {
                size_t end = toks[b - 1].offset + 1;
                f.attributes = trim(text.substr(toks[attrBegin].offset, end - toks[attrBegin].offset));
            }
            if (b < i) f.returnType = trim(text.substr(toks[b].offset, t.offset - toks[b].offset));
            // Parameters split at top-level commas.
            size_t pb = i + 2;
            int nest = 0;
            for (size_t k = i + 2; k <= close; ++k) {
                const Token& pk = toks[k];
                if (isPunct(pk, '(') || isPunct(pk, '<') || isPunct(pk, '[') || isPunct(pk, '{')) ++nest;
                else if ((isPunct(pk, ')') || isPunct(pk, '>') || isPunct(pk, ']') || isPunct(pk, '}')) && k != close) --nest;
                if ((k == close || (nest == 0 && isPunct(pk, ','))) && k > pb) {
                    HlslParameter p = makeParameter(text, toks, pb, k);
                    if (p.text != "void") f.parameters.push_back(p);  // F(void)
                    pb = k + 1;
                }
            }
            scan.functions.push_back(std::move(f));
            i = after - 1;  // the body is scanned for sampling calls like any other code
        }
    }
    addSamplersPassedToTypedParameters(scan, toks);
    return scan;
}

std::string keepReachable(std::string_view text, const HlslScan& scan, std::string_view entryPoint) {
    std::vector<bool> keep(scan.functions.size(), false);
    std::vector<std::string_view> pending(scan.topLevelCalls.begin(), scan.topLevelCalls.end());
    pending.push_back(entryPoint);
    std::vector<std::string_view> seen;
    while (!pending.empty()) {
        std::string_view name = pending.back();
        pending.pop_back();
        if (std::find(seen.begin(), seen.end(), name) != seen.end()) continue;
        seen.push_back(name);
        for (size_t f = 0; f < scan.functions.size(); ++f) {
            if (keep[f] || scan.functions[f].name != name) continue;
            keep[f] = true;
            pending.insert(pending.end(), scan.functions[f].calls.begin(), scan.functions[f].calls.end());
            // Attributes name functions in strings: [patchconstantfunc("HullConstants")].
            const std::string_view attributes = scan.functions[f].attributes;
            for (size_t q = attributes.find('"'); q != std::string_view::npos; q = attributes.find('"', q + 1)) {
                const size_t close = attributes.find('"', q + 1);
                if (close == std::string_view::npos) break;
                pending.push_back(attributes.substr(q + 1, close - q - 1));
                q = close;
            }
        }
    }
    // Dropped bodies leave only their newlines and preprocessor lines, so the kept text is the
    // same whatever a dropped body said (it is also the cache key) and every kept token keeps its
    // line; columns are kept too (a kept token after a dropped body on its last line is re-padded).
    std::vector<std::pair<size_t, size_t>> dropped;
    for (size_t f = 0; f < scan.functions.size(); ++f)
        if (!keep[f]) dropped.emplace_back(scan.functions[f].begin, std::min(scan.functions[f].end, text.size()));
    std::sort(dropped.begin(), dropped.end());
    std::string out;
    out.reserve(text.size());
    size_t at = 0;
    for (auto [begin, end] : dropped) {
        if (begin < at) continue;  // nested in one already dropped (cannot happen at top level)
        out.append(text.substr(at, begin - at));
        bool lineStart = true;  // a definition starts a declaration
        bool directive = false, blockComment = false, lineComment = false;
        for (size_t i = begin; i < end; ++i) {
            const char c = text[i];
            const char next = i + 1 < end ? text[i + 1] : '\0';
            if (c == '\n') {
                out += '\n';
                lineStart = true;
                directive = lineComment = false;
                continue;
            }
            if (directive) {
                out += c;
                continue;
            }
            if (blockComment) {
                if (c == '*' && next == '/') {
                    blockComment = false;
                    ++i;
                }
                continue;
            }
            if (!lineComment && c == '/' && next == '*') {
                blockComment = true;
                ++i;
                continue;
            }
            if (c == '/' && next == '/') lineComment = true;
            else if (lineStart && !lineComment && c == '#') {
                directive = true;
                out += c;
                continue;
            }
            if (c != ' ' && c != '\t') lineStart = false;
        }
        // Code after the dropped body on its last line keeps its column.
        const size_t eol = text.find('\n', end);
        const std::string_view rest = text.substr(end, (eol == std::string_view::npos ? text.size() : eol) - end);
        if (rest.find_first_not_of(" \t\r") != std::string_view::npos) {
            const size_t lineBegin = text.rfind('\n', end == 0 ? 0 : end - 1);
            const size_t column = lineBegin == std::string_view::npos ? end : end - lineBegin - 1;
            const size_t outLineBegin = out.rfind('\n');
            const size_t outColumn = outLineBegin == std::string::npos ? out.size() : out.size() - outLineBegin - 1;
            if (column > outColumn) out.append(column - outColumn, ' ');
        }
        at = end;
    }
    out.append(text.substr(at));
    return out;
}

std::string withoutUniformParameterQualifiers(std::string_view text, const HlslScan& scan) {
    std::string out(text);
    auto isWordChar = [](char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_'; };
    for (const auto& f : scan.functions) {
        bool any = false;
        for (const auto& p : f.parameters) any = any || p.isUniform;
        if (!any || f.end > out.size() || f.begin >= f.end) continue;
        // The parameter list: the first `(` after the function's name.
        size_t open = std::string::npos;
        for (size_t at = out.find(f.name, f.begin); at != std::string::npos && at < f.end; at = out.find(f.name, at + 1)) {
            if ((at > 0 && isWordChar(out[at - 1])) || (at + f.name.size() < out.size() && isWordChar(out[at + f.name.size()])))
                continue;
            size_t k = at + f.name.size();
            while (k < f.end && std::isspace(static_cast<unsigned char>(out[k]))) ++k;
            if (k < f.end && out[k] == '(') {
                open = k;
                break;
            }
        }
        if (open == std::string::npos) continue;
        int depth = 0;
        for (size_t k = open; k < f.end; ++k) {
            if (out[k] == '(') ++depth;
            else if (out[k] == ')' && --depth == 0) break;
            if (out.compare(k, 7, "uniform") == 0 && !isWordChar(out[k - 1]) &&
                (k + 7 >= out.size() || !isWordChar(out[k + 7])))
                out.replace(k, 7, 7, ' ');
        }
    }
    return out;
}

namespace {

// The user's file, line and column of byte `offset` of `code`, from its `#line N "file"` lines.
DeferredInitializer locate(std::string_view code, size_t offset) {
    DeferredInitializer where;
    uint32_t line = 1;
    size_t lineStart = 0;
    for (size_t i = 0; i < offset && i < code.size(); ++i) {
        if (code[i] != '\n') continue;
        ++line;
        lineStart = i + 1;
        if (code.compare(lineStart, 6, "#line ") == 0) {
            const size_t end = code.find('\n', lineStart);
            std::string_view directive = code.substr(lineStart, end == std::string_view::npos ? code.npos : end - lineStart);
            const size_t quote = directive.find('"');
            where.file = quote == std::string_view::npos
                             ? where.file
                             : std::string(directive.substr(quote + 1, directive.rfind('"') - quote - 1));
            line = uint32_t(std::strtoul(std::string(directive.substr(6)).c_str(), nullptr, 10)) - 1;
        }
    }
    where.line = line;
    where.column = uint32_t(offset - lineStart + 1);
    return where;
}

}  // namespace

std::vector<DeferredInitializer> deferCallingInitializers(std::string& code, const HlslScan& scan) {
    std::vector<DeferredInitializer> out;
    if (scan.functions.empty()) return out;
    const std::string original = code;  // offsets stay valid: every edit keeps the length
    std::vector<Token> toks = tokenize(original);
    auto isUserFunction = [&](std::string_view name) {
        for (const auto& f : scan.functions)
            if (f.name == name) return true;
        return false;
    };
    auto blank = [&](size_t from, size_t to) {
        for (size_t i = from; i < to && i < code.size(); ++i)
            if (code[i] != '\n') code[i] = ' ';
    };
    int depth = 0;
    bool statementStart = true;
    for (size_t i = 0; i < toks.size(); ++i) {
        const Token& t = toks[i];
        if (isPunct(t, '{')) { ++depth; statementStart = false; continue; }
        if (isPunct(t, '}')) { if (depth > 0) --depth; statementStart = depth == 0; continue; }
        if (depth != 0) continue;
        if (isPunct(t, ';')) { statementStart = true; continue; }
        const bool starts = statementStart;
        statementStart = false;
        if (!starts || t.kind != TokKind::Ident || (t.text != "static" && t.text != "const")) continue;
        // `static [const] T name = expr;` with one declarator and no array.
        size_t eq = i, end = i;
        int nest = 0;
        bool simple = true;
        for (size_t k = i; k < toks.size(); ++k) {
            if (isPunct(toks[k], '(') || isPunct(toks[k], '[') || isPunct(toks[k], '{')) ++nest;
            else if (isPunct(toks[k], ')') || isPunct(toks[k], ']') || isPunct(toks[k], '}')) --nest;
            if (nest < 0) { simple = false; break; }
            if (nest == 0 && isPunct(toks[k], ';')) { end = k; break; }
            if (nest == 0 && isPunct(toks[k], '=') && eq == i) eq = k;
            else if (nest == 0 && isPunct(toks[k], ',') && eq != i) simple = false;
            else if (eq == i && (isPunct(toks[k], '[') || isPunct(toks[k], '('))) simple = false;
        }
        if (!simple || eq == i || end == i || eq + 1 >= end || toks[eq - 1].kind != TokKind::Ident) {
            i = std::max(i, end);
            continue;
        }
        bool calls = false;
        for (size_t k = eq + 1; k + 1 < end; ++k)
            calls = calls || (toks[k].kind == TokKind::Ident && isPunct(toks[k + 1], '(') && isUserFunction(toks[k].text));
        bool isStatic = false;
        for (size_t k = i; k < eq; ++k) isStatic = isStatic || toks[k].text == "static";
        if (!calls || !isStatic) {
            i = end;
            continue;
        }
        DeferredInitializer d = locate(original, toks[eq - 1].offset);
        std::string expr(original.substr(toks[eq + 1].offset, toks[end].offset - toks[eq + 1].offset));
        for (char& c : expr)
            if (c == '\n' || c == '\r') c = ' ';
        d.assignment = std::string(toks[eq - 1].text) + " = " + expr + ";";
        for (size_t k = i; k < eq; ++k)
            if (toks[k].text == "const") blank(toks[k].offset, toks[k].offset + toks[k].text.size());
        blank(toks[eq].offset, toks[end].offset);
        out.push_back(std::move(d));
        i = end;
    }
    return out;
}

}  // namespace fxrt::detail
