// fxrt parse: a JSON reader that remembers where every value and key was written.
//
// The JSON effect loader (json_effect.cpp) must report each mistake at the file:line:col of
// the offending value, and map inline HLSL lines back to JSON lines; nlohmann-json (used for
// writing) keeps no positions, so this small strict RFC 8259 reader builds its own tree.
// It never throws: a syntax error comes back as a positioned message. Depth and string
// sizes are bounded by the caller so hostile input cannot exhaust the stack or memory.
// Owned by the "json" engineer.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace fxrt::json {

// 1-based line and byte column, as SourceLocation has them.
struct Position {
    uint32_t line = 1;
    uint32_t column = 1;
};

enum class Kind : uint8_t { Null, Bool, Number, String, Array, Object };

std::string_view toString(Kind kind);  // "null", "a boolean", "a number", ...

struct Member;

struct Node {
    Kind kind = Kind::Null;
    Position position;            // of the value's first character
    bool boolean = false;
    double number = 0;
    bool integral = false;        // the number was written without fraction or exponent
    std::string text;             // a string's decoded UTF-8
    std::vector<Node> items;      // array elements
    std::vector<Member> members;  // object members in document order

    const Member* find(std::string_view key) const;
};

struct Member {
    std::string key;
    Position keyPosition;
    Node value;
};

struct ParseLimits {
    uint32_t maxDepth = 256;
    uint32_t maxStringBytes = 1u << 20;
    uint64_t maxNodes = 1u << 21;  // a tree node costs ~100 bytes; bounds memory per input byte
};

struct ParseError {
    Position position;
    std::string message;
};

struct ParseResult {
    std::optional<Node> root;  // empty when `error` is set
    std::optional<ParseError> error;
};

// Parses one JSON document (an optional UTF-8 BOM is skipped). Duplicate object keys are
// an error: the effect format gives every key one meaning.
ParseResult parse(std::string_view text, const ParseLimits& limits = {});

}  // namespace fxrt::json
