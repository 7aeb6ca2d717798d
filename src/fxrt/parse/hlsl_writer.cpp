#include "fxrt/parse/hlsl_writer.h"

#include <fmt/format.h>

namespace fxrt {

static std::string quoted(const std::string& path) {
    std::string out = "\"";
    for (char c : path) {
        if (c == '"' || c == '\\') out += '\\';
        out += c;
    }
    return out + '"';
}

std::string writeHlsl(const PreprocessedSource& source) {
    std::string out;
    out.reserve(source.tokens.size() * 8);
    uint32_t file = UINT32_MAX, line = 0, column = 1;  // where the next character goes

    auto lineDirective = [&](uint32_t toFile, uint32_t toLine) {
        if (column != 1) out += '\n';
        out += fmt::format("#line {} {}\n", toLine, quoted(source.files[toFile]));
        file = toFile;
        line = toLine;
        column = 1;
    };
    auto padTo = [&](uint32_t toColumn) {
        if (toColumn > column) {
            out.append(toColumn - column, ' ');
            column = toColumn;
        }
    };

    for (const Token& t : source.tokens) {
        if (t.removed) continue;
        if (t.kind == TokenKind::Pragma) {
            // A directive needs a line of its own.
            if (t.file == file && t.line > line && !t.generated) {
                out.append(t.line - line, '\n');
                line = t.line;
                column = 1;
            } else if (column != 1 || t.file != file || t.line != line) {
                lineDirective(t.file, t.line);
            }
            out += t.text;
            out += '\n';
            ++line;
            column = 1;
            continue;
        }
        bool callAhead = t.file == file && (t.line > line || (t.line == line && t.column >= column));
        if (t.generated && file != UINT32_MAX && !callAhead) {
            // A macro's tokens follow the call (the first one sits at the call), wherever its
            // body was written.
            if (column != 1) {
                out += ' ';
                ++column;
            }
        } else if (t.file == file && t.line == line) {
            if (t.column >= column) padTo(t.column);
            else {
                out += ' ';
                ++column;
            }
        } else if (t.file == file && t.line > line) {
            out.append(t.line - line, '\n');
            line = t.line;
            column = 1;
            padTo(t.column);
        } else {
            lineDirective(t.file, t.line);
            padTo(t.column);
        }
        out += t.text;
        column += uint32_t(t.text.size());
    }
    if (column != 1) out += '\n';
    return out;
}

}  // namespace fxrt
