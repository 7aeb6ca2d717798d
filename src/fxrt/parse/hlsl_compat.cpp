#include "fxrt/parse/hlsl_compat.h"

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

}  // namespace fxrt
