// fxrt CLI: how diagnostics reach the user (stderr), in GCC or JSON form.
//
// GCC form ("path:line:col: error: message") streams as diagnostics arrive, so editors
// and CI logs can jump to each one. JSON form collects everything and writes one document
// at the end: {"diagnostics":[{"file","line","column","severity","message"}],
// "errorCount":N, "warningCount":N}. Library code never prints; this is the one place.
#pragma once

#include <cstdio>
#include <string>

#include <nlohmann/json.hpp>

#include "fxrt/core/diagnostic.h"

namespace fxrt::cli {

enum class DiagnosticsFormat { Gcc, Json };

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
