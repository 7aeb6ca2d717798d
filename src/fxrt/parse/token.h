// fxrt parse: the preprocessed token stream the effect parser reads.
//
// The preprocessor (parse/preprocessor.h) produces Tokens; the effect parser marks the
// ones that are effect-only syntax as removed, and the HLSL writer (parse/hlsl_writer.h)
// lays the rest out at their original columns. Whitespace and comments are not tokens.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "fxrt/core/diagnostic.h"
#include "fxrt/model/host_binding.h"

namespace fxrt {

enum class TokenKind : uint8_t { Identifier, Number, String, Char, Punct, Pragma };

struct Token {
    TokenKind kind = TokenKind::Punct;
    std::string text;
    // Where the token is written: index into PreprocessedSource::files, 1-based line and
    // column. For a token that a macro body produced this is the macro call site.
    uint32_t file = 0, line = 0, column = 0;
    // Produced by a macro body: the HLSL writer puts it after the previous token instead of
    // at (line, column), which belongs to the call.
    bool generated = false;
    // Effect-only syntax: left out of the HLSL text (replaced by spaces).
    bool removed = false;

    bool operator==(const Token&) const = default;
};

struct PreprocessedSource {
    std::vector<Token> tokens;
    std::vector<std::string> files;  // [0] the effect file, then every include read
    // The object-like macros defined at the end (the effect's, its includes' and the options'),
    // for the loader to bind a host name #defined as a parameter's components
    // (resolveHostBindings, model/host_semantics.h).
    std::vector<ObjectMacro> objectMacros;

    SourceLocation location(const Token& token) const {
        return {files[token.file], token.line, token.column};
    }
};

}  // namespace fxrt
