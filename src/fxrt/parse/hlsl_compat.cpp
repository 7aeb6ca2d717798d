#include "fxrt/parse/hlsl_compat.h"

#include <cstdlib>
#include <set>
#include <utility>
#include <string_view>

namespace fxrt {
namespace {

class Statements {
public:
    Statements(const std::vector<Token>& tokens, size_t end) : m_t(tokens), m_end(end) {}

    bool is(size_t i, std::string_view text) const { return i < m_end && m_t[i].text == text; }

    // One past the bracket group that opens at `i` (the end when it is unclosed).
    size_t group(size_t i) const {
        int depth = 0;
        for (; i < m_end; ++i) {
            const std::string& s = m_t[i].text;
            if (m_t[i].kind != TokenKind::Punct) continue;
            if (s == "(" || s == "[" || s == "{") ++depth;
            else if (s == ")" || s == "]" || s == "}") {
                if (--depth == 0) return i + 1;
            }
        }
        return m_end;
    }

    // One past the statement that starts at `i`.
    size_t statementEnd(size_t i, int nesting = 0) const {
        if (i >= m_end || nesting > 256) return m_end;
        if (is(i, "{")) return group(i);
        if (is(i, "[")) return statementEnd(group(i), nesting + 1);  // [unroll], [branch]
        if (is(i, "for") || is(i, "while")) return statementEnd(group(i + 1), nesting + 1);
        if (is(i, "if")) {
            size_t j = statementEnd(group(i + 1), nesting + 1);
            return is(j, "else") ? statementEnd(j + 1, nesting + 1) : j;
        }
        if (is(i, "do")) {
            size_t j = statementEnd(i + 1, nesting + 1);
            if (is(j, "while")) j = group(j + 1);
            return is(j, ";") ? j + 1 : j;
        }
        for (; i < m_end; ++i) {
            if (is(i, "(") || is(i, "[") || is(i, "{")) {
                i = group(i) - 1;
                continue;
            }
            if (is(i, ";")) return i + 1;
            if (is(i, "}")) return i;
        }
        return m_end;
    }

private:
    const std::vector<Token>& m_t;
    size_t m_end;
};

bool isIdentifier(const Token& t) { return t.kind == TokenKind::Identifier; }

bool declares(const Token& before) {
    // `T name` declares; `return name`, `else name`, `case name` use it.
    return isIdentifier(before) && before.text != "return" && before.text != "else" && before.text != "case";
}

}  // namespace

void hoistLeakedLoopVariables(std::vector<Token>& t, size_t body, size_t end) {
    const Statements s(t, end);
    // Bounded work on hostile input: so many loops in one function, or uses so far after a
    // loop, are not real shaders.
    constexpr size_t kMaxLoops = 1024, kMaxLookAhead = 1u << 15;
    size_t loops = 0;
    for (size_t k = body + 1; k + 4 < end; ++k) {
        if (!(s.is(k, "for") && s.is(k + 1, "(") && isIdentifier(t[k + 2]) && isIdentifier(t[k + 3]) &&
              (s.is(k + 4, "=") || s.is(k + 4, ";"))))
            continue;
        if (t[k].generated || t[k + 2].generated || t[k + 3].generated || t[k + 2].text == "const") continue;
        if (++loops > kMaxLoops) return;
        // One declarator only: `int i = 0, j = 0` cannot lose its type.
        bool single = true;
        for (size_t j = k + 4; j < end && !s.is(j, ";"); ++j) {
            if (s.is(j, "(") || s.is(j, "[") || s.is(j, "{")) j = s.group(j) - 1;
            else if (s.is(j, ",")) single = false;
        }
        if (!single) continue;
        // The declaration goes in front of the loop (and of an attribute such as [unroll]),
        // which must start a statement of its own block.
        size_t anchor = k;
        if (anchor > body && s.is(anchor - 1, "]")) {
            int depth = 0;
            size_t j = anchor - 1;
            for (; j > body; --j) {
                if (s.is(j, "]")) ++depth;
                else if (s.is(j, "[") && --depth == 0) break;
            }
            anchor = j;
        }
        if (!(s.is(anchor - 1, ";") || s.is(anchor - 1, "{") || s.is(anchor - 1, "}"))) continue;

        const std::string& name = t[k + 3].text;
        bool leaks = false;
        int depth = 0;
        const size_t after = s.statementEnd(k);
        for (size_t j = after; j < end && j - after < kMaxLookAhead && !leaks; ++j) {
            if (s.is(j, "{")) ++depth;
            else if (s.is(j, "}") && --depth < 0) break;  // the loop's block ends
            else if (isIdentifier(t[j]) && t[j].text == name) {
                if (declares(t[j - 1])) break;  // declared again: the later uses are that one's
                if (s.is(j - 1, ".")) continue;  // a member of that name
                leaks = true;
            }
        }
        if (!leaks) continue;
        Token& first = t[anchor];
        first.text = t[k + 2].text + " " + name + "; " + first.text;
        first.generated = true;  // its line is no longer laid out column for column
        t[k + 2].removed = true;
    }
}

void findAssignedGlobals(const std::vector<Token>& t, size_t body, size_t end, const std::set<std::string>& globals,
                         std::set<std::string>& written) {
    if (globals.empty()) return;
    const Statements s(t, end);
    // The parameter list before the body declares names too: `float4 VS(float Scale)`.
    size_t from = body;
    if (from > 0 && s.is(from - 1, ")")) {
        int depth = 0;
        for (size_t j = from - 1; j > 0; --j) {
            if (s.is(j, ")")) ++depth;
            else if (s.is(j, "(") && --depth == 0) {
                from = j;
                break;
            }
        }
    }
    std::set<std::string> shadowed;
    for (size_t j = from + 1; j < end; ++j)
        if (isIdentifier(t[j]) && globals.count(t[j].text) && declares(t[j - 1]) && !s.is(j - 1, "."))
            shadowed.insert(t[j].text);
    static const std::string_view assignments[] = {"=", "+=", "-=", "*=", "/=", "%=", "<<=", ">>=", "&=", "|=", "^="};
    for (size_t j = body + 1; j < end; ++j) {
        if (!isIdentifier(t[j]) || !globals.count(t[j].text) || shadowed.count(t[j].text) || s.is(j - 1, ".")) continue;
        if (s.is(j - 1, "++") || s.is(j - 1, "--")) {
            written.insert(t[j].text);
            continue;
        }
        size_t k = j + 1;
        for (;;) {  // selectors: g[i], g.x, g[i].yz
            if (s.is(k, "[")) k = s.group(k);
            else if (s.is(k, ".") && k + 1 < end && isIdentifier(t[k + 1])) k += 2;
            else break;
        }
        bool assigned = s.is(k, "++") || s.is(k, "--");
        for (auto op : assignments) assigned = assigned || (k < end && t[k].kind == TokenKind::Punct && t[k].text == op);
        if (assigned) written.insert(t[j].text);
    }
}

void expandArrayCasts(std::vector<Token>& t, size_t body, size_t end) {
    const Statements s(t, end);
    static const std::set<std::string_view> scalars = {"int", "uint", "float", "half", "double", "bool", "min16float",
                                                        "min10float", "min16int", "min12int", "min16uint", "dword"};
    for (size_t k = body + 1; k + 5 < end; ++k) {
        // `= ( T [ N ] ) E` after an array declarator `name[...]`.
        if (!(s.is(k, "(") && s.is(k - 1, "=") && s.is(k - 2, "]") && isIdentifier(t[k + 1]) &&
              scalars.count(t[k + 1].text) && s.is(k + 2, "[") && t[k + 3].kind == TokenKind::Number && s.is(k + 4, "]") &&
              s.is(k + 5, ")")))
            continue;
        const long count = std::strtol(t[k + 3].text.c_str(), nullptr, 0);
        if (count < 1 || count > 16) continue;  // vector and matrix sizes only
        // E: a postfix expression (a name or a parenthesised group, then .member, [i], (args)).
        size_t e = k + 6;
        if (s.is(e, "(")) e = s.group(e);
        else if (e < end && isIdentifier(t[e])) ++e;
        else continue;
        for (;;) {
            if (s.is(e, "[") || s.is(e, "(")) e = s.group(e);
            else if (s.is(e, ".") && e + 1 < end && isIdentifier(t[e + 1])) e += 2;
            else break;
        }
        bool plain = true;
        std::string operand;
        for (size_t j = k + 6; j < e; ++j) {
            plain = plain && !t[j].generated;
            operand += (j == k + 6 ? "" : " ") + t[j].text;
        }
        if (!plain) continue;
        std::string list = "{";
        for (long i = 0; i < count; ++i)
            list += (i ? ", (" : "(") + t[k + 1].text + ")(" + operand + ")[" + std::to_string(i) + "]";
        list += "}";
        t[k].text = list;
        t[k].generated = true;  // its line is no longer laid out column for column
        for (size_t j = k + 1; j < e; ++j) t[j].removed = true;
        k = e - 1;
    }
}

namespace {

// Components of a vector or matrix type name (`float4` 4, `half3x3` 9); 0 for anything else.
size_t componentsOf(std::string_view type) {
    static const std::string_view bases[] = {"float", "half", "double", "int", "uint", "bool", "min16float", "dword"};
    for (auto base : bases) {
        if (type.substr(0, base.size()) != base) continue;
        std::string_view dims = type.substr(base.size());
        auto digit = [](char c) { return c >= '1' && c <= '4'; };
        if (dims.size() == 1 && digit(dims[0])) return size_t(dims[0] - '0');
        if (dims.size() == 3 && digit(dims[0]) && dims[1] == 'x' && digit(dims[2]))
            return size_t(dims[0] - '0') * size_t(dims[2] - '0');
    }
    return 0;
}

}  // namespace

void groupFlatInitializers(std::vector<Token>& t, size_t begin, size_t end) {
    const Statements s(t, end);
    for (size_t k = begin; k + 6 < end; ++k) {
        if (!(isIdentifier(t[k]) && isIdentifier(t[k + 1]) && s.is(k + 2, "[") && t[k + 3].kind == TokenKind::Number &&
              s.is(k + 4, "]") && s.is(k + 5, "=") && s.is(k + 6, "{")))
            continue;
        const size_t components = componentsOf(t[k].text);
        const long count = std::strtol(t[k + 3].text.c_str(), nullptr, 0);
        if (components < 2 || count < 1) continue;
        // The elements at the list's top level; any nested list or constructor is left alone.
        const size_t open = k + 6, close = s.group(open) - 1;
        std::vector<std::pair<size_t, size_t>> elements;  // [first, last] token of each
        bool flat = close < end && s.is(close, "}");
        size_t first = open + 1;
        for (size_t j = open + 1; flat && j <= close; ++j) {
            if (s.is(j, "{")) flat = false;
            else if (s.is(j, "(") || s.is(j, "[")) j = s.group(j) - 1;
            else if (s.is(j, ",") || j == close) {
                if (j > first) elements.push_back({first, j - 1});
                first = j + 1;
            }
        }
        if (!flat || elements.size() != size_t(count) * components) continue;
        for (size_t e = 0; e < elements.size(); e += components) {
            Token& a = t[elements[e].first];
            Token& b = t[elements[e + components - 1].second];
            a.text = t[k].text + "(" + a.text;
            b.text += ")";
            a.generated = b.generated = true;  // the line is no longer laid out column for column
        }
        k = close;
    }
}

namespace {

// The (row, column) elements a matrix swizzle names, or none when `text` is not one.
std::vector<std::pair<int, int>> matrixSwizzleElements(const std::string& text) {
    std::vector<std::pair<int, int>> out;
    const bool zeroBased = text.size() >= 4 && text[1] == 'm';
    const size_t step = zeroBased ? 4 : 3;
    if (text.empty() || text.size() % step != 0 || text.size() / step > 4) return {};
    for (size_t i = 0; i < text.size(); i += step) {
        if (text[i] != '_' || (zeroBased && text[i + 1] != 'm')) return {};
        const char r = text[i + step - 2], c = text[i + step - 1];
        const char lo = zeroBased ? '0' : '1', hi = zeroBased ? '3' : '4';
        if (r < lo || r > hi || c < lo || c > hi) return {};
        out.emplace_back(r - lo, c - lo);
    }
    return out;
}

// The first token of the postfix expression that ends just before `dot` (a name, then
// `.member`, `[index]` and `(call)` suffixes, or a parenthesised group); `dot` when there is
// none.
size_t postfixOperandStart(const std::vector<Token>& t, size_t begin, size_t dot) {
    const auto openOf = [&](size_t close) -> size_t {
        int depth = 0;
        for (size_t i = close + 1; i-- > begin;) {
            if (t[i].kind != TokenKind::Punct) continue;
            const std::string& s = t[i].text;
            if (s == ")" || s == "]") ++depth;
            else if ((s == "(" || s == "[") && --depth == 0) return i;
        }
        return dot;
    };
    size_t j = dot;
    while (j > begin) {
        const Token& last = t[j - 1];
        if (last.kind == TokenKind::Punct && (last.text == ")" || last.text == "]")) {
            const size_t open = openOf(j - 1);
            if (open == dot) return dot;
            j = open;
            // A call or an index continues leftwards; a bare parenthesised group is the primary.
            if (j > begin && (isIdentifier(t[j - 1]) || t[j - 1].text == ")" || t[j - 1].text == "]") &&
                !(t[j].text == "(" && (t[j - 1].text == "return" || t[j - 1].text == "else")))
                continue;
            return j;
        }
        if (!isIdentifier(last) || last.text == "return" || last.text == "else") return j == dot ? dot : j;
        --j;
        if (j >= begin + 2 && t[j - 1].kind == TokenKind::Punct && t[j - 1].text == ".") {
            --j;
            continue;
        }
        return j;
    }
    return j;
}

}  // namespace

void expandMatrixSwizzles(std::vector<Token>& t, size_t body, size_t end) {
    for (size_t k = body + 1; k + 1 < end; ++k) {
        if (!(t[k].kind == TokenKind::Punct && t[k].text == "." && isIdentifier(t[k + 1]))) continue;
        const auto elements = matrixSwizzleElements(t[k + 1].text);
        if (elements.empty()) continue;
        const size_t start = postfixOperandStart(t, body + 1, k);
        if (start == k) continue;
        bool plain = true;
        for (size_t j = start; j < k + 2; ++j) plain = plain && !t[j].generated && !t[j].removed;
        if (!plain) continue;
        const auto index = [](std::pair<int, int> e) { return "[" + std::to_string(e.first) + "][" + std::to_string(e.second) + "]"; };
        if (elements.size() == 1) {
            t[k].text = index(elements[0]);
            t[k].generated = true;
            t[k + 1].removed = true;
            continue;
        }
        const std::string& after = k + 2 < end ? t[k + 2].text : std::string();
        static const std::set<std::string_view> assignments = {"=", "+=", "-=", "*=", "/=", "%=", "++", "--"};
        if (assignments.count(after)) continue;
        std::string operand;
        for (size_t j = start; j < k; ++j) operand += (j == start ? "" : " ") + t[j].text;
        std::string written = "float" + std::to_string(elements.size()) + "(";
        for (size_t e = 0; e < elements.size(); ++e) written += (e ? ", (" : "(") + operand + ")" + index(elements[e]);
        written += ")";
        t[start].text = written;
        t[start].generated = true;
        for (size_t j = start + 1; j < k + 2; ++j) t[j].removed = true;
    }
}

void spellUnsignedIntAsUint(std::vector<Token>& tokens) {
    size_t out = 0;
    for (size_t k = 0; k < tokens.size(); ++k) {
        if (tokens[k].kind == TokenKind::Identifier && tokens[k].text == "unsigned" && k + 1 < tokens.size() &&
            tokens[k + 1].kind == TokenKind::Identifier && tokens[k + 1].text == "int") {
            tokens[k].text = "uint";
            if (out != k) tokens[out] = std::move(tokens[k]);
            ++out;
            ++k;  // the `int`
            continue;
        }
        if (out != k) tokens[out] = std::move(tokens[k]);
        ++out;
    }
    tokens.resize(out);
}

}  // namespace fxrt
