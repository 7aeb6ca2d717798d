// fxrt core: positions in user files and the diagnostics every stage returns.
//
// Bad input is data, not an exception: each pipeline stage returns its value together
// with a list of Diagnostics. Nothing in the library prints; the CLI and the browser
// format diagnostics (GCC style "path:line:col: error: message", or JSON).
#pragma once

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace fxrt {

// A position in a user's file. line and column are 1-based; 0 means "unknown"
// (a whole-file diagnostic has line 0). column counts bytes, as GCC does.
struct SourceLocation {
    std::string file;
    uint32_t line = 0;
    uint32_t column = 0;

    bool known() const { return line != 0; }
    friend bool operator==(const SourceLocation&, const SourceLocation&) = default;
};

enum class Severity : uint8_t { Error, Warning, Note };

std::string_view toString(Severity severity);

struct Diagnostic {
    Severity severity = Severity::Error;
    SourceLocation location;
    std::string message;
};

// An ordered list of diagnostics; the first error is the one a user reads first.
class Diagnostics {
public:
    void error(SourceLocation location, std::string message);
    void warning(SourceLocation location, std::string message);
    void note(SourceLocation location, std::string message);
    void add(Diagnostic diagnostic);
    void append(const Diagnostics& other);

    bool hasErrors() const;
    size_t errorCount() const;
    size_t warningCount() const;
    bool empty() const { return m_items.empty(); }
    const std::vector<Diagnostic>& items() const { return m_items; }

    // Turns every warning into an error (`fxrt check --strict`).
    void promoteWarningsToErrors();

private:
    std::vector<Diagnostic> m_items;
};

// "path:line:col: error: message" (line/col omitted when unknown), no trailing newline.
std::string formatGcc(const Diagnostic& diagnostic);
// Every diagnostic in that form, one line each (each ending in '\n'); "" when none.
std::string formatGcc(const Diagnostics& diagnostics);

// "Did you mean" support: the candidate closest to `word` by case-insensitive edit
// distance, or empty when none is close enough to be a plausible typo.
// Levenshtein distance, ignoring letter case.
size_t editDistance(std::string_view a, std::string_view b);
std::string closestMatch(std::string_view word, const std::vector<std::string_view>& candidates);

// Case-insensitive ASCII comparison, used for D3D state names and values.
bool equalsIgnoreCase(std::string_view a, std::string_view b);

}  // namespace fxrt
