#include "fxrt/parse/fx_parser.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <map>
#include <optional>
#include <set>

#include <fmt/format.h>

#include "fxrt/model/pixel_formats.h"
#include "fxrt/parse/constant_intrinsics.h"
#include "fxrt/parse/fx_states.h"
#include "fxrt/parse/hlsl_compat.h"
#include "fxrt/parse/sas_script.h"
#include "fxrt/core/path_sandbox.h"

namespace fxrt {
namespace {

// Thrown inside the parser only (after its diagnostic was added) to stop at a syntax error.
struct SyntaxError {};

struct Constant {
    std::vector<double> values;
    std::string text;
    bool isString = false;
    size_t arraySize = 0;  // a constant array (`static const int Indices[4] = ...`) can be indexed
};

enum class DeclKind : uint8_t {
    Numeric, String, Texture9, Texture10, Sampler9, Sampler10, BlendState, DepthStencilState,
    RasterizerState, Shader, Struct, Void, Other
};

struct TypeRef {
    DeclKind kind = DeclKind::Other;
    ValueType type;
    ShaderStage stage = ShaderStage::Vertex;
};

// A shader as a value: `compile vs_2_0 VS()`, `NULL`, `asm {...}`, a shader variable.
struct ShaderValue {
    ShaderDesc desc;
    std::string unsupported;  // non-empty: why it cannot run on GL
};

struct ShaderVariable {
    std::vector<ShaderValue> elements;
    bool isArray = false;
    SourceLocation location;
};


struct PendingTexture {
    uint32_t sampler;
    std::string name;
    SourceLocation location;
};

bool startsWithIgnoreCase(std::string_view s, std::string_view prefix) {
    return s.size() >= prefix.size() && equalsIgnoreCase(s.substr(0, prefix.size()), prefix);
}

std::string joinNames(const std::vector<std::string_view>& names) {
    std::string out;
    for (auto n : names) out += (out.empty() ? "" : ", ") + std::string(n);
    return out;
}

// float4x4 -> {Float, 4, 4}; nullopt when `name` is no scalar/vector/matrix type.
std::optional<ValueType> numericType(std::string_view name) {
    static const std::pair<std::string_view, BaseType> bases[] = {
        {"min16float", BaseType::Half}, {"min10float", BaseType::Half}, {"min16uint", BaseType::UInt},
        {"min16int", BaseType::Int},    {"min12int", BaseType::Int},    {"double", BaseType::Double},
        {"float", BaseType::Float},     {"dword", BaseType::UInt},      {"bool", BaseType::Bool},
        {"half", BaseType::Half},       {"uint", BaseType::UInt},       {"int", BaseType::Int},
    };
    for (auto [prefix, base] : bases) {
        if (name.substr(0, prefix.size()) != prefix) continue;
        std::string_view rest = name.substr(prefix.size());
        ValueType t;
        t.base = base;
        auto dim = [](char c) { return c >= '1' && c <= '4'; };
        if (rest.empty()) return t;
        if (rest.size() == 1 && dim(rest[0])) {
            t.columns = uint8_t(rest[0] - '0');
            return t;
        }
        if (rest.size() == 3 && dim(rest[0]) && rest[1] == 'x' && dim(rest[2])) {
            t.rows = uint8_t(rest[0] - '0');
            t.columns = uint8_t(rest[2] - '0');
            if (t.rows == 1) {  // float1x4 is a row vector in HLSL; store as vector
                t.rows = 1;
            }
            return t;
        }
        return std::nullopt;
    }
    return std::nullopt;
}

bool parseNumber(const std::string& text, double& value) {
    std::string s = text;
    bool hex = s.size() > 2 && s[0] == '0' && (s[1] == 'x' || s[1] == 'X');
    if (hex) {
        while (!s.empty() && (s.back() == 'u' || s.back() == 'U' || s.back() == 'l' || s.back() == 'L')) s.pop_back();
        char* end = nullptr;
        unsigned long long v = std::strtoull(s.c_str() + 2, &end, 16);
        if (!end || *end != '\0' || s.size() <= 2) return false;
        value = double(v);
        return true;
    }
    bool isFloat = s.find_first_of(".eE") != std::string::npos;
    while (!s.empty() && std::string_view("fFhHlLuU").find(s.back()) != std::string_view::npos) {
        if (!isFloat && (s.back() == 'f' || s.back() == 'F' || s.back() == 'h' || s.back() == 'H')) isFloat = true;
        s.pop_back();
    }
    if (s.empty()) return false;
    char* end = nullptr;
    if (isFloat) {
        value = std::strtod(s.c_str(), &end);
    } else {
        value = double(std::strtoull(s.c_str(), &end, s.size() > 1 && s[0] == '0' ? 8 : 10));
    }
    return end && *end == '\0';
}

std::string typeName(const ValueType& t) {
    std::string base(toString(t.base));
    for (auto& c : base) c = char(std::tolower(static_cast<unsigned char>(c)));
    if (t.rows > 1) return fmt::format("{}{}x{}", base, t.rows, t.columns);
    if (t.columns > 1) return fmt::format("{}{}", base, t.columns);
    return base;
}

class Parser {
public:
    Parser(PreprocessedSource& source, const LoadOptions& options, EffectDesc& effect, Diagnostics& diagnostics)
        : m_source(source),
          m_tokens(source.tokens),
          m_options(options),
          m_limits(options.limits),
          m_effect(effect),
          m_diagnostics(diagnostics) {
        spellUnsignedIntAsUint(m_tokens);
        if (!m_tokens.empty()) {
            m_end = m_tokens.back();
            m_end.column += uint32_t(m_end.text.size());
        } else {
            m_end.file = 0;
            m_end.line = 1;
            m_end.column = 1;
        }
        m_end.text.clear();
        m_end.kind = TokenKind::Punct;
    }

    bool run() {
        try {
            while (!atEnd()) topLevel();
        } catch (SyntaxError&) {
            return false;
        }
        copyAssignedGlobals();
        resolveSamplerTextures();
        resolveScripts();
        return true;
    }

private:
    // ---- tokens -------------------------------------------------------------------------
    bool atEnd() const { return m_pos >= m_tokens.size(); }
    const Token& peek(size_t k = 0) const {
        size_t i = m_pos + k;
        return i < m_tokens.size() ? m_tokens[i] : m_end;
    }
    const Token& at(size_t i) const { return i < m_tokens.size() ? m_tokens[i] : m_end; }
    bool is(std::string_view text, size_t k = 0) const {
        const Token& t = peek(k);
        return m_pos + k < m_tokens.size() && t.kind != TokenKind::String && t.text == text;
    }
    bool isIdent(size_t k = 0) const { return m_pos + k < m_tokens.size() && peek(k).kind == TokenKind::Identifier; }
    bool isWord(std::string_view w, size_t k = 0) const { return isIdent(k) && equalsIgnoreCase(peek(k).text, w); }
    const Token& next() {
        const Token& t = peek();
        if (!atEnd()) ++m_pos;
        return t;
    }
    SourceLocation loc(const Token& t) const { return m_source.location(t); }
    static std::string describe(const Token& t) {
        if (t.text.empty()) return "end of file";
        return fmt::format("'{}'", t.text);
    }
    [[noreturn]] void fail(const Token& t, const std::string& message) {
        m_diagnostics.error(loc(t), message);
        throw SyntaxError{};
    }
    void expect(std::string_view text, std::string_view context) {
        if (!is(text)) fail(peek(), fmt::format("expected '{}' {}, found {}", text, context, describe(peek())));
        next();
    }
    const Token& expectIdent(std::string_view what) {
        if (!isIdent()) fail(peek(), fmt::format("expected {}, found {}", what, describe(peek())));
        return next();
    }
    void error(const Token& t, const std::string& message) { m_diagnostics.error(loc(t), message); }
    void remove(size_t from, size_t to) {
        for (size_t i = from; i < to && i < m_tokens.size(); ++i) m_tokens[i].removed = true;
    }

    static bool isOpen(const Token& t) {
        return t.kind == TokenKind::Punct && (t.text == "(" || t.text == "[" || t.text == "{");
    }
    static bool isClose(const Token& t) {
        return t.kind == TokenKind::Punct && (t.text == ")" || t.text == "]" || t.text == "}");
    }

    // From an opening bracket at `i`, the index after its match.
    size_t skipBalanced(size_t i) {
        std::vector<size_t> open;
        for (; i < m_tokens.size(); ++i) {
            const Token& t = m_tokens[i];
            if (isOpen(t)) {
                open.push_back(i);
                if (open.size() > m_limits.maxNestingDepth)
                    fail(t, fmt::format("brackets nested too deeply (limit {})", m_limits.maxNestingDepth));
            } else if (isClose(t)) {
                if (open.empty()) fail(t, fmt::format("unexpected {}", describe(t)));
                char want = m_tokens[open.back()].text[0] == '(' ? ')' : m_tokens[open.back()].text[0] == '[' ? ']' : '}';
                if (t.text[0] != want)
                    fail(t, fmt::format("expected '{}' to close '{}' opened at line {}, found {}", want,
                                        m_tokens[open.back()].text, m_tokens[open.back()].line, describe(t)));
                open.pop_back();
                if (open.empty()) return i + 1;
            }
        }
        const Token& first = at(open.empty() ? m_tokens.size() : open.front());
        fail(first, fmt::format("unterminated {}", describe(first)));
    }

    // The index of the first `stop` token at bracket depth 0 from m_pos.
    size_t scanTo(std::initializer_list<std::string_view> stops) {
        size_t i = m_pos;
        while (i < m_tokens.size()) {
            const Token& t = m_tokens[i];
            if (t.kind == TokenKind::Punct)
                for (auto s : stops)
                    if (t.text == s) return i;
            if (isOpen(t)) {
                i = skipBalanced(i);
                continue;
            }
            if (isClose(t)) return i;  // the caller's closing bracket
            ++i;
        }
        return i;
    }

    // The `;` ending a state value (`Name = value;`), as an index; fails when it is missing.
    size_t valueEnd(const Token& stateToken) {
        size_t e = scanTo({";"});
        if (e >= m_tokens.size() || at(e).text != ";")
            fail(at(e), fmt::format("expected ';' after the value of '{}', found {}", stateToken.text, describe(at(e))));
        return e;
    }

    // Tokens as HLSL text ("NumLights", "float3(1, 0, 0)") for uniform shader arguments.
    std::string textOf(size_t b, size_t e) const {
        // Spaced as written: a space wherever the source had one (or a line break).
        std::string out;
        for (size_t i = b; i < e; ++i) {
            const Token& t = m_tokens[i];
            if (i > b) {
                const Token& prev = m_tokens[i - 1];
                bool adjacent = prev.file == t.file && prev.line == t.line && !t.generated &&
                                prev.column + prev.text.size() == t.column;
                if (!adjacent) out += ' ';
            }
            out += t.text;
        }
        return out;
    }

    // ---- constant expressions -----------------------------------------------------------
    bool evaluate(size_t b, size_t e, Constant& out, std::string& why) {
        m_whyToken = SIZE_MAX;
        size_t i = b;
        if (i >= e) {
            why = "expected a value";
            return false;
        }
        if (!evalOr(i, e, out, why)) return false;
        if (i != e) {
            why = fmt::format("unexpected {} in a constant", describe(m_tokens[i]));
            m_whyToken = i;
            return false;
        }
        return true;
    }
    bool tokIs(size_t i, size_t e, std::string_view text) const {
        return i < e && m_tokens[i].kind == TokenKind::Punct && m_tokens[i].text == text;
    }
    bool binary(Constant& a, const Constant& b, char op, std::string& why) {
        if (a.isString || b.isString) {
            why = "strings cannot be combined with operators";
            return false;
        }
        size_t n = std::max(a.values.size(), b.values.size());
        if (a.values.size() != b.values.size() && a.values.size() != 1 && b.values.size() != 1) {
            why = fmt::format("operands have {} and {} components", a.values.size(), b.values.size());
            return false;
        }
        std::vector<double> r(n);
        for (size_t k = 0; k < n; ++k) {
            double x = a.values[a.values.size() == 1 ? 0 : k], y = b.values[b.values.size() == 1 ? 0 : k];
            switch (op) {
                case '+': r[k] = x + y; break;
                case '-': r[k] = x - y; break;
                case '*': r[k] = x * y; break;
                case '/': r[k] = x / y; break;
                case '%': r[k] = std::fmod(x, y); break;
                case '|': r[k] = double(uint64_t(x) | uint64_t(y)); break;
                case '&': r[k] = double(uint64_t(x) & uint64_t(y)); break;
            }
        }
        a.values = std::move(r);
        return true;
    }
    bool evalOr(size_t& i, size_t e, Constant& out, std::string& why) {
        if (!evalAnd(i, e, out, why)) return false;
        while (tokIs(i, e, "|")) {
            ++i;
            Constant rhs;
            if (!evalAnd(i, e, rhs, why) || !binary(out, rhs, '|', why)) return false;
        }
        return true;
    }
    bool evalAnd(size_t& i, size_t e, Constant& out, std::string& why) {
        if (!evalAdd(i, e, out, why)) return false;
        while (tokIs(i, e, "&")) {
            ++i;
            Constant rhs;
            if (!evalAdd(i, e, rhs, why) || !binary(out, rhs, '&', why)) return false;
        }
        return true;
    }
    bool evalAdd(size_t& i, size_t e, Constant& out, std::string& why) {
        if (!evalMul(i, e, out, why)) return false;
        while (tokIs(i, e, "+") || tokIs(i, e, "-")) {
            char op = m_tokens[i++].text[0];
            Constant rhs;
            if (!evalMul(i, e, rhs, why) || !binary(out, rhs, op, why)) return false;
        }
        return true;
    }
    bool evalMul(size_t& i, size_t e, Constant& out, std::string& why) {
        if (!evalUnary(i, e, out, why)) return false;
        while (tokIs(i, e, "*") || tokIs(i, e, "/") || tokIs(i, e, "%")) {
            char op = m_tokens[i++].text[0];
            Constant rhs;
            if (!evalUnary(i, e, rhs, why) || !binary(out, rhs, op, why)) return false;
        }
        return true;
    }
    bool evalUnary(size_t& i, size_t e, Constant& out, std::string& why) {
        if (tokIs(i, e, "-") || tokIs(i, e, "+") || tokIs(i, e, "!") || tokIs(i, e, "~")) {
            char op = m_tokens[i++].text[0];
            if (!evalUnary(i, e, out, why)) return false;
            if (out.isString) {
                why = "strings cannot be negated";
                return false;
            }
            for (auto& v : out.values) {
                if (op == '-') v = -v;
                else if (op == '!') v = v == 0 ? 1 : 0;
                else if (op == '~') v = double(uint32_t(~uint32_t(v)));
            }
            return true;
        }
        return evalPrimary(i, e, out, why);
    }
    bool evalList(size_t& i, size_t e, std::string_view close, Constant& out, std::string& why) {
        // `{a, {b, c}, }` and constructor arguments: flattened, trailing comma allowed.
        for (;;) {
            if (tokIs(i, e, close)) {
                ++i;
                return true;
            }
            Constant item;
            if (!evalOr(i, e, item, why)) return false;
            if (item.isString) {
                why = "a string inside a numeric list";
                return false;
            }
            out.values.insert(out.values.end(), item.values.begin(), item.values.end());
            if (out.values.size() > uint64_t(m_limits.maxArraySize) * 16) {
                why = "too many values";
                return false;
            }
            if (tokIs(i, e, ",")) {
                ++i;
                continue;
            }
            if (tokIs(i, e, close)) continue;
            why = fmt::format("expected ',' or '{}', found {}", close, i < e ? describe(m_tokens[i]) : "the end of the value");
            m_whyToken = i;
            return false;
        }
    }
    bool evalPrimary(size_t& i, size_t e, Constant& out, std::string& why) {
        if (i >= e) {
            why = "expected a value";
            m_whyToken = i;
            return false;
        }
        const Token& t = m_tokens[i];
        if (t.kind == TokenKind::Number) {
            double v;
            if (!parseNumber(t.text, v)) {
                why = fmt::format("'{}' is not a number", t.text);
                m_whyToken = i;
                return false;
            }
            ++i;
            out.values = {v};
            return true;
        }
        if (t.kind == TokenKind::String) {
            out.isString = true;
            while (i < e && m_tokens[i].kind == TokenKind::String) {
                const std::string& s = m_tokens[i].text;
                out.text += unquote(s);
                ++i;
            }
            if (out.text.size() > m_limits.maxStringBytes) {
                why = fmt::format("string is longer than the limit of {} bytes", m_limits.maxStringBytes);
                return false;
            }
            return true;
        }
        if (t.kind == TokenKind::Punct && t.text == "(") {
            ++i;
            // A cast: (float)x, (int)2.5
            if (i + 1 < e && m_tokens[i].kind == TokenKind::Identifier && numericType(m_tokens[i].text) &&
                tokIs(i + 1, e, ")")) {
                bool toInt = numericType(m_tokens[i].text)->base != BaseType::Float &&
                             numericType(m_tokens[i].text)->base != BaseType::Half &&
                             numericType(m_tokens[i].text)->base != BaseType::Double;
                i += 2;
                if (!evalUnary(i, e, out, why)) return false;
                if (toInt)
                    for (auto& v : out.values) v = std::trunc(v);
                return true;
            }
            if (!evalOr(i, e, out, why)) return false;
            if (!tokIs(i, e, ")")) {
                why = "expected ')'";
                m_whyToken = i;
                return false;
            }
            ++i;
            return true;
        }
        if (t.kind == TokenKind::Punct && t.text == "{") {
            ++i;
            return evalList(i, e, "}", out, why);
        }
        if (t.kind == TokenKind::Identifier) {
            if (equalsIgnoreCase(t.text, "true") || equalsIgnoreCase(t.text, "false")) {
                out.values = {equalsIgnoreCase(t.text, "true") ? 1.0 : 0.0};
                ++i;
                return true;
            }
            if ((numericType(t.text) || t.text == "matrix" || t.text == "vector") && tokIs(i + 1, e, "(")) {
                i += 2;
                return evalList(i, e, ")", out, why);
            }
            if (isConstantIntrinsic(t.text) && tokIs(i + 1, e, "(")) return evalIntrinsicCall(i, e, out, why);
            auto c = m_constants.find(t.text);
            if (c != m_constants.end()) {
                out = c->second;
                ++i;
                if (tokIs(i, e, "[") && c->second.arraySize > 0 && !c->second.isString) {
                    // `Indices[ShaderIndex]`: one element of a constant array.
                    ++i;
                    Constant index;
                    if (!evalOr(i, e, index, why)) return false;
                    if (!tokIs(i, e, "]") || index.values.size() != 1) {
                        why = "expected one index and ']'";
                        m_whyToken = i;
                        return false;
                    }
                    ++i;
                    const size_t width = c->second.values.size() / c->second.arraySize;
                    const double k = index.values[0];
                    if (!(k >= 0 && k < double(c->second.arraySize)) || k != std::floor(k) || width == 0) {
                        why = fmt::format("index {} is outside '{}' ({} elements)", k, t.text, c->second.arraySize);
                        return false;
                    }
                    out.values.assign(c->second.values.begin() + size_t(k) * width,
                                      c->second.values.begin() + (size_t(k) + 1) * width);
                    out.arraySize = 0;
                }
                return true;
            }
            why = fmt::format("'{}' is not a constant", t.text);
            m_whyToken = i;
            return false;
        }
        why = fmt::format("unexpected {} in a constant", describe(t));
        m_whyToken = i;
        return false;
    }
    // `name(a, b, ...)` with `i` at the name: each argument evaluated on its own.
    bool evalIntrinsicCall(size_t& i, size_t e, Constant& out, std::string& why) {
        const size_t nameAt = i;
        const std::string& name = m_tokens[i].text;
        i += 2;
        std::vector<std::vector<double>> args;
        while (!tokIs(i, e, ")")) {
            Constant arg;
            if (!evalOr(i, e, arg, why)) return false;
            if (arg.isString) {
                why = fmt::format("a string passed to '{}'", name);
                return false;
            }
            args.push_back(std::move(arg.values));
            if (tokIs(i, e, ",")) ++i;
            else if (!tokIs(i, e, ")")) {
                why = fmt::format("expected ',' or ')' in the call of '{}'", name);
                m_whyToken = i;
                return false;
            }
        }
        ++i;
        if (!evaluateIntrinsic(name, args, out.values, why)) {
            m_whyToken = nameAt;
            return false;
        }
        return true;
    }
    static std::string unquote(const std::string& s) {
        std::string out;
        size_t b = s.find('"');
        if (b == std::string::npos) return s;
        for (size_t i = b + 1; i + 1 < s.size(); ++i) {
            char c = s[i];
            if (c == '\\' && i + 2 < s.size()) {
                char n = s[++i];
                switch (n) {
                    case 'n': out += '\n'; break;
                    case 't': out += '\t'; break;
                    case 'r': out += '\r'; break;
                    case '0': out += '\0'; break;
                    default: out += n; break;
                }
                continue;
            }
            out += c;
        }
        return out;
    }

    // ---- types --------------------------------------------------------------------------
    void skipTemplateArgs() {
        // Texture2D<float4>, vector<float, 3>, Texture2D<vector<float, 4>>
        int depth = 0;
        do {
            if (atEnd()) fail(peek(), "unterminated template argument list");
            const Token& t = next();
            if (t.text == "<") ++depth;
            else if (t.text == ">") --depth;
            else if (t.text == ">>") depth -= 2;
        } while (depth > 0);
    }

    bool parseType(TypeRef& out) {
        if (!isIdent()) return false;
        const std::string& w = peek().text;
        if (auto vt = numericType(w)) {
            next();
            out.kind = DeclKind::Numeric;
            out.type = *vt;
            return true;
        }
        if (w == "unsigned") {
            next();
            if (isWord("int")) next();
            out.kind = DeclKind::Numeric;
            out.type = ValueType{BaseType::UInt};
            return true;
        }
        if (w == "matrix" || w == "vector") {
            bool matrix = w == "matrix";
            next();
            out.kind = DeclKind::Numeric;
            out.type = ValueType{BaseType::Float, uint8_t(matrix ? 4 : 1), 4};
            if (is("<")) {
                size_t start = m_pos;
                next();
                auto base = isIdent() ? numericType(peek().text) : std::nullopt;
                if (!base) fail(peek(), fmt::format("expected a scalar type in {}<...>", w));
                next();
                out.type.base = base->base;
                auto dim = [&]() -> uint8_t {
                    expect(",", fmt::format("in {}<...>", w));
                    double v;
                    if (peek().kind != TokenKind::Number || !parseNumber(peek().text, v) || v < 1 || v > 4)
                        fail(peek(), fmt::format("expected a size 1..4 in {}<...>, found {}", w, describe(peek())));
                    next();
                    return uint8_t(v);
                };
                if (matrix) {
                    out.type.rows = dim();
                    out.type.columns = dim();
                } else {
                    out.type.columns = dim();
                }
                if (is(">>")) fail(peek(), "expected '>'");
                expect(">", fmt::format("to close {}<...>", w));
                (void)start;
            }
            return true;
        }
        if (equalsIgnoreCase(w, "string")) {
            next();
            out.kind = DeclKind::String;
            out.type = ValueType{BaseType::String};
            return true;
        }
        static const std::pair<std::string_view, TextureKind> textures9[] = {
            {"texture", TextureKind::Unspecified}, {"texture1D", TextureKind::Texture1D},
            {"texture2D", TextureKind::Texture2D}, {"texture3D", TextureKind::Texture3D},
            {"textureCUBE", TextureKind::TextureCube},
        };
        static const std::pair<std::string_view, TextureKind> textures10[] = {
            {"Texture1D", TextureKind::Texture1D},           {"Texture2D", TextureKind::Texture2D},
            {"Texture3D", TextureKind::Texture3D},           {"TextureCube", TextureKind::TextureCube},
            {"Texture2DArray", TextureKind::Texture2DArray}, {"Texture1DArray", TextureKind::Texture1D},
            {"TextureCubeArray", TextureKind::TextureCube},  {"Texture2DMS", TextureKind::Texture2D},
            {"Texture2DMSArray", TextureKind::Texture2DArray},
        };
        static const std::pair<std::string_view, TextureKind> samplers9[] = {
            {"sampler", TextureKind::Unspecified},   {"sampler1D", TextureKind::Texture1D},
            {"sampler2D", TextureKind::Texture2D},   {"sampler3D", TextureKind::Texture3D},
            {"samplerCUBE", TextureKind::TextureCube},
        };
        for (auto [name, kind] : textures10) {
            if (w == name) {
                next();
                if (is("<")) skipTemplateArgs();
                out.kind = DeclKind::Texture10;
                out.type = ValueType{BaseType::Texture};
                out.type.textureKind = kind;
                return true;
            }
        }
        // D3D9 effect keywords are case-insensitive (XNA writes `Texture`, `Sampler`).
        for (auto [name, kind] : textures9) {
            if (equalsIgnoreCase(w, name) && !(w[0] == 'T' && w.size() > 7)) {
                const size_t keyword = m_pos;
                next();
                // `texture2D tex;` read with `tex.SampleLevel(...)` is a D3D10 texture object in
                // the lower-case spelling fxc also takes: glslang needs the D3D10 spelling.
                if (kind != TextureKind::Unspecified && isIdent() && usedAsObject(peek().text)) {
                    for (auto [name10, kind10] : textures10)
                        if (kind10 == kind) {
                            m_tokens[keyword].text = std::string(name10);
                            break;
                        }
                    out.kind = DeclKind::Texture10;
                    out.type = ValueType{BaseType::Texture};
                    out.type.textureKind = kind;
                    return true;
                }
                out.kind = DeclKind::Texture9;
                out.type = ValueType{BaseType::Texture};
                out.type.textureKind = kind;
                return true;
            }
        }
        for (auto [name, kind] : samplers9) {
            if (equalsIgnoreCase(w, name)) {
                next();
                out.kind = DeclKind::Sampler9;
                out.type = ValueType{BaseType::Sampler};
                out.type.textureKind = kind;
                return true;
            }
        }
        if (w == "SamplerState" || w == "SamplerComparisonState") {
            next();
            out.kind = DeclKind::Sampler10;
            out.type = ValueType{BaseType::Sampler};
            return true;
        }
        if (w == "BlendState" || w == "DepthStencilState" || w == "RasterizerState") {
            next();
            out.kind = w == "BlendState" ? DeclKind::BlendState
                       : w == "DepthStencilState" ? DeclKind::DepthStencilState : DeclKind::RasterizerState;
            return true;
        }
        if (auto stage = shaderStageOf(w)) {
            next();
            out.kind = DeclKind::Shader;
            out.stage = *stage;
            return true;
        }
        if (w == "void") {
            next();
            out.kind = DeclKind::Void;
            return true;
        }
        if (m_structs.count(w)) {
            next();
            out.kind = DeclKind::Struct;
            out.type = ValueType{BaseType::Struct};
            return true;
        }
        auto alias = m_typedefs.find(w);
        if (alias != m_typedefs.end()) {
            next();
            out = alias->second;
            return true;
        }
        if (w == "struct" && isIdent(1)) {
            next();
            next();
            out.kind = DeclKind::Struct;
            out.type = ValueType{BaseType::Struct};
            return true;
        }
        static const std::string_view others[] = {
            "Buffer", "StructuredBuffer", "RWStructuredBuffer", "ByteAddressBuffer", "RWByteAddressBuffer",
            "RWBuffer", "RWTexture1D", "RWTexture2D", "RWTexture3D", "RWTexture1DArray", "RWTexture2DArray",
            "AppendStructuredBuffer", "ConsumeStructuredBuffer", "ConstantBuffer",
        };
        for (auto o : others) {
            if (w == o) {
                next();
                if (is("<")) skipTemplateArgs();
                out.kind = DeclKind::Other;
                return true;
            }
        }
        return false;
    }

    static std::optional<ShaderStage> shaderStageOf(std::string_view w) {
        static const std::pair<std::string_view, ShaderStage> stages[] = {
            {"VertexShader", ShaderStage::Vertex}, {"PixelShader", ShaderStage::Pixel},
            {"GeometryShader", ShaderStage::Geometry}, {"HullShader", ShaderStage::Hull},
            {"DomainShader", ShaderStage::Domain}, {"ComputeShader", ShaderStage::Compute},
        };
        for (auto [name, stage] : stages)
            if (equalsIgnoreCase(w, name)) return stage;
        return std::nullopt;
    }

    // ---- names --------------------------------------------------------------------------
    bool declareGlobal(const Token& nameToken) {
        auto [it, fresh] = m_globals.emplace(nameToken.text, loc(nameToken));
        if (!fresh) {
            const auto& first = it->second;
            error(nameToken, fmt::format("'{}' is already declared at {}:{}:{}", nameToken.text, first.file,
                                         first.line, first.column));
            return false;
        }
        if (m_globals.size() > m_limits.maxParameters)
            fail(nameToken, fmt::format("more than {} global declarations (limit)", m_limits.maxParameters));
        return true;
    }

    // ---- top level ----------------------------------------------------------------------
    void topLevel() {
        const Token& t = peek();
        if (t.kind == TokenKind::Pragma || is(";")) {
            next();
            return;
        }
        if (isWord("technique") || isWord("technique10") || isWord("technique11")) {
            size_t start = m_pos;
            parseTechnique();
            remove(start, m_pos);
            return;
        }
        if (isWord("fxgroup") && isIdent(1)) {
            // FX11 groups techniques (`fxgroup g0 { technique11 T { ... } }`); the model has one
            // list, in file order.
            size_t start = m_pos;
            next();
            next();
            if (is("<")) {
                std::vector<Annotation> ignored;
                parseAnnotations(ignored, at(start + 1).text);
            }
            if (!is("{")) fail(peek(), fmt::format("expected '{{' after fxgroup '{}'", at(start + 1).text));
            next();
            while (!atEnd() && !is("}")) {
                if (is(";")) next();
                else if (isWord("technique") || isWord("technique10") || isWord("technique11")) parseTechnique();
                else fail(peek(), fmt::format("expected a technique in fxgroup '{}', found {}", at(start + 1).text,
                                              describe(peek())));
            }
            if (atEnd()) fail(at(start), fmt::format("unterminated fxgroup '{}'", at(start + 1).text));
            next();
            remove(start, m_pos);
            return;
        }
        if (is("struct") && isIdent(1) && is("{", 2)) {
            next();
            m_structs.insert(next().text);
            m_pos = skipBalanced(m_pos);
            if (is(";")) next();
            return;
        }
        if (is("typedef")) {
            parseTypedef();
            return;
        }
        if (is("[")) {  // [numthreads(...)], [maxvertexcount(...)] before a function
            m_pos = skipBalanced(m_pos);
            return;
        }
        if (is("interface") || is("class") || is("namespace")) {
            while (!atEnd() && !is("{")) next();
            if (!atEnd()) m_pos = skipBalanced(m_pos);
            if (is(";")) next();
            return;
        }
        parseDeclaration("");
    }

    void parseTypedef() {
        next();
        while (isWord("const") || isWord("row_major") || isWord("column_major")) next();
        TypeRef type;
        bool known = parseType(type);
        if (!known) next();
        if (isIdent() && known) m_typedefs[peek().text] = type;
        while (!atEnd() && !is(";")) next();
        expect(";", "after typedef");
    }

    void parseCBuffer() {
        next();  // cbuffer / tbuffer
        const Token& name = expectIdent("a constant buffer name");
        while (!atEnd() && !is("{")) {
            if (is(";")) fail(peek(), "expected '{' after the constant buffer name");
            next();
        }
        expect("{", fmt::format("to open constant buffer '{}'", name.text));
        while (!is("}")) {
            if (atEnd()) fail(name, fmt::format("unterminated constant buffer '{}'", name.text));
            if (is(";")) {
                next();
                continue;
            }
            parseDeclaration(name.text);
        }
        next();
        if (is(";")) next();
    }

    struct Modifiers {
        bool isStatic = false, isConst = false, isShared = false, isUniform = false, isExtern = false;
        bool isGroupShared = false;
        size_t constToken = SIZE_MAX;  // the `const` keyword's token
    };

    void parseDeclaration(const std::string& cbuffer) {
        size_t start = m_pos;
        Modifiers mods;
        static const std::string_view modifiers[] = {
            "uniform", "extern", "shared", "static", "const", "volatile", "row_major", "column_major",
            "precise", "groupshared", "nointerpolation", "linear", "centroid", "noperspective", "sample",
            "inline", "snorm", "unorm", "export", "globallycoherent", "in", "out", "inout",
        };
        for (;;) {
            if (!isIdent()) break;
            bool matched = false;
            for (auto m : modifiers) {
                if (peek().text == m) {
                    matched = true;
                    break;
                }
            }
            if (!matched) break;
            const std::string& w = peek().text;
            if (w == "static") mods.isStatic = true;
            if (w == "const") {
                mods.isConst = true;
                mods.constToken = m_pos;
            }
            if (w == "uniform") mods.isUniform = true;
            if (w == "extern") mods.isExtern = true;
            if (w == "groupshared") mods.isGroupShared = true;
            if (w == "shared") {
                // Effect pools' `shared` means nothing to one effect; glslang must not see it.
                mods.isShared = true;
                m_tokens[m_pos].removed = true;
            }
            next();
        }
        if (isWord("cbuffer") || isWord("tbuffer")) {
            parseCBuffer();
            return;
        }
        TypeRef type;
        const size_t typeBegin = m_pos;
        if (!parseType(type)) {
            if (isIdent() && isIdent(1)) {
                next();  // a type we do not model (HLSL will judge it)
                type.kind = DeclKind::Other;
            } else if (isIdent() && is("(", 1)) {
                fail(peek(), fmt::format("expected a type before '{}'", peek().text));
            } else {
                fail(peek(), fmt::format("expected a declaration, found {}", describe(peek())));
            }
        }
        if (type.kind == DeclKind::BlendState || type.kind == DeclKind::DepthStencilState ||
            type.kind == DeclKind::RasterizerState) {
            parseStateBlock(type, start);
            return;
        }
        if (isIdent() && is("(", 1)) {
            skipFunction();
            return;
        }
        bool removeWhole = type.kind == DeclKind::Texture9 || type.kind == DeclKind::Sampler9 ||
                           type.kind == DeclKind::String || type.kind == DeclKind::Shader;
        const size_t typeEnd = m_pos;
        // Numeric globals the code may assign (fxc allows it): kept to copy into statics.
        const bool copyable = (type.kind == DeclKind::Numeric || type.kind == DeclKind::Struct) && cbuffer.empty() && !mods.isStatic && !mods.isConst &&
                              !mods.isGroupShared;
        std::vector<std::string> declared;
        for (;;) {
            const size_t nameIndex = m_pos;
            parseDeclarator(type, mods, cbuffer);
            if (copyable) {
                m_uniformCopies[at(nameIndex).text] = {nameIndex, typeBegin, typeEnd, 0};
                m_copyableNames.insert(at(nameIndex).text);
                declared.push_back(at(nameIndex).text);
            }
            if (is(",")) {
                next();
                continue;
            }
            break;
        }
        expect(";", "after a declaration");
        for (const auto& name : declared) m_uniformCopies[name].statementEnd = m_pos - 1;
        if (removeWhole) remove(start, m_pos);
    }

    // A global the code assigns keeps its uniform under another name and the code reads a
    // static copy of it (parse/hlsl_compat.h).
    struct UniformCopy {
        size_t nameIndex, typeBegin, typeEnd, statementEnd;
    };
    std::map<std::string, UniformCopy> m_uniformCopies;
    std::set<std::string> m_copyableNames, m_assignedGlobals;

    std::string tokenText(size_t b, size_t e) const {
        std::string out;
        for (size_t k = b; k < e && k < m_tokens.size(); ++k)
            if (!m_tokens[k].removed) out += (out.empty() ? "" : " ") + m_tokens[k].text;
        return out;
    }

    void copyAssignedGlobals() {
        for (const auto& name : m_assignedGlobals) {
            auto c = m_uniformCopies.find(name);
            if (c == m_uniformCopies.end() || c->second.statementEnd == 0) continue;
            const UniformCopy& u = c->second;
            size_t k = u.nameIndex + 1;
            while (k < m_tokens.size() && m_tokens[k].text == "[") {
                size_t close = skipBalanced(k);
                k = close;
            }
            const std::string arrays = tokenText(u.nameIndex + 1, k);
            const std::string uniform = name + std::string(HlslSource::kUniformCopySuffix);
            m_tokens[u.nameIndex].text = uniform;
            m_tokens[u.nameIndex].generated = true;  // its line is no longer laid out column for column
            Token& end = m_tokens[u.statementEnd];
            end.text += " static " + tokenText(u.typeBegin, u.typeEnd) + " " + name + arrays + " = " + uniform + ";";
            end.generated = true;
        }
    }

    void skipFunction() {
        next();  // name
        m_pos = skipBalanced(m_pos);
        while (!atEnd() && !is("{") && !is(";")) {
            if (isOpen(peek())) m_pos = skipBalanced(m_pos);
            else next();
        }
        if (is(";")) {
            next();
            return;
        }
        if (atEnd()) fail(peek(), "expected a function body");
        const size_t body = m_pos;
        m_pos = skipBalanced(m_pos);
        hoistLeakedLoopVariables(m_tokens, body, m_pos);
        expandArrayCasts(m_tokens, body, m_pos);
        expandMatrixSwizzles(m_tokens, body, m_pos);
        groupFlatInitializers(m_tokens, body, m_pos);
        findAssignedGlobals(m_tokens, body, m_pos, m_copyableNames, m_assignedGlobals);
    }

    // glslang folds no `static const` into an array size (`float W[Radius + 1]` fails), so an
    // evaluated size is written as its number, at the first token's column (the rest become
    // spaces, so every column after it stays).
    void foldToNumber(size_t b, size_t e, uint64_t value) {
        if (e == b + 1 && m_tokens[b].kind == TokenKind::Number) return;
        if (b >= e || m_tokens[b].generated) return;
        m_tokens[b].kind = TokenKind::Number;
        m_tokens[b].text = std::to_string(value);
        for (size_t k = b + 1; k < e; ++k) m_tokens[k].removed = true;
    }

    // `name.Method(` anywhere in the effect: the name is used as a D3D10 object.
    bool usedAsObject(const std::string& name) {
        if (!m_objectNames) {  // one pass over the effect, the first time it is asked
            m_objectNames.emplace();
            for (size_t i = 0; i + 3 < m_tokens.size(); ++i)
                if (m_tokens[i].kind == TokenKind::Identifier && m_tokens[i + 1].text == "." &&
                    m_tokens[i + 2].kind == TokenKind::Identifier && m_tokens[i + 3].text == "(")
                    m_objectNames->insert(m_tokens[i].text);
        }
        return m_objectNames->count(name) != 0;
    }
    std::optional<std::set<std::string>> m_objectNames;  // names written as `name.Method(`

    uint32_t parseArraySize(const Token& nameToken) {
        // `[N]` (N a constant expression); `[]` is sized by the initializer (returns 0).
        uint32_t total = 1;
        bool any = false, unsized = false;
        while (is("[")) {
            next();
            if (is("]")) {
                next();
                unsized = true;
                continue;
            }
            size_t b = m_pos, e = scanTo({"]"});
            Constant c;
            std::string why;
            if (!evaluate(b, e, c, why) || c.values.size() != 1 || c.values[0] < 1 ||
                c.values[0] != std::floor(c.values[0]))
                fail(at(b), fmt::format("array size of '{}' must be a positive integer constant{}", nameToken.text,
                                        why.empty() ? "" : " (" + why + ")"));
            if (c.values[0] > m_limits.maxArraySize || double(total) * c.values[0] > m_limits.maxArraySize)
                fail(at(b), fmt::format("array '{}' has more than {} elements (limit)", nameToken.text,
                                        m_limits.maxArraySize));
            total *= uint32_t(c.values[0]);
            any = true;
            foldToNumber(b, e, uint64_t(c.values[0]));
            m_pos = e;
            expect("]", "after the array size");
        }
        if (unsized) return UINT32_MAX;
        return any ? total : 0;
    }

    void parseDeclarator(const TypeRef& type, const Modifiers& mods, const std::string& cbuffer) {
        const Token& nameToken = expectIdent("a name");
        ValueType vt = type.type;
        uint32_t arraySize = parseArraySize(nameToken);
        bool unsized = arraySize == UINT32_MAX;
        vt.arraySize = unsized ? 0 : arraySize;
        std::string semantic;
        while (is(":")) {
            next();
            if (is("register") || is("packoffset")) {
                const size_t colon = m_pos - 1;
                next();
                if (!is("(")) fail(peek(), "expected '(' after register/packoffset");
                const size_t open = m_pos;
                m_pos = skipBalanced(m_pos);
                // `register(vs, c0)` binds per shader profile (XNA's macros): fxrt assigns
                // bindings itself and glslang warns about every one of them.
                for (size_t k = open + 1; k + 1 < m_pos; ++k)
                    if (at(k).text == ",") {
                        remove(colon, m_pos);
                        break;
                    }
            } else {
                semantic = expectIdent("a semantic").text;
            }
        }
        std::vector<Annotation> annotations;
        if (is("<")) {
            size_t a = m_pos;
            parseAnnotations(annotations, nameToken.text);
            remove(a, m_pos);
        }
        size_t initStart = m_pos, initEnd = m_pos;
        bool hasInit = false;
        if (is("=")) {
            hasInit = true;
            next();
            initEnd = scanTo({",", ";"});
        }
        // fxc makes a global `const` that the application sets a uniform like any other: XNA's
        // `uniform const float4x4 World : register(vs, c20);`, or one without a value. glslang
        // would make it a compile-time zero, so the keyword goes from the HLSL it sees.
        const bool setByTheApplication = mods.isConst && !mods.isStatic && cbuffer.empty() && (mods.isUniform || !hasInit);
        if (setByTheApplication && mods.constToken < m_tokens.size()) m_tokens[mods.constToken].removed = true;
        bool isParameter =
            !mods.isStatic && !(mods.isConst && cbuffer.empty() && !setByTheApplication) && !mods.isGroupShared;

        switch (type.kind) {
            case DeclKind::Numeric:
            case DeclKind::String: {
                Constant value;
                std::string why;
                bool haveValue = hasInit && evaluate(initStart + 1, initEnd, value, why);
                if (!isParameter && type.kind == DeclKind::Numeric) {
                    // static/const globals stay HLSL; their values serve later constant expressions.
                    if (haveValue && !value.isString) {
                        if (vt.arraySize > 0 && value.values.size() % vt.arraySize == 0) value.arraySize = vt.arraySize;
                        m_constants[nameToken.text] = value;
                    }
                    if (hasInit && &nameToken > &m_tokens.front())
                        groupFlatInitializers(m_tokens, size_t(&nameToken - &m_tokens.front()) - 1, initEnd);
                    declareGlobal(nameToken);
                    break;
                }
                ParameterDesc p;
                p.name = nameToken.text;
                p.semantic = semantic;
                p.annotations = std::move(annotations);
                p.shared = mods.isShared;
                p.constantBuffer = cbuffer;
                p.location = loc(nameToken);
                if (hasInit) {
                    if (!haveValue) {
                        const Token& where = m_whyToken < m_tokens.size() && m_whyToken > initStart ? at(m_whyToken) : at(initStart + 1);
                        error(where, fmt::format("cannot evaluate the default value of '{}': {}", p.name, why));
                    } else if (!assignDefault(p, vt, value, unsized, nameToken)) {
                        // reported
                    }
                    remove(initStart, initEnd);
                }
                if (unsized && !p.defaultValue) {
                    error(nameToken, fmt::format("array '{}' has no size and no initializer", p.name));
                }
                p.type = p.defaultValue ? p.defaultValue->type : vt;
                if (semanticIs(p.semantic, "STANDARDSGLOBAL")) m_effect.annotations = p.annotations;
                if (declareGlobal(nameToken)) m_effect.parameters.push_back(std::move(p));
                break;
            }
            case DeclKind::Texture9:
            case DeclKind::Texture10: {
                TextureDesc t;
                t.name = nameToken.text;
                t.kind = type.type.textureKind;
                t.semantic = semantic;
                t.annotations = std::move(annotations);
                t.location = loc(nameToken);
                if (hasInit && type.kind == DeclKind::Texture10) remove(initStart, initEnd);
                describeTexture(t, nameToken);
                if (declareGlobal(nameToken)) m_effect.textures.push_back(std::move(t));
                break;
            }
            case DeclKind::Sampler9:
            case DeclKind::Sampler10: {
                SamplerDesc s;
                s.name = nameToken.text;
                s.kind = type.type.textureKind;
                s.d3d10SamplerState = type.kind == DeclKind::Sampler10;
                s.annotations = std::move(annotations);
                s.location = loc(nameToken);
                size_t bodyStart = m_pos;
                if (vt.arraySize > 0 || unsized) {
                    error(nameToken, fmt::format("sampler arrays ('{}') are not supported", s.name));
                    if (hasInit) m_pos = initEnd;
                } else if (hasInit) {
                    m_pos = initStart + 1;
                    if (!isWord("sampler_state"))
                        fail(peek(), fmt::format("expected 'sampler_state {{ ... }}' to initialize sampler '{}', found {}",
                                                 s.name, describe(peek())));
                    next();
                    parseSamplerBody(s);
                    if (m_pos != initEnd) fail(peek(), fmt::format("expected ';' after sampler '{}'", s.name));
                    if (s.d3d10SamplerState) remove(initStart, m_pos);
                } else if (is("{") && s.d3d10SamplerState) {
                    parseSamplerBody(s);
                    remove(bodyStart, m_pos);
                }
                if (declareGlobal(nameToken)) {
                    m_effect.samplers.push_back(std::move(s));
                    for (auto& pending : m_pendingTextures)
                        if (pending.sampler == kNoIndex) pending.sampler = uint32_t(m_effect.samplers.size() - 1);
                } else {
                    std::erase_if(m_pendingTextures, [](const PendingTexture& p) { return p.sampler == kNoIndex; });
                }
                break;
            }
            case DeclKind::Shader: {
                ShaderVariable var;
                var.location = loc(nameToken);
                var.isArray = vt.arraySize > 0 || unsized;
                if (!hasInit) {
                    ShaderValue v;
                    v.desc.stage = type.stage;
                    v.desc.kind = ShaderSourceKind::Null;
                    var.elements.push_back(v);
                } else if (var.isArray) {
                    size_t b = initStart + 1;
                    if (!(at(b).text == "{")) fail(at(b), fmt::format("expected '{{' to initialize shader array '{}'", nameToken.text));
                    size_t close = skipBalanced(b) - 1;
                    size_t i = b + 1;
                    while (i < close) {
                        size_t save = m_pos;
                        m_pos = i;
                        size_t e = scanTo({","});
                        if (e > close) e = close;
                        m_pos = save;
                        if (e > i) var.elements.push_back(parseShaderRange(type.stage, i, e));
                        i = e + 1;
                    }
                    if (vt.arraySize > 0 && var.elements.size() != vt.arraySize)
                        error(nameToken, fmt::format("shader array '{}' has {} elements, its initializer {}",
                                                     nameToken.text, vt.arraySize, var.elements.size()));
                } else {
                    var.elements.push_back(parseShaderRange(type.stage, initStart + 1, initEnd));
                }
                if (declareGlobal(nameToken)) m_shaderVars[nameToken.text] = std::move(var);
                break;
            }
            case DeclKind::Struct:
            case DeclKind::Other: {
                if (type.kind == DeclKind::Struct && isParameter) {
                    ParameterDesc p;
                    p.name = nameToken.text;
                    p.type = vt;
                    p.semantic = semantic;
                    p.annotations = std::move(annotations);
                    p.shared = mods.isShared;
                    p.constantBuffer = cbuffer;
                    p.location = loc(nameToken);
                    if (declareGlobal(nameToken)) m_effect.parameters.push_back(std::move(p));
                } else {
                    declareGlobal(nameToken);
                }
                break;
            }
            case DeclKind::Void:
                error(nameToken, fmt::format("variable '{}' declared void", nameToken.text));
                break;
            default: break;
        }
        m_pos = std::max(m_pos, initEnd);
    }

    static bool semanticIs(const std::string& semantic, std::string_view name) {
        return equalsIgnoreCase(semantic, name);
    }

    bool assignDefault(ParameterDesc& p, ValueType vt, const Constant& value, bool unsized, const Token& nameToken) {
        Value v;
        v.type = vt;
        if (vt.base == BaseType::String) {
            if (!value.isString) {
                error(nameToken, fmt::format("default value of string '{}' must be a string", p.name));
                return false;
            }
            v.text = value.text;
            p.defaultValue = std::move(v);
            return true;
        }
        if (value.isString) {
            error(nameToken, fmt::format("default value of '{}' is a string, its type is {}", p.name, typeName(vt)));
            return false;
        }
        uint32_t element = uint32_t(vt.rows) * vt.columns;
        if (unsized) {
            if (value.values.size() % element != 0 || value.values.empty()) {
                error(nameToken, fmt::format("initializer of '{}' has {} values, not a multiple of {}", p.name,
                                             value.values.size(), element));
                return false;
            }
            v.type.arraySize = uint32_t(value.values.size() / element);
        }
        size_t want = v.type.componentCount();
        v.numbers = value.values;
        if (v.numbers.size() == 1 && want > 1) v.numbers.assign(want, v.numbers[0]);
        if (v.numbers.size() != want) {
            error(nameToken, fmt::format("default value of '{}' has {} values, its type {}{} needs {}", p.name,
                                         value.values.size(), typeName(vt),
                                         vt.arraySize ? fmt::format("[{}]", vt.arraySize) : "", want));
            return false;
        }
        if (vt.base == BaseType::Bool)
            for (auto& n : v.numbers) n = n != 0 ? 1 : 0;
        p.defaultValue = std::move(v);
        return true;
    }

    // ---- annotations --------------------------------------------------------------------
    void parseAnnotations(std::vector<Annotation>& out, const std::string& owner) {
        const Token& open = next();  // <
        while (!is(">")) {
            if (atEnd()) fail(open, fmt::format("unterminated annotations of '{}'", owner));
            if (is(";")) {
                next();
                continue;
            }
            if (is(">>")) fail(peek(), "expected '>' to close the annotations");
            TypeRef type;
            const Token& typeToken = peek();
            if (!parseType(type) || !(type.kind == DeclKind::Numeric || type.kind == DeclKind::String ||
                                      type.kind == DeclKind::Texture9 || type.kind == DeclKind::Texture10))
                fail(typeToken, fmt::format("expected an annotation type (string, bool, int, float, float4, ...), found {}",
                                            describe(typeToken)));
            const Token& name = expectIdent("an annotation name");
            uint32_t arraySize = parseArraySize(name);
            Annotation a;
            a.name = name.text;
            a.location = loc(name);
            a.value.type = type.type;
            if (arraySize != UINT32_MAX) a.value.type.arraySize = arraySize;
            expect("=", fmt::format("after annotation '{}'", a.name));
            size_t b = m_pos;
            size_t e = scanTo({";", ">"});
            if (type.kind == DeclKind::Texture9 || type.kind == DeclKind::Texture10) {
                // `texture t = <T>;` inside annotations: the name only
                std::string text;
                for (size_t i = b; i < e; ++i)
                    if (m_tokens[i].kind == TokenKind::Identifier) text = m_tokens[i].text;
                a.value.text = text;
            } else {
                Constant c;
                std::string why;
                if (!evaluate(b, e, c, why))
                    fail(at(m_whyToken < e && m_whyToken >= b ? m_whyToken : b),
                         fmt::format("cannot evaluate annotation '{}': {}", a.name, why));
                if (type.kind == DeclKind::String) {
                    if (!c.isString) fail(at(b), fmt::format("annotation '{}' is a string, its value is not", a.name));
                    a.value.text = c.text;
                } else {
                    if (c.isString)
                        fail(at(b), fmt::format("annotation '{}' has type {}, its value is a string", a.name,
                                                typeName(type.type)));
                    if (arraySize == UINT32_MAX) {
                        uint32_t element = uint32_t(type.type.rows) * type.type.columns;
                        a.value.type.arraySize = uint32_t(c.values.size() / std::max<uint32_t>(element, 1));
                    }
                    size_t want = a.value.type.componentCount();
                    if (c.values.size() == 1 && want > 1) c.values.assign(want, c.values[0]);
                    if (c.values.size() != want)
                        fail(at(b), fmt::format("annotation '{}' of type {} needs {} values, found {}", a.name,
                                                typeName(type.type), want, c.values.size()));
                    a.value.numbers = std::move(c.values);
                }
            }
            m_pos = e;
            if (out.size() >= m_limits.maxAnnotationsPerItem)
                fail(name, fmt::format("more than {} annotations on '{}' (limit)", m_limits.maxAnnotationsPerItem, owner));
            out.push_back(std::move(a));
            if (is(";")) next();
            else if (!is(">")) fail(peek(), fmt::format("expected ';' after annotation, found {}", describe(peek())));
        }
        next();  // >
    }

    // ---- textures -----------------------------------------------------------------------
    const Annotation* stringAnnotation(const std::vector<Annotation>& list, std::string_view name) {
        const Annotation* a = findAnnotation(list, name);
        return a && a->value.type.base == BaseType::String ? a : nullptr;
    }
    const Annotation* numberAnnotation(const std::vector<Annotation>& list, std::string_view name) {
        const Annotation* a = findAnnotation(list, name);
        return a && a->value.type.base != BaseType::String && !a->value.numbers.empty() ? a : nullptr;
    }

    void describeTexture(TextureDesc& t, const Token& nameToken) {
        for (auto key : {"ResourceName", "ResourceFile", "name", "File"}) {
            if (const Annotation* a = stringAnnotation(t.annotations, key)) {
                if (a->value.text.empty()) continue;
                t.resourceFile = a->value.text;
                checkAssetPath(t.resourceFile, a->location);
                break;
            }
        }
        for (auto key : {"ResourceType", "type", "TextureType"}) {
            if (const Annotation* a = stringAnnotation(t.annotations, key)) {
                const std::string& v = a->value.text;
                TextureKind k = TextureKind::Unspecified;
                if (equalsIgnoreCase(v, "2D")) k = TextureKind::Texture2D;
                else if (equalsIgnoreCase(v, "3D") || equalsIgnoreCase(v, "VOLUME")) k = TextureKind::Texture3D;
                else if (equalsIgnoreCase(v, "CUBE")) k = TextureKind::TextureCube;
                else if (equalsIgnoreCase(v, "1D")) k = TextureKind::Texture1D;
                else if (equalsIgnoreCase(v, "2DArray")) k = TextureKind::Texture2DArray;
                else continue;
                if (t.kind == TextureKind::Unspecified) t.kind = k;
                break;
            }
        }
        bool color = semanticIs(t.semantic, "RENDERCOLORTARGET");
        bool depth = semanticIs(t.semantic, "RENDERDEPTHSTENCILTARGET");
        if (!color && !depth) return;
        RenderTargetDesc rt;
        rt.kind = color ? RenderTargetKind::Color : RenderTargetKind::DepthStencil;
        rt.format = color ? PixelFormat::RGBA8 : PixelFormat::Depth24Stencil8;
        if (const Annotation* f = stringAnnotation(t.annotations, "Format")) {
            auto format = pixelFormatFromName(f->value.text);
            if (!format) {
                const std::vector<std::string_view>& names = supportedFormatNames();
                std::string near = closestMatch(f->value.text, names);
                m_diagnostics.error(f->location,
                                    fmt::format("unknown render target format \"{}\"{}; expected one of {}", f->value.text,
                                                near.empty() ? "" : fmt::format(" (did you mean \"{}\"?)", near),
                                                joinNames(names)));
            } else {
                bool isDepth = isDepthFormat(*format);
                if (isDepth != depth)
                    m_diagnostics.error(f->location, fmt::format("format \"{}\" is a {} format but '{}' is a {} target",
                                                                 f->value.text, isDepth ? "depth" : "colour", t.name,
                                                                 depth ? "depth-stencil" : "colour"));
                else
                    rt.format = *format;
            }
        }
        std::string written;  // the size as the file gives it, for the message
        if (const Annotation* d = numberAnnotation(t.annotations, "Dimensions")) {
            if (d->value.numbers.size() < 2) {
                m_diagnostics.error(d->location, "Dimensions needs two values (width, height)");
            } else {
                rt.width = dimension(d->value.numbers[0]);
                rt.height = dimension(d->value.numbers[1]);
                written = fmt::format("{}x{}", d->value.numbers[0], d->value.numbers[1]);
            }
        } else if (const Annotation* w = numberAnnotation(t.annotations, "Width")) {
            rt.width = dimension(w->value.numbers[0]);
            const Annotation* h = numberAnnotation(t.annotations, "Height");
            rt.height = h ? dimension(h->value.numbers[0]) : rt.width;
            written = fmt::format("{}x{}", w->value.numbers[0], h ? h->value.numbers[0] : w->value.numbers[0]);
        } else {
            rt.sizeFromViewport = true;
            if (const Annotation* r = numberAnnotation(t.annotations, "ViewportRatio")) {
                rt.viewportRatio[0] = float(r->value.numbers[0]);
                rt.viewportRatio[1] = float(r->value.numbers.size() > 1 ? r->value.numbers[1] : r->value.numbers[0]);
                if (rt.viewportRatio[0] <= 0 || rt.viewportRatio[1] <= 0 || rt.viewportRatio[0] > 16 ||
                    rt.viewportRatio[1] > 16)
                    m_diagnostics.error(r->location, "ViewportRatio must be in (0, 16]");
            }
        }
        if (!rt.sizeFromViewport) {
            if (rt.width == 0 || rt.height == 0 || rt.width > m_limits.maxTextureDimension ||
                rt.height > m_limits.maxTextureDimension)
                error(nameToken, fmt::format("render target '{}' is {}; each side must be a whole number 1..{}", t.name,
                                             written.empty() ? "0x0" : written, m_limits.maxTextureDimension));
        }
        if (t.kind == TextureKind::TextureCube) rt.layers = 6;
        if (const Annotation* a = numberAnnotation(t.annotations, "ArraySize")) {
            double n = a->value.numbers[0];
            if (n < 1 || n > 2048) {
                m_diagnostics.error(a->location, fmt::format("ArraySize of '{}' must be 1..2048", t.name));
            } else {
                rt.layers = uint32_t(n);
                if (t.kind == TextureKind::Unspecified || t.kind == TextureKind::Texture2D)
                    t.kind = TextureKind::Texture2DArray;
            }
        }
        if (t.kind == TextureKind::Unspecified) t.kind = TextureKind::Texture2D;
        for (auto key : {"MipLevels", "Levels"}) {
            if (const Annotation* a = numberAnnotation(t.annotations, key)) {
                double n = a->value.numbers[0];
                if (n < 0 || n > 16) m_diagnostics.error(a->location, fmt::format("{} of '{}' must be 0..16", key, t.name));
                else rt.mipLevels = uint32_t(n);
                break;
            }
        }
        t.renderTarget = rt;  // sizes against the byte budget: finishEffect
    }


    // A render-target side as written, range-checked as a double before the conversion (a
    // side past the limit, negative, fractional or NaN becomes 0, which the size check reports).
    uint32_t dimension(double v) const {
        if (!(v >= 1 && v <= double(m_limits.maxTextureDimension)) || v != std::floor(v)) return 0;
        return uint32_t(v);
    }

    void checkAssetPath(const std::string& file, const SourceLocation& where) {
        if (m_options.allowPathsOutside) return;
        bool outside = PathSandbox::isAbsolute(file);
        if (!outside) {
            PathSandbox sandbox(m_effect.path.empty() ? m_source.files[0] : m_effect.path, m_options.root, m_options.assetDirs, false);
            std::string folder = PathSandbox::folderOf(m_source.files[0]);
            outside = !sandbox.allows(PathSandbox::join(folder, file));
        }
        if (outside)
            m_diagnostics.error(where, fmt::format("texture file \"{}\" is outside the sandbox root and the asset "
                                                   "folders (allowPathsOutside is off; --root DIR moves the root)", file));
    }

    // ---- samplers -----------------------------------------------------------------------
    void parseSamplerBody(SamplerDesc& s) {
        const Token& open = peek();
        expect("{", fmt::format("to open the states of sampler '{}'", s.name));
        while (!is("}")) {
            if (atEnd()) fail(open, fmt::format("unterminated sampler_state of '{}'", s.name));
            if (is(";")) {
                next();
                continue;
            }
            const Token& nameToken = expectIdent("a sampler state name");
            if (is("[")) {
                next();
                while (!atEnd() && !is("]")) next();
                expect("]", "after the state index");
            }
            expect("=", fmt::format("after sampler state '{}'", nameToken.text));
            size_t b = m_pos, e = valueEnd(nameToken);
            m_pos = e + 1;
            const SamplerStateSpec* spec = findSamplerState(nameToken.text);
            if (!spec) {
                std::string near = closestMatch(nameToken.text, samplerStateNames());
                error(nameToken, fmt::format("unknown sampler state '{}'{}", nameToken.text,
                                             near.empty() ? "" : fmt::format("; did you mean '{}'?", near)));
                continue;
            }
            if (spec->kind == StateValueKind::Texture) {
                // Texture = <T>; / (T); / T;
                size_t i = b, j = e;
                if (j - i == 3 && ((at(i).text == "<" && at(j - 1).text == ">") || (at(i).text == "(" && at(j - 1).text == ")"))) {
                    ++i;
                    --j;
                }
                if (j - i != 1 || at(i).kind != TokenKind::Identifier) {
                    error(at(b), fmt::format("expected a texture name for 'Texture' of sampler '{}'", s.name));
                    continue;
                }
                if (equalsIgnoreCase(at(i).text, "NULL")) continue;
                m_pendingTextures.push_back({kNoIndex, at(i).text, loc(at(i))});
                continue;
            }
            DecodedValue v;
            auto result = decodeState(spec->kind, b, e, nameToken,
                                      fmt::format("sampler state '{}' of '{}'", nameToken.text, s.name));
            if (result.first == Decode::Ok) {
                v = result.second;
                if (spec->apply) spec->apply(s, v);
                else m_diagnostics.warning(loc(nameToken), fmt::format("sampler state '{}' has no OpenGL meaning; ignored",
                                                                       nameToken.text));
                if (spec->kind == StateValueKind::D3D10Filter && v.comparison && !s.comparisonFunc)
                    s.comparisonFunc = CompareFunc::Never;
            } else if (result.first == Decode::FromParameter) {
                error(nameToken, fmt::format("sampler state '{}' of '{}' is set from parameter '{}', which has no "
                                             "numeric default value; only constants and parameter defaults are supported",
                                             nameToken.text, s.name, m_lastParameter));
            }
        }
        next();  // }
    }

    // ---- state values -------------------------------------------------------------------
    enum class Decode { Ok, FromParameter, Bad };

    // Runs `f` with the parameters that [b, e) names taken as constants of their default
    // values (`AlphaBlendEnable = <UseAlpha>;`, `MinFilter = <g_Filter>;`, `VSArray[Index]`):
    // effect states are built once, so a state from a parameter is its default, said in a
    // warning at `where`. Parameters without a numeric default stay parameters.
    template <class F>
    auto withParameterDefaults(size_t b, size_t e, const Token& where, const std::string& what, F f) {
        std::vector<std::string> injected;
        for (size_t k = b; k < e; ++k) {
            if (at(k).kind != TokenKind::Identifier || !isParameterName(at(k).text)) continue;
            const uint32_t index = m_effect.findParameter(at(k).text);
            if (index == kNoIndex) continue;
            const ParameterDesc& p = m_effect.parameters[index];
            if (!p.defaultValue || p.defaultValue->numbers.empty()) continue;
            bool finite = true;
            for (double v : p.defaultValue->numbers) finite = finite && std::fabs(v) < 1e9;
            if (!finite || m_constants.count(p.name)) continue;
            // An array parameter (XNA's `int VSIndices[32]`) can be indexed like a constant array.
            const size_t elements = p.type.arraySize;
            m_constants[p.name] = Constant{p.defaultValue->numbers, {}, false,
                                           elements > 0 && p.defaultValue->numbers.size() % elements == 0 ? elements : 0};
            injected.push_back(p.name);
        }
        auto result = f();
        for (const auto& name : injected) m_constants.erase(name);
        if (!injected.empty() && resultOk(result)) {
            std::string names, values;
            for (const auto& name : injected) {
                const auto& numbers = m_effect.parameters[m_effect.findParameter(name)].defaultValue->numbers;
                names += (names.empty() ? "'" : ", '") + name + "'";
                std::string list;
                for (size_t k = 0; k < numbers.size() && k < 8; ++k) list += (k ? ", " : "") + fmt::format("{}", numbers[k]);
                if (numbers.size() > 8) list += ", ...";
                values += (values.empty() ? "" : "; ") + list;
            }
            m_diagnostics.warning(loc(where), fmt::format("{} takes the default value of parameter {} ({}); setting it "
                                                          "later does not change it",
                                                          what, names, values));
        }
        return result;
    }
    static bool resultOk(const std::pair<Decode, DecodedValue>& r) { return r.first == Decode::Ok; }
    static bool resultOk(bool ok) { return ok; }

    std::pair<Decode, DecodedValue> decodeState(StateValueKind kind, size_t b, size_t e, const Token& stateToken,
                                                const std::string& what) {
        auto result = decode(kind, b, e, stateToken);
        if (result.first != Decode::FromParameter) return result;
        return withParameterDefaults(b, e, stateToken, what, [&] { return decode(kind, b, e, stateToken); });
    }

    bool isParameterName(const std::string& name) const {
        return m_globals.count(name) != 0 && !m_constants.count(name);
    }

    void badValue(StateValueKind kind, size_t b, size_t e, const Token& stateToken, std::string_view expected) {
        std::string written = textOf(b, e);
        std::string near;
        auto names = enumSpellings(kind);
        if (!names.empty() && e - b == 1) near = closestMatch(written, names);
        error(at(b), fmt::format("invalid value '{}' for state '{}'; expected {}{}", written, stateToken.text, expected,
                                 near.empty() ? "" : fmt::format(" (did you mean '{}'?)", near)));
    }

    std::pair<Decode, DecodedValue> decode(StateValueKind kind, size_t b, size_t e, const Token& stateToken) {
        DecodedValue v;
        if (b >= e) {
            error(stateToken, fmt::format("state '{}' has no value", stateToken.text));
            return {Decode::Bad, v};
        }
        // `<Param>`, `(Param)` or `Param`: a run-time expression, not a constant.
        size_t i = b, j = e;
        if (j - i == 3 && ((at(i).text == "<" && at(j - 1).text == ">") || (at(i).text == "(" && at(j - 1).text == ")"))) {
            ++i;
            --j;
        }
        for (size_t k = b; k < e; ++k)
            if (at(k).kind == TokenKind::Identifier && isParameterName(at(k).text)) {
                m_lastParameter = at(k).text;
                return {Decode::FromParameter, v};
            }
        auto names = enumSpellings(kind);
        std::string expected = names.empty() ? "" : "one of " + joinNames(names);
        switch (kind) {
            case StateValueKind::Compare: case StateValueKind::Blend: case StateValueKind::BlendOp:
            case StateValueKind::StencilOp: case StateValueKind::Cull: case StateValueKind::Fill:
            case StateValueKind::Filter: case StateValueKind::Address: case StateValueKind::D3D10Cull:
            case StateValueKind::DepthWriteMask: {
                if (j - i == 1 && at(i).kind == TokenKind::Identifier && !m_constants.count(at(i).text)) {
                    int index = decodeEnumName(kind, at(i).text);
                    if (index >= 0) {
                        v.e = index;
                        return {Decode::Ok, v};
                    }
                    Filter filter;
                    std::optional<Filter> mip;
                    if (kind == StateValueKind::Filter && decodeGlFilter(at(i).text, filter, mip)) {
                        v.e = int(filter);
                        v.setsMipFilter = mip.has_value();
                        if (mip) v.mipFilter = *mip;
                        return {Decode::Ok, v};
                    }
                } else {
                    Constant c;
                    std::string why;
                    if (evaluate(i, j, c, why) && c.values.size() == 1 && !c.isString) {
                        int index = decodeEnumNumber(kind, int64_t(c.values[0]));
                        if (index >= 0 && c.values[0] == std::floor(c.values[0])) {
                            v.e = index;
                            return {Decode::Ok, v};
                        }
                    }
                }
                badValue(kind, b, e, stateToken, expected);
                return {Decode::Bad, v};
            }
            case StateValueKind::D3D10Filter: {
                if (j - i == 1 && at(i).kind == TokenKind::Identifier && decodeD3D10Filter(at(i).text, v))
                    return {Decode::Ok, v};
                Constant c;
                std::string why;
                if (!(j - i == 1 && at(i).kind == TokenKind::Identifier) && evaluate(i, j, c, why) &&
                    c.values.size() == 1 && decodeD3D10Filter(int64_t(c.values[0]), v))
                    return {Decode::Ok, v};
                badValue(kind, b, e, stateToken,
                         "a D3D10 filter such as MIN_MAG_MIP_LINEAR, MIN_MAG_LINEAR_MIP_POINT, ANISOTROPIC or "
                         "COMPARISON_MIN_MAG_MIP_LINEAR");
                return {Decode::Bad, v};
            }
            case StateValueKind::Bool: {
                if (j - i == 1 && at(i).kind == TokenKind::Identifier && !m_constants.count(at(i).text)) {
                    std::string_view w = at(i).text;
                    if (startsWithIgnoreCase(w, "D3DZB_")) w = w.substr(6);
                    if (equalsIgnoreCase(w, "true")) v.b = true;
                    else if (equalsIgnoreCase(w, "false")) v.b = false;
                    else {
                        badValue(kind, b, e, stateToken, "TRUE or FALSE");
                        return {Decode::Bad, v};
                    }
                    return {Decode::Ok, v};
                }
                Constant c;
                std::string why;
                if (evaluate(i, j, c, why) && c.values.size() == 1 && !c.isString) {
                    v.b = c.values[0] != 0;
                    return {Decode::Ok, v};
                }
                badValue(kind, b, e, stateToken, "TRUE or FALSE");
                return {Decode::Bad, v};
            }
            case StateValueKind::ColorMask: {
                uint32_t mask = 0;
                bool ok = true;
                for (size_t k = i; k < j && ok; ++k) {
                    const Token& t = at(k);
                    if (t.text == "|") continue;
                    if (t.kind == TokenKind::Identifier) {
                        std::string_view w = t.text;
                        for (auto prefix : {"D3DCOLORWRITEENABLE_", "D3D10_COLOR_WRITE_ENABLE_", "D3D11_COLOR_WRITE_ENABLE_"})
                            if (startsWithIgnoreCase(w, prefix)) w = w.substr(std::string_view(prefix).size());
                        if (equalsIgnoreCase(w, "RED")) mask |= 1;
                        else if (equalsIgnoreCase(w, "GREEN")) mask |= 2;
                        else if (equalsIgnoreCase(w, "BLUE")) mask |= 4;
                        else if (equalsIgnoreCase(w, "ALPHA")) mask |= 8;
                        else if (equalsIgnoreCase(w, "ALL")) mask |= 15;
                        // MonoGame's effect compiler takes a bool: every channel on or off.
                        else if (equalsIgnoreCase(w, "TRUE")) mask |= 15;
                        else if (equalsIgnoreCase(w, "FALSE") || equalsIgnoreCase(w, "NONE")) mask |= 0;
                        else ok = false;
                    } else if (t.kind == TokenKind::Number) {
                        double n;
                        if (!parseNumber(t.text, n) || n < 0 || n > 15 || n != std::floor(n)) ok = false;
                        else mask |= uint32_t(n);
                    } else {
                        ok = false;
                    }
                }
                if (!ok) {
                    badValue(kind, b, e, stateToken, "RED, GREEN, BLUE, ALPHA, ALL or NONE combined with '|', TRUE, FALSE or 0..15");
                    return {Decode::Bad, v};
                }
                v.u = mask;
                return {Decode::Ok, v};
            }
            case StateValueKind::Float: case StateValueKind::UInt: case StateValueKind::AlphaRef: {
                Constant c;
                std::string why;
                if (!evaluate(i, j, c, why) || c.values.size() != 1 || c.isString) {
                    badValue(kind, b, e, stateToken, kind == StateValueKind::Float ? "a number" : "an integer");
                    return {Decode::Bad, v};
                }
                double n = c.values[0];
                if (kind == StateValueKind::UInt) {
                    if (n < 0 || n > 4294967295.0 || n != std::floor(n)) {
                        badValue(kind, b, e, stateToken, "an integer 0..0xFFFFFFFF");
                        return {Decode::Bad, v};
                    }
                    v.u = uint32_t(n);
                } else if (kind == StateValueKind::AlphaRef) {
                    if (n < 0 || n > 255) {
                        badValue(kind, b, e, stateToken, "0..255");
                        return {Decode::Bad, v};
                    }
                    v.number = n / 255.0;
                } else {
                    v.number = n;
                }
                return {Decode::Ok, v};
            }
            case StateValueKind::Color: {
                Constant c;
                std::string why;
                if (evaluate(i, j, c, why) && !c.isString) {
                    if (c.values.size() == 4) {
                        for (int k = 0; k < 4; ++k) v.color[k] = float(c.values[k]);
                        return {Decode::Ok, v};
                    }
                    if (c.values.size() == 1 && c.values[0] >= 0 && c.values[0] <= 4294967295.0) {
                        // D3DCOLOR 0xAARRGGBB
                        uint32_t argb = uint32_t(c.values[0]);
                        v.color = {float((argb >> 16) & 255) / 255.0f, float((argb >> 8) & 255) / 255.0f,
                                   float(argb & 255) / 255.0f, float((argb >> 24) & 255) / 255.0f};
                        return {Decode::Ok, v};
                    }
                }
                badValue(kind, b, e, stateToken, "float4(r, g, b, a), {r, g, b, a} or 0xAARRGGBB");
                return {Decode::Bad, v};
            }
            case StateValueKind::Texture: break;
        }
        badValue(kind, b, e, stateToken, "a value");
        return {Decode::Bad, v};
    }

    // ---- D3D10 state blocks -------------------------------------------------------------
    void parseStateBlock(const TypeRef& type, size_t start) {
        const Token& nameToken = expectIdent("a state block name");
        StateBlock block;
        block.kind = type.kind == DeclKind::BlendState ? StateBlock::Blend
                     : type.kind == DeclKind::DepthStencilState ? StateBlock::DepthStencil : StateBlock::Rasterizer;
        block.location = loc(nameToken);
        const char* kindName = block.kind == StateBlock::Blend ? "BlendState"
                               : block.kind == StateBlock::DepthStencil ? "DepthStencilState" : "RasterizerState";
        const Token& open = peek();
        expect("{", fmt::format("to open {} '{}'", kindName, nameToken.text));
        while (!is("}")) {
            if (atEnd()) fail(open, fmt::format("unterminated {} '{}'", kindName, nameToken.text));
            if (is(";")) {
                next();
                continue;
            }
            const Token& stateToken = expectIdent("a state name");
            int index = -1;
            if (is("[")) {
                next();
                size_t b = m_pos, e = scanTo({"]"});
                Constant c;
                std::string why;
                if (!evaluate(b, e, c, why) || c.values.size() != 1 || c.values[0] < 0 || c.values[0] > 7)
                    fail(at(b), "expected a render target index 0..7");
                index = int(c.values[0]);
                m_pos = e;
                expect("]", "after the index");
            }
            expect("=", fmt::format("after state '{}'", stateToken.text));
            size_t b = m_pos, e = valueEnd(stateToken);
            m_pos = e + 1;
            const BlockStateSpec* spec = findBlockState(block.kind, stateToken.text);
            if (!spec) {
                std::string near = closestMatch(stateToken.text, blockStateNames(block.kind));
                error(stateToken, fmt::format("unknown {} state '{}'{}", kindName, stateToken.text,
                                              near.empty() ? "" : fmt::format("; did you mean '{}'?", near)));
                continue;
            }
            auto [result, v] = decodeState(spec->kind, b, e, stateToken,
                                           fmt::format("state '{}' of '{}'", stateToken.text, nameToken.text));
            if (result == Decode::FromParameter) {
                error(stateToken, fmt::format("state '{}' of '{}' is set from parameter '{}', which has no numeric "
                                              "default; only constants and parameter defaults are supported",
                                              stateToken.text, nameToken.text, m_lastParameter));
                continue;
            }
            if (result != Decode::Ok) continue;
            if (index > 0) {
                // Targets 1..7 have their own enable and write mask (glEnablei, glColorMaski);
                // their blend factors and operations are target 0's (D3D10; D3D11's independent
                // factors are not mapped).
                const bool enable = equalsIgnoreCase(stateToken.text, "BlendEnable");
                const bool mask = equalsIgnoreCase(stateToken.text, "RenderTargetWriteMask");
                if (enable) {
                    block.state.targetBlendEnable[size_t(index - 1)] = v.b;
                } else if (mask) {
                    block.state.targetColorWriteMask[size_t(index - 1)] = uint8_t(v.u);
                } else {
                    block.unsupported.push_back(
                        {loc(stateToken), fmt::format("{}[{}]: blend factors and operations per render target "
                                                      "(D3D11 independent blending) are not supported",
                                                      stateToken.text, index)});
                }
                continue;
            }
            spec->apply(block, v);
        }
        next();  // }
        if (is(";")) next();
        remove(start, m_pos);
        finishStateBlock(block);
        if (declareGlobal(nameToken)) m_stateBlocks[nameToken.text] = std::move(block);
    }

    // ---- shaders ------------------------------------------------------------------------
    ShaderValue parseShaderRange(ShaderStage stage, size_t b, size_t e) {
        ShaderValue v;
        v.desc.stage = stage;
        v.desc.location = loc(at(b));
        if (b >= e) fail(at(b), "expected a shader");
        const Token& first = at(b);
        auto parseCall = [&](size_t i, size_t end, const char* form) {
            // Entry(args) from i to end
            if (i >= end || at(i).kind != TokenKind::Identifier)
                fail(at(i), fmt::format("expected an entry point in {}, found {}", form, describe(at(i))));
            v.desc.entryPoint = at(i).text;
            v.desc.location = loc(at(i));
            ++i;
            if (i >= end || at(i).text != "(") fail(at(i), fmt::format("expected '(' after entry point '{}'", v.desc.entryPoint));
            size_t close = skipBalanced(i) - 1;
            size_t a = i + 1;
            while (a < close) {
                size_t save = m_pos;
                m_pos = a;
                size_t argEnd = scanTo({","});
                m_pos = save;
                if (argEnd > close) argEnd = close;
                v.desc.uniformArguments.push_back(textOf(a, argEnd));
                a = argEnd + 1;
            }
            return close + 1;
        };
        if (first.kind == TokenKind::Identifier && first.text == "compile") {
            if (at(b + 1).kind != TokenKind::Identifier) fail(at(b + 1), "expected a shader profile after 'compile'");
            v.desc.profile = at(b + 1).text;
            v.desc.resolvedProfile = parseShaderProfile(v.desc.profile);
            size_t after = parseCall(b + 2, e, "'compile'");
            if (after != e) fail(at(after), fmt::format("unexpected {} after the compile expression", describe(at(after))));
            return v;
        }
        if (first.kind == TokenKind::Identifier && first.text == "CompileShader") {
            if (at(b + 1).text != "(") fail(at(b + 1), "expected '(' after CompileShader");
            size_t close = skipBalanced(b + 1) - 1;
            if (at(b + 2).kind != TokenKind::Identifier) fail(at(b + 2), "expected a shader profile in CompileShader");
            v.desc.profile = at(b + 2).text;
            v.desc.resolvedProfile = parseShaderProfile(v.desc.profile);
            if (at(b + 3).text != ",") fail(at(b + 3), "expected ',' after the profile in CompileShader");
            size_t after = parseCall(b + 4, close, "CompileShader");
            if (after != close) fail(at(after), fmt::format("unexpected {} in CompileShader", describe(at(after))));
            if (close + 1 != e) fail(at(close + 1), fmt::format("unexpected {} after CompileShader(...)", describe(at(close + 1))));
            return v;
        }
        if (first.kind == TokenKind::Identifier && (equalsIgnoreCase(first.text, "NULL") || first.text == "0") && e == b + 1) {
            v.desc.kind = ShaderSourceKind::Null;
            return v;
        }
        if (first.kind == TokenKind::Number && first.text == "0" && e == b + 1) {
            v.desc.kind = ShaderSourceKind::Null;
            return v;
        }
        if (first.kind == TokenKind::Identifier && equalsIgnoreCase(first.text, "asm")) {
            v.desc.kind = ShaderSourceKind::Asm;
            v.unsupported = "assembly shader (asm { ... }) is not supported";
            return v;
        }
        if (first.kind == TokenKind::Identifier && first.text == "ConstructGSWithSO") {
            v.desc.kind = ShaderSourceKind::Hlsl;
            v.unsupported = "stream output (ConstructGSWithSO) is not supported";
            return v;
        }
        // A shader variable: `vs`, `(vs)`, `vsArray[i]`, `(vsArray[VSIndices[ShaderIndex]])`
        size_t i = b, j = e;
        while (j - i >= 2 && at(i).text == "(" && skipBalanced(i) == j) {
            ++i;
            --j;
        }
        if (at(i).kind != TokenKind::Identifier)
            fail(at(i), fmt::format("expected a shader (compile ..., NULL, asm {{...}} or a shader variable), found {}",
                                    describe(at(i))));
        auto found = m_shaderVars.find(at(i).text);
        if (found == m_shaderVars.end()) {
            std::vector<std::string_view> names;
            for (const auto& [name, var] : m_shaderVars) names.push_back(name);
            std::string near = closestMatch(at(i).text, names);
            fail(at(i), fmt::format("unknown shader variable '{}'{}", at(i).text,
                                    near.empty() ? "" : fmt::format("; did you mean '{}'?", near)));
        }
        const ShaderVariable& var = found->second;
        if (var.isArray) {
            if (i + 1 >= j || at(i + 1).text != "[")
                fail(at(i), fmt::format("shader array '{}' needs an index", at(i).text));
            Constant c;
            std::string why;
            size_t close = skipBalanced(i + 1) - 1;
            auto pick = [&] {
                return evaluate(i + 2, close, c, why) && c.values.size() == 1 && c.values[0] >= 0 &&
                       c.values[0] < var.elements.size() && c.values[0] == std::floor(c.values[0]);
            };
            // XNA's stock effects and the DXSDK's MultiAnimation pick by a parameter.
            if (pick() || withParameterDefaults(i + 2, close, at(i), fmt::format("the shader chosen from '{}'", at(i).text),
                                                pick)) {
                ShaderValue chosen = var.elements[size_t(c.values[0])];
                chosen.desc.stage = stage;
                return chosen;
            }
            v.unsupported = fmt::format("shader chosen from array '{}' by the run-time index '{}' is not supported",
                                        at(i).text, textOf(i + 2, close));
            return v;
        }
        if (j != i + 1) fail(at(i + 1), fmt::format("unexpected {} after shader variable '{}'", describe(at(i + 1)), at(i).text));
        ShaderValue chosen = var.elements.front();
        chosen.desc.stage = stage;
        return chosen;
    }

    void setShader(PassDesc& pass, ShaderValue value) {
        if (!value.unsupported.empty()) pass.unsupported.push_back({value.desc.location, value.unsupported});
        for (auto& s : pass.shaders) {
            if (s.stage == value.desc.stage) {
                s = value.desc;
                return;
            }
        }
        pass.shaders.push_back(std::move(value.desc));
    }

    // ---- techniques ---------------------------------------------------------------------
    void parseTechnique() {
        const Token& keyword = next();
        TechniqueDesc tech;
        tech.syntax = equalsIgnoreCase(keyword.text, "technique10")   ? TechniqueSyntax::D3D10
                      : equalsIgnoreCase(keyword.text, "technique11") ? TechniqueSyntax::D3D11
                                                                      : TechniqueSyntax::D3D9;
        tech.location = loc(keyword);
        const Token* nameToken = &keyword;
        if (isIdent()) {
            nameToken = &next();
            tech.name = nameToken->text;
            tech.location = loc(*nameToken);
        }
        if (is("<")) parseAnnotations(tech.annotations, tech.name);
        expect("{", fmt::format("to open technique '{}'", tech.name));
        std::set<std::string> passNames;
        while (!is("}")) {
            if (atEnd()) fail(*nameToken, fmt::format("unterminated technique '{}'", tech.name));
            if (is(";")) {
                next();
                continue;
            }
            if (!isWord("pass"))
                fail(peek(), fmt::format("expected 'pass' or '}}' in technique '{}', found {}", tech.name, describe(peek())));
            const Token& passToken = peek();
            PassDesc pass = parsePass(tech);
            if (!pass.name.empty() && !passNames.insert(pass.name).second)
                error(passToken, fmt::format("technique '{}' has two passes named '{}'", tech.name, pass.name));
            tech.passes.push_back(std::move(pass));
            if (tech.passes.size() > m_limits.maxPassesPerTechnique)
                fail(passToken, fmt::format("technique '{}' has more than {} passes (limit)", tech.name,
                                            m_limits.maxPassesPerTechnique));
        }
        next();  // }
        if (!tech.name.empty()) {
            for (const auto& other : m_effect.techniques)
                if (other.name == tech.name)
                    error(*nameToken, fmt::format("technique '{}' is already declared at {}:{}:{}", tech.name,
                                                  other.location.file, other.location.line, other.location.column));
        }
        if (m_effect.techniques.size() >= m_limits.maxTechniques)
            fail(*nameToken, fmt::format("more than {} techniques (limit)", m_limits.maxTechniques));
        m_effect.techniques.push_back(std::move(tech));
    }

    PassDesc parsePass(const TechniqueDesc& tech) {
        const Token& keyword = next();
        PassDesc pass;
        pass.location = loc(keyword);
        m_fixedFunction.clear();
        if (isIdent()) {
            pass.name = peek().text;
            pass.location = loc(next());
        }
        if (is("<")) parseAnnotations(pass.annotations, pass.name);
        expect("{", fmt::format("to open pass '{}'", pass.name));
        while (!is("}")) {
            if (atEnd()) fail(keyword, fmt::format("unterminated pass '{}'", pass.name));
            if (is(";")) {
                next();
                continue;
            }
            parsePassStatement(tech, pass);
        }
        next();  // }
        checkPassShaders(tech, pass);
        return pass;
    }

    // Fixed-function states of the pass being parsed. Real effects set them beside their shaders
    // (`Lighting = false;`, `ColorOp[0] = Modulate;` next to a pixel shader): D3D ignores the
    // vertex-processing ones when a vertex shader is bound and the texture-stage ones when a pixel
    // shader is, and a state switched off means nothing on GL core; only the rest make the pass
    // unrunnable.
    struct FixedFunctionState {
        SourceLocation location;
        std::string name, written;
        bool off;
    };
    std::vector<FixedFunctionState> m_fixedFunction;

    void judgeFixedFunctionStates(PassDesc& pass, bool vertexShader, bool pixelShader) {
        static const std::string_view vertexProcessing[] = {
            "Lighting", "SpecularEnable", "Ambient", "AmbientMaterialSource", "DiffuseMaterialSource",
            "SpecularMaterialSource", "EmissiveMaterialSource", "ColorVertex", "LocalViewer", "NormalizeNormals",
            "VertexBlend", "IndexedVertexBlendEnable", "TweenFactor", "TexCoordIndex", "TextureTransformFlags",
            "TextureTransform", "FogVertexMode", "RangeFogEnable", "Clipping", "ShadeMode", "DitherEnable"};
        static const std::string_view textureStages[] = {
            "ColorOp", "ColorArg0", "ColorArg1", "ColorArg2", "AlphaOp", "AlphaArg0", "AlphaArg1", "AlphaArg2",
            "ResultArg", "TextureFactor", "BumpEnvMat00", "BumpEnvMat01", "BumpEnvMat10", "BumpEnvMat11",
            "BumpEnvLScale", "BumpEnvLOffset", "Constant", "Texture"};
        auto in = [](const auto& list, const std::string& name) {
            return std::any_of(std::begin(list), std::end(list), [&](std::string_view n) { return equalsIgnoreCase(n, name); });
        };
        for (const auto& f : m_fixedFunction) {
            if (f.off) continue;
            if (vertexShader && in(vertexProcessing, f.name)) continue;
            if (pixelShader && in(textureStages, f.name)) continue;
            pass.unsupported.push_back(
                {f.location, fmt::format("fixed-function state '{}' has no OpenGL 4.5 core meaning", f.written)});
        }
        m_fixedFunction.clear();
    }

    void checkPassShaders(const TechniqueDesc& tech, PassDesc& pass) {
        auto usable = [&](ShaderStage stage) {
            const ShaderDesc* s = pass.shader(stage);
            return s && s->kind != ShaderSourceKind::Null;
        };
        judgeFixedFunctionStates(pass, usable(ShaderStage::Vertex), usable(ShaderStage::Pixel));
        if (usable(ShaderStage::Compute)) return;
        if (tech.syntax == TechniqueSyntax::D3D9) {
            if (!usable(ShaderStage::Vertex) && !usable(ShaderStage::Pixel))
                pass.unsupported.push_back({pass.location, "pass has no shaders (fixed-function pipeline)"});
            // A pixel shader alone is drawn with the compiler's stand-in for fixed-function
            // vertex processing (a pretransformed quad: SpriteBatch effects, post-processing),
            // a vertex shader alone with its stand-in for default texture stages (diffuse
            // passed through); a pass that sets texture-stage states is unsupported above.
        } else if (!usable(ShaderStage::Vertex)) {
            pass.unsupported.push_back({pass.location, "pass has no vertex shader"});
        }
    }

    void parsePassStatement(const TechniqueDesc& tech, PassDesc& pass) {
        const Token& nameToken = expectIdent("a pass state");
        if (is("(") && startsWithIgnoreCase(nameToken.text, "Set")) {
            parseSetCall(nameToken, pass);
            return;
        }
        std::string indexText;
        if (is("[")) {
            size_t b = m_pos + 1;
            m_pos = skipBalanced(m_pos);
            indexText = textOf(b, m_pos - 1);
        }
        expect("=", fmt::format("after pass state '{}'", nameToken.text));
        size_t b = m_pos, e = valueEnd(nameToken);
        m_pos = e + 1;
        std::string stateName = indexText.empty() ? nameToken.text : fmt::format("{}[{}]", nameToken.text, indexText);
        if (auto stage = shaderStageOf(nameToken.text)) {
            // `GeometryShader = compile gs_4_0 ...` in a D3D9-style technique: D3D9 never had it,
            // but GL runs it, so fxrt's dialect takes any stage in either syntax.
            setShader(pass, parseShaderRange(*stage, b, e));
            return;
        }
        if (const RenderStateSpec* spec = findRenderState(nameToken.text); spec && indexText.empty()) {
            auto [result, v] = decodeState(spec->kind, b, e, nameToken,
                                           fmt::format("state '{}' of pass '{}'", stateName, pass.name));
            if (result == Decode::Ok) spec->apply(pass.renderState, v);
            else if (result == Decode::FromParameter)
                pass.unsupported.push_back(
                    {loc(nameToken), fmt::format("state '{}' is set from parameter '{}', which has no numeric default "
                                                 "(run-time state expressions are not supported)", stateName, m_lastParameter)});
            return;
        }
        if (isFixedFunctionState(nameToken.text)) {
            // Judged once the pass's shaders are known (checkPassShaders).
            const bool off = e == b + 1 && (equalsIgnoreCase(at(b).text, "false") || at(b).text == "0" ||
                                            equalsIgnoreCase(at(b).text, "none") || equalsIgnoreCase(at(b).text, "disable"));
            m_fixedFunction.push_back({loc(nameToken), nameToken.text, stateName, off});
            return;
        }
        if (findSamplerState(nameToken.text)) {
            pass.unsupported.push_back(
                {loc(nameToken), fmt::format("sampler state '{}' set in a pass is not supported (set it in the sampler's "
                                             "sampler_state)", stateName)});
            return;
        }
        if (findRenderState(nameToken.text)) {
            pass.unsupported.push_back({loc(nameToken), fmt::format("indexed state '{}' is not supported", stateName)});
            return;
        }
        std::vector<std::string_view> names = renderStateNames();
        std::string near = closestMatch(nameToken.text, names);
        error(nameToken, fmt::format("unknown pass state '{}'{}", nameToken.text,
                                     near.empty() ? "" : fmt::format("; did you mean '{}'?", near)));
    }

    void parseSetCall(const Token& nameToken, PassDesc& pass) {
        size_t open = m_pos;
        size_t close = skipBalanced(open) - 1;
        std::vector<std::pair<size_t, size_t>> args;
        size_t a = open + 1;
        while (a < close) {
            m_pos = a;
            size_t e = scanTo({","});
            if (e > close) e = close;
            args.emplace_back(a, e);
            a = e + 1;
        }
        m_pos = close + 1;
        expect(";", fmt::format("after {}(...)", nameToken.text));
        std::string_view what = std::string_view(nameToken.text).substr(3);
        auto needArgs = [&](size_t lo, size_t hi) {
            if (args.size() < lo || args.size() > hi)
                fail(nameToken, fmt::format("{} takes {} argument{}, found {}", nameToken.text,
                                            lo == hi ? fmt::format("{}", lo) : fmt::format("{} to {}", lo, hi),
                                            hi == 1 ? "" : "s", args.size()));
        };
        if (auto stage = shaderStageOf(what)) {
            needArgs(1, 1);
            setShader(pass, parseShaderRange(*stage, args[0].first, args[0].second));
            return;
        }
        auto block = [&](StateBlock::Kind kind) -> const StateBlock* {
            auto [b, e] = args[0];
            if (e - b == 1 && equalsIgnoreCase(at(b).text, "NULL")) return nullptr;
            size_t i = b;
            if (e - b == 3 && at(b).text == "(") i = b + 1;
            auto found = m_stateBlocks.find(at(i).text);
            if (found == m_stateBlocks.end() || found->second.kind != kind || (e - b != 1 && e - b != 3)) {
                std::vector<std::string_view> names;
                for (const auto& [n, blk] : m_stateBlocks)
                    if (blk.kind == kind) names.push_back(n);
                std::string near = closestMatch(at(i).text, names);
                error(at(b), fmt::format("unknown {} '{}'{}", what, textOf(b, e),
                                         near.empty() ? "" : fmt::format("; did you mean '{}'?", near)));
                return nullptr;
            }
            return &found->second;
        };
        auto fold = [&](const StateBlock* blk, StateBlock::Kind kind) {
            StateBlock defaults;
            defaults.kind = kind;
            if (!blk) {
                finishStateBlock(defaults);
                blk = &defaults;
            }
            foldStateBlock(*blk, pass.renderState);
            for (const auto& u : blk->unsupported) pass.unsupported.push_back(u);
        };
        if (equalsIgnoreCase(what, "BlendState")) {
            needArgs(1, 3);
            fold(block(StateBlock::Blend), StateBlock::Blend);
            if (args.size() >= 2) {
                auto [result, v] = decodeState(StateValueKind::Color, args[1].first, args[1].second, nameToken,
                                               "the blend factor of SetBlendState");
                if (result == Decode::Ok) pass.renderState.blendFactor = v.color;
                else if (result == Decode::FromParameter)
                    pass.unsupported.push_back({loc(nameToken), fmt::format("blend factor set from parameter '{}'", m_lastParameter)});
            }
            if (args.size() == 3) {
                auto [result, v] = decode(StateValueKind::UInt, args[2].first, args[2].second, nameToken);
                if (result == Decode::Ok && v.u != 0xFFFFFFFFu)
                    pass.unsupported.push_back({loc(nameToken), fmt::format("sample mask 0x{:X} is not supported", v.u)});
            }
            return;
        }
        if (equalsIgnoreCase(what, "DepthStencilState")) {
            needArgs(1, 2);
            fold(block(StateBlock::DepthStencil), StateBlock::DepthStencil);
            if (args.size() == 2) {
                auto [result, v] = decodeState(StateValueKind::UInt, args[1].first, args[1].second, nameToken,
                                               "the stencil reference of SetDepthStencilState");
                if (result == Decode::Ok) pass.renderState.stencilRef = v.u;
                else if (result == Decode::FromParameter)
                    pass.unsupported.push_back({loc(nameToken), fmt::format("stencil reference set from parameter '{}'", m_lastParameter)});
            }
            return;
        }
        if (equalsIgnoreCase(what, "RasterizerState")) {
            needArgs(1, 1);
            fold(block(StateBlock::Rasterizer), StateBlock::Rasterizer);
            return;
        }
        static const std::vector<std::string_view> calls = {
            "SetVertexShader", "SetPixelShader", "SetGeometryShader", "SetHullShader", "SetDomainShader",
            "SetComputeShader", "SetBlendState", "SetDepthStencilState", "SetRasterizerState"};
        std::string near = closestMatch(nameToken.text, calls);
        error(nameToken, fmt::format("unknown pass call '{}'{}", nameToken.text,
                                     near.empty() ? "" : fmt::format("; did you mean '{}'?", near)));
    }

    // ---- after parsing ------------------------------------------------------------------
    void resolveSamplerTextures() {
        std::vector<std::string_view> textureNames;
        for (const auto& t : m_effect.textures) textureNames.push_back(t.name);
        for (const auto& pending : m_pendingTextures) {
            if (pending.sampler == kNoIndex) continue;
            SamplerDesc& s = m_effect.samplers[pending.sampler];
            uint32_t index = m_effect.findTexture(pending.name);
            if (index == kNoIndex) {
                std::string near = closestMatch(pending.name, textureNames);
                bool isParameter = m_effect.findParameter(pending.name) != kNoIndex;
                m_diagnostics.error(pending.location,
                                    isParameter ? fmt::format("'{}' is not a texture (sampler '{}')", pending.name, s.name)
                                                : fmt::format("unknown texture '{}' in sampler '{}'{}", pending.name, s.name,
                                                              near.empty() ? "" : fmt::format("; did you mean '{}'?", near)));
                continue;
            }
            s.texture = index;
            TextureDesc& t = m_effect.textures[index];
            if (s.kind == TextureKind::Unspecified) {
                s.kind = t.kind;
                s.kindFromTexture = t.kind != TextureKind::Unspecified;
            } else if (t.kind == TextureKind::Unspecified) t.kind = s.kind;
        }
    }

    // Pass and technique Scripts and STANDARDSGLOBAL: parse/sas_script.h, shared with the JSON
    // front end; `static const` globals of the file are values a Script may name.
    void resolveScripts() {
        ScriptOptions options;
        options.constant = [this](std::string_view name) -> std::optional<std::vector<double>> {
            auto c = m_constants.find(std::string(name));
            if (c == m_constants.end() || c->second.isString) return std::nullopt;
            return c->second.values;
        };
        resolveSasScripts(m_effect, options, m_diagnostics);
    }


    PreprocessedSource& m_source;
    std::vector<Token>& m_tokens;
    const LoadOptions& m_options;
    const LoadLimits& m_limits;
    EffectDesc& m_effect;
    Diagnostics& m_diagnostics;
    size_t m_pos = 0;
    Token m_end;
    size_t m_whyToken = SIZE_MAX;  // the token an evaluation failed at
    std::string m_lastParameter;   // the parameter a state expression used

    std::map<std::string, SourceLocation> m_globals;
    std::map<std::string, Constant> m_constants;
    std::set<std::string> m_structs;
    std::map<std::string, TypeRef> m_typedefs;
    std::map<std::string, ShaderVariable> m_shaderVars;
    std::map<std::string, StateBlock> m_stateBlocks;
    std::vector<PendingTexture> m_pendingTextures;
};

}  // namespace

bool parseEffectTokens(PreprocessedSource& source, const LoadOptions& options, EffectDesc& effect,
                       Diagnostics& diagnostics) {
    Parser parser(source, options, effect, diagnostics);
    return parser.run();
}

}  // namespace fxrt
