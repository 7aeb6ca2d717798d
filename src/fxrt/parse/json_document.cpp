#include "fxrt/parse/json_document.h"

#include <charconv>
#include <cmath>
#include <cstdlib>
#include <system_error>

#include <fmt/format.h>

namespace fxrt::json {

std::string_view toString(Kind kind) {
    switch (kind) {
        case Kind::Null: return "null";
        case Kind::Bool: return "a boolean";
        case Kind::Number: return "a number";
        case Kind::String: return "a string";
        case Kind::Array: return "an array";
        case Kind::Object: return "an object";
    }
    return "a value";
}

const Member* Node::find(std::string_view key) const {
    for (const auto& m : members)
        if (m.key == key) return &m;
    return nullptr;
}

namespace {

// Thrown only inside this file (never across the API): unwinding out of a deep recursion
// is the simplest way to stop at the first syntax error.
struct SyntaxError {
    Position position;
    std::string message;
};

class Reader {
public:
    Reader(std::string_view text, const ParseLimits& limits) : m_text(text), m_limits(limits) {}

    Node document() {
        if (m_text.substr(0, 3) == "\xEF\xBB\xBF") advance(3);
        skipSpace();
        Node root = value(0);
        skipSpace();
        if (m_pos < m_text.size()) fail("unexpected text after the JSON value");
        return root;
    }

private:
    [[noreturn]] void fail(std::string message) { throw SyntaxError{here(), std::move(message)}; }
    [[noreturn]] void failAt(Position at, std::string message) { throw SyntaxError{at, std::move(message)}; }

    Position here() const { return {m_line, m_column}; }
    bool atEnd() const { return m_pos >= m_text.size(); }
    char peek() const { return atEnd() ? '\0' : m_text[m_pos]; }

    void advance(size_t n = 1) {
        for (size_t i = 0; i < n && m_pos < m_text.size(); ++i) {
            if (m_text[m_pos] == '\n') {
                ++m_line;
                m_column = 1;
            } else {
                ++m_column;
            }
            ++m_pos;
        }
    }

    void skipSpace() {
        while (!atEnd()) {
            char c = m_text[m_pos];
            if (c == ' ' || c == '\t' || c == '\n' || c == '\r') advance();
            else break;
        }
    }

    std::string describeHere() const {
        if (atEnd()) return "end of input";
        unsigned char c = static_cast<unsigned char>(m_text[m_pos]);
        if (c >= 0x20 && c < 0x7F) return fmt::format("'{}'", static_cast<char>(c));
        return fmt::format("byte 0x{:02X}", c);
    }

    Node value(uint32_t depth) {
        count();
        Node node;
        node.position = here();
        switch (peek()) {
            case '{': object(node, depth); break;
            case '[': array(node, depth); break;
            case '"':
                node.kind = Kind::String;
                node.text = string();
                break;
            case 't': literal("true"); node.kind = Kind::Bool; node.boolean = true; break;
            case 'f': literal("false"); node.kind = Kind::Bool; node.boolean = false; break;
            case 'n': literal("null"); node.kind = Kind::Null; break;
            default:
                if (peek() == '-' || (peek() >= '0' && peek() <= '9')) {
                    number(node);
                    break;
                }
                fail(fmt::format("expected a JSON value, found {}", describeHere()));
        }
        return node;
    }

    void literal(std::string_view word) {
        if (m_text.substr(m_pos, word.size()) != word)
            fail(fmt::format("expected a JSON value, found {}", describeHere()));
        advance(word.size());
    }

    void count() {
        if (++m_nodes > m_limits.maxNodes)
            fail(fmt::format("more than {} JSON values", m_limits.maxNodes));
    }

    void enter(uint32_t depth) {
        if (depth + 1 > m_limits.maxDepth)
            fail(fmt::format("JSON nesting deeper than the limit of {}", m_limits.maxDepth));
    }

    void object(Node& node, uint32_t depth) {
        enter(depth);
        node.kind = Kind::Object;
        advance();  // {
        skipSpace();
        if (peek() == '}') {
            advance();
            return;
        }
        for (;;) {
            skipSpace();
            if (peek() != '"') fail(fmt::format("expected a key string, found {}", describeHere()));
            Member member;
            member.keyPosition = here();
            member.key = string();
            for (const auto& existing : node.members)
                if (existing.key == member.key)
                    failAt(member.keyPosition,
                           fmt::format("duplicate key \"{}\" (first at line {})", member.key, existing.keyPosition.line));
            skipSpace();
            if (peek() != ':') fail(fmt::format("expected ':' after the key, found {}", describeHere()));
            advance();
            skipSpace();
            member.value = value(depth + 1);
            node.members.push_back(std::move(member));
            skipSpace();
            if (peek() == ',') {
                advance();
                continue;
            }
            if (peek() == '}') {
                advance();
                return;
            }
            fail(fmt::format("expected ',' or '}}', found {}", describeHere()));
        }
    }

    void array(Node& node, uint32_t depth) {
        enter(depth);
        node.kind = Kind::Array;
        advance();  // [
        skipSpace();
        if (peek() == ']') {
            advance();
            return;
        }
        for (;;) {
            skipSpace();
            node.items.push_back(value(depth + 1));
            skipSpace();
            if (peek() == ',') {
                advance();
                continue;
            }
            if (peek() == ']') {
                advance();
                return;
            }
            fail(fmt::format("expected ',' or ']', found {}", describeHere()));
        }
    }

    static void appendUtf8(std::string& out, uint32_t cp) {
        if (cp < 0x80) {
            out += static_cast<char>(cp);
        } else if (cp < 0x800) {
            out += static_cast<char>(0xC0 | (cp >> 6));
            out += static_cast<char>(0x80 | (cp & 0x3F));
        } else if (cp < 0x10000) {
            out += static_cast<char>(0xE0 | (cp >> 12));
            out += static_cast<char>(0x80 | ((cp >> 6) & 0x3F));
            out += static_cast<char>(0x80 | (cp & 0x3F));
        } else {
            out += static_cast<char>(0xF0 | (cp >> 18));
            out += static_cast<char>(0x80 | ((cp >> 12) & 0x3F));
            out += static_cast<char>(0x80 | ((cp >> 6) & 0x3F));
            out += static_cast<char>(0x80 | (cp & 0x3F));
        }
    }

    uint32_t hex4() {
        uint32_t v = 0;
        for (int i = 0; i < 4; ++i) {
            char c = peek();
            uint32_t d;
            if (c >= '0' && c <= '9') d = uint32_t(c - '0');
            else if (c >= 'a' && c <= 'f') d = uint32_t(c - 'a' + 10);
            else if (c >= 'A' && c <= 'F') d = uint32_t(c - 'A' + 10);
            else fail(fmt::format("expected a hex digit in \\u escape, found {}", describeHere()));
            v = v * 16 + d;
            advance();
        }
        return v;
    }

    std::string string() {
        Position start = here();
        advance();  // "
        std::string out;
        for (;;) {
            if (atEnd()) failAt(start, "unterminated string");
            if (out.size() > m_limits.maxStringBytes)
                failAt(start, fmt::format("string longer than the limit of {} bytes", m_limits.maxStringBytes));
            char c = m_text[m_pos];
            if (c == '"') {
                advance();
                return out;
            }
            if (static_cast<unsigned char>(c) < 0x20)
                fail(c == '\n' ? "unterminated string (a newline inside a string must be written \\n)"
                               : fmt::format("control character {} inside a string must be escaped", describeHere()));
            if (c != '\\') {
                out += c;
                advance();
                continue;
            }
            Position escape = here();
            advance();
            char e = peek();
            switch (e) {
                case '"': out += '"'; advance(); break;
                case '\\': out += '\\'; advance(); break;
                case '/': out += '/'; advance(); break;
                case 'b': out += '\b'; advance(); break;
                case 'f': out += '\f'; advance(); break;
                case 'n': out += '\n'; advance(); break;
                case 'r': out += '\r'; advance(); break;
                case 't': out += '\t'; advance(); break;
                case 'u': {
                    advance();
                    uint32_t cp = hex4();
                    if (cp >= 0xD800 && cp <= 0xDBFF) {
                        if (m_text.substr(m_pos, 2) != "\\u") failAt(escape, "unpaired UTF-16 surrogate in \\u escape");
                        advance(2);
                        uint32_t low = hex4();
                        if (low < 0xDC00 || low > 0xDFFF) failAt(escape, "unpaired UTF-16 surrogate in \\u escape");
                        cp = 0x10000 + ((cp - 0xD800) << 10) + (low - 0xDC00);
                    } else if (cp >= 0xDC00 && cp <= 0xDFFF) {
                        failAt(escape, "unpaired UTF-16 surrogate in \\u escape");
                    }
                    appendUtf8(out, cp);
                    break;
                }
                default: failAt(escape, fmt::format("invalid escape '\\{}' in string", atEnd() ? ' ' : e));
            }
        }
    }

    void number(Node& node) {
        size_t begin = m_pos;
        bool integral = true;
        auto digits = [&] {
            size_t n = 0;
            while (peek() >= '0' && peek() <= '9') {
                advance();
                ++n;
            }
            return n;
        };
        if (peek() == '-') advance();
        if (peek() == '0') {
            advance();
            if (peek() >= '0' && peek() <= '9') fail("a JSON number cannot have leading zeros");
        } else if (digits() == 0) {
            fail(fmt::format("expected a digit, found {}", describeHere()));
        }
        if (peek() == '.') {
            integral = false;
            advance();
            if (digits() == 0) fail(fmt::format("expected a digit after '.', found {}", describeHere()));
        }
        if (peek() == 'e' || peek() == 'E') {
            integral = false;
            advance();
            if (peek() == '+' || peek() == '-') advance();
            if (digits() == 0) fail(fmt::format("expected a digit in the exponent, found {}", describeHere()));
        }
        std::string_view spelling = m_text.substr(begin, m_pos - begin);
        double v = 0;
        auto [end, ec] = std::from_chars(spelling.data(), spelling.data() + spelling.size(), v);
        if (ec == std::errc::result_out_of_range) {
            // from_chars reports underflow and overflow alike; underflow to zero (or a
            // denormal) is harmless, overflow would silently become infinity.
            v = std::strtod(std::string(spelling).c_str(), nullptr);
            if (std::isinf(v)) failAt(node.position, fmt::format("number {} is out of range", spelling));
        } else if (ec != std::errc() || end != spelling.data() + spelling.size()) {
            failAt(node.position, fmt::format("malformed number {}", spelling));
        }
        node.kind = Kind::Number;
        node.number = v;
        node.integral = integral;
    }

    std::string_view m_text;
    ParseLimits m_limits;
    size_t m_pos = 0;
    uint32_t m_line = 1;
    uint32_t m_column = 1;
    uint64_t m_nodes = 0;
};

}  // namespace

ParseResult parse(std::string_view text, const ParseLimits& limits) {
    ParseResult result;
    try {
        Reader reader(text, limits);
        result.root = reader.document();
    } catch (const SyntaxError& e) {
        result.error = ParseError{e.position, e.message};
    }
    return result;
}

}  // namespace fxrt::json
