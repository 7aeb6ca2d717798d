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

std::optional<DiagnosticsFormat> parseDiagnosticsFormat(const std::string& text) {
    if (text == "gcc") return DiagnosticsFormat::Gcc;
    if (text == "json") return DiagnosticsFormat::Json;
    if (text == "github") return DiagnosticsFormat::Github;
    return std::nullopt;
}

namespace {

// Workflow-command escaping (actions/toolkit's command.ts): data escapes % CR LF, property
// values also ':' and ','.
std::string escapeGithub(const std::string& text, bool property) {
    std::string out;
    for (char c : text) {
        switch (c) {
        case '%': out += "%25"; break;
        case '\r': out += "%0D"; break;
        case '\n': out += "%0A"; break;
        case ':': out += property ? "%3A" : ":"; break;
        case ',': out += property ? "%2C" : ","; break;
        default: out += c;
        }
    }
    return out;
}

}  // namespace

std::string formatGithub(const Diagnostic& d) {
    const char* command = d.severity == Severity::Error ? "error" : d.severity == Severity::Warning ? "warning" : "notice";
    std::string props;
    if (!d.location.file.empty()) props += "file=" + escapeGithub(d.location.file, true);
    if (d.location.line > 0) {
        props += (props.empty() ? "" : ",") + std::string("line=") + std::to_string(d.location.line);
        if (d.location.column > 0) props += ",col=" + std::to_string(d.location.column);
    }
    return std::string("::") + command + (props.empty() ? "" : " " + props) + "::" + escapeGithub(d.message, false);
}

void DiagnosticReporter::report(const Diagnostic& d) {
    if (d.severity == Severity::Error) ++m_errors;
    if (d.severity == Severity::Warning) ++m_warnings;
    if (m_format == DiagnosticsFormat::Gcc || m_format == DiagnosticsFormat::Github) {
        // stdout first: a command's own line (a test case's PASS/FAIL) comes before the
        // diagnostics that explain it, also when both streams go to one pipe or file.
        std::fflush(stdout);
        const std::string line = m_format == DiagnosticsFormat::Gcc ? formatGcc(d) : formatGithub(d);
        std::fprintf(m_out, "%s\n", line.c_str());
        std::fflush(m_out);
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
