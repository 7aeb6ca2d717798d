#include "diagnostics_output.h"

namespace fxrt::cli {

nlohmann::ordered_json toJson(const Diagnostic& d) {
    nlohmann::ordered_json j;
    j["file"] = d.location.file;
    j["line"] = d.location.line;
    j["column"] = d.location.column;
    j["severity"] = std::string(toString(d.severity));
    j["message"] = d.message;
    return j;
}

void DiagnosticReporter::report(const Diagnostic& d) {
    if (d.severity == Severity::Error) ++m_errors;
    if (d.severity == Severity::Warning) ++m_warnings;
    if (m_format == DiagnosticsFormat::Gcc) {
        std::fprintf(m_out, "%s\n", formatGcc(d).c_str());
    } else {
        m_items.push_back(toJson(d));
    }
}

void DiagnosticReporter::report(const Diagnostics& diagnostics) {
    for (const auto& d : diagnostics.items()) report(d);
}

void DiagnosticReporter::finish() {
    if (m_finished) return;
    m_finished = true;
    if (m_format != DiagnosticsFormat::Json) return;
    nlohmann::ordered_json doc;
    doc["diagnostics"] = m_items;
    doc["errorCount"] = m_errors;
    doc["warningCount"] = m_warnings;
    // Invalid UTF-8 in a user's file must not abort the dump: replace it.
    std::string text = doc.dump(2, ' ', false, nlohmann::ordered_json::error_handler_t::replace);
    std::fprintf(m_out, "%s\n", text.c_str());
    std::fflush(m_out);
}

}  // namespace fxrt::cli
