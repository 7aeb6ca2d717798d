// fxrt CLI: how diagnostics reach the user (stderr), in GCC, GitHub or JSON form.
//
// GCC form ("path:line:col: error: message") streams as diagnostics arrive, so editors
// and CI logs can jump to each one. GitHub form streams GitHub Actions workflow commands,
// "::error file=F,line=L,col=C::message" (::warning, ::notice), which the runner turns into
// annotations on the file. JSON form collects everything and writes one document
// at the end: {"diagnostics":[{"file","line","column","severity","message"}],
// "errorCount":N, "warningCount":N}. Library code never prints; this is the one place.
#pragma once

#include <cstdio>
#include <optional>
#include <string>

#include <nlohmann/json.hpp>

#include "fxrt/core/diagnostic.h"

namespace fxrt::cli {

enum class DiagnosticsFormat { Gcc, Json, Github };

// "gcc", "json" or "github"; nullopt for anything else.
std::optional<DiagnosticsFormat> parseDiagnosticsFormat(const std::string& text);
// The --diagnostics-format option every command that takes it shares.
inline constexpr const char* kDiagnosticsFormatHelp =
    "how diagnostics are written to stderr: gcc (default), json (one document at the end) or github "
    "(GitHub Actions ::error/::warning annotations)";

// One diagnostic as a GitHub Actions workflow command (no newline).
std::string formatGithub(const Diagnostic& diagnostic);

class DiagnosticReporter {
public:
    explicit DiagnosticReporter(DiagnosticsFormat format, std::FILE* out = stderr) : m_format(format), m_out(out) {}
    ~DiagnosticReporter() { finish(); }
    DiagnosticReporter(const DiagnosticReporter&) = delete;
    DiagnosticReporter& operator=(const DiagnosticReporter&) = delete;

    void report(const Diagnostics& diagnostics);
    void report(const Diagnostic& diagnostic);
    // Writes the JSON document (once); GCC form has nothing left to write.
    void finish();

    size_t errorCount() const { return m_errors; }
    size_t warningCount() const { return m_warnings; }

private:
    DiagnosticsFormat m_format;
    std::FILE* m_out;
    nlohmann::ordered_json m_items = nlohmann::ordered_json::array();
    size_t m_errors = 0, m_warnings = 0;
    bool m_finished = false;
};

nlohmann::ordered_json toJson(const Diagnostic& diagnostic);

}  // namespace fxrt::cli
