#include "fxrt/core/diagnostic.h"

#include <algorithm>
#include <cctype>

#include <fmt/format.h>

namespace fxrt {

std::string_view toString(Severity severity) {
    switch (severity) {
        case Severity::Error: return "error";
        case Severity::Warning: return "warning";
        case Severity::Note: return "note";
    }
    return "error";
}

void Diagnostics::error(SourceLocation location, std::string message) {
    m_items.push_back({Severity::Error, std::move(location), std::move(message)});
}
void Diagnostics::warning(SourceLocation location, std::string message) {
    m_items.push_back({Severity::Warning, std::move(location), std::move(message)});
}
void Diagnostics::note(SourceLocation location, std::string message) {
    m_items.push_back({Severity::Note, std::move(location), std::move(message)});
}
void Diagnostics::add(Diagnostic diagnostic) { m_items.push_back(std::move(diagnostic)); }
void Diagnostics::append(const Diagnostics& other) {
    m_items.insert(m_items.end(), other.m_items.begin(), other.m_items.end());
}

bool Diagnostics::hasErrors() const { return errorCount() != 0; }

size_t Diagnostics::errorCount() const {
    return std::count_if(m_items.begin(), m_items.end(),
                         [](const Diagnostic& d) { return d.severity == Severity::Error; });
}
size_t Diagnostics::warningCount() const {
    return std::count_if(m_items.begin(), m_items.end(),
                         [](const Diagnostic& d) { return d.severity == Severity::Warning; });
}

void Diagnostics::promoteWarningsToErrors() {
    for (auto& d : m_items)
        if (d.severity == Severity::Warning) d.severity = Severity::Error;
}

std::string formatGcc(const Diagnostic& d) {
    const auto& loc = d.location;
    std::string where = loc.file.empty() ? std::string("<input>") : loc.file;
    if (loc.line != 0) {
        where += fmt::format(":{}", loc.line);
        if (loc.column != 0) where += fmt::format(":{}", loc.column);
    }
    return fmt::format("{}: {}: {}", where, toString(d.severity), d.message);
}

std::string formatGcc(const Diagnostics& diagnostics) {
    std::string out;
    for (const Diagnostic& d : diagnostics.items()) out += formatGcc(d) + "\n";
    return out;
}

static char lower(char c) { return static_cast<char>(std::tolower(static_cast<unsigned char>(c))); }

bool equalsIgnoreCase(std::string_view a, std::string_view b) {
    if (a.size() != b.size()) return false;
    for (size_t i = 0; i < a.size(); ++i)
        if (lower(a[i]) != lower(b[i])) return false;
    return true;
}

size_t editDistance(std::string_view a, std::string_view b) {
    std::vector<size_t> row(b.size() + 1);
    for (size_t j = 0; j <= b.size(); ++j) row[j] = j;
    for (size_t i = 1; i <= a.size(); ++i) {
        size_t diagonal = row[0];
        row[0] = i;
        for (size_t j = 1; j <= b.size(); ++j) {
            size_t above = row[j];
            size_t cost = lower(a[i - 1]) == lower(b[j - 1]) ? 0 : 1;
            row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + cost});
            diagonal = above;
        }
    }
    return row[b.size()];
}

std::string closestMatch(std::string_view word, const std::vector<std::string_view>& candidates) {
    std::string_view best;
    size_t bestDistance = SIZE_MAX;
    for (auto candidate : candidates) {
        size_t d = editDistance(word, candidate);
        if (d < bestDistance) {
            bestDistance = d;
            best = candidate;
        }
    }
    // A typo changes a few characters; beyond a third of the word it is a different word.
    size_t limit = std::max<size_t>(1, word.size() / 3);
    if (best.empty() || bestDistance > limit) return {};
    return std::string(best);
}

}  // namespace fxrt
