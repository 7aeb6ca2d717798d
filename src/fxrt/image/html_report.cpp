#include "fxrt/image/html_report.h"

#include <fmt/format.h>

#include <cctype>
#include <filesystem>

#include "fxrt/image/image_io.h"

namespace fxrt {

namespace {

std::string escapeHtml(const std::string& text) {
    std::string out;
    out.reserve(text.size());
    for (char c : text) {
        switch (c) {
        case '&': out += "&amp;"; break;
        case '<': out += "&lt;"; break;
        case '>': out += "&gt;"; break;
        case '"': out += "&quot;"; break;
        case '\'': out += "&#39;"; break;
        default: out += c;
        }
    }
    return out;
}

// Percent-encodes what would break an href/src attribute; keeps '/' so folders work.
std::string escapeUrl(const std::string& path) {
    std::string out;
    for (unsigned char c : path) {
        if (std::isalnum(c) || c == '/' || c == '.' || c == '-' || c == '_' || c == '~')
            out += char(c);
        else
            out += fmt::format("%{:02X}", c);
    }
    return out;
}

std::string relativeTo(const std::string& path, const std::string& dir) {
    namespace fs = std::filesystem;
    std::error_code ec;
    const fs::path abs = fs::absolute(path, ec);
    if (ec) return path;
    const fs::path base = fs::absolute(dir.empty() ? "." : dir, ec);
    if (ec) return path;
    const fs::path rel = abs.lexically_normal().lexically_relative(base.lexically_normal());
    return rel.empty() ? path : rel.generic_string();
}

std::string imageCell(const std::string& label, const std::string& path, const std::string& reportDir) {
    if (path.empty()) return fmt::format("<td class=\"none\">no {}</td>", escapeHtml(label));
    const std::string rel = relativeTo(path, reportDir);
    return fmt::format("<td><a href=\"{0}\"><img src=\"{0}\" alt=\"{1}\"></a><br>{1}</td>", escapeUrl(rel),
                       escapeHtml(label));
}

}  // namespace

std::string renderHtmlReport(const std::string& title, const std::vector<ReportCase>& cases,
                             const std::string& reportDir) {
    size_t passed = 0;
    for (const auto& c : cases) passed += c.passed ? 1 : 0;
    std::string html;
    html += "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n";
    html += fmt::format("<title>{}</title>\n", escapeHtml(title));
    html +=
        "<style>body{font-family:sans-serif;margin:1em}table{border-collapse:collapse}"
        "td,th{border:1px solid #ccc;padding:4px;vertical-align:top;text-align:center}"
        "img{image-rendering:pixelated;min-width:128px;max-width:384px;background:"
        "repeating-conic-gradient(#ddd 0 25%,#fff 0 50%) 0 0/16px 16px}"
        ".pass{color:#080}.fail{color:#c00}.none{color:#888}</style>\n</head>\n<body>\n";
    html += fmt::format("<h1>{}</h1>\n<p>{} passed, {} failed</p>\n", escapeHtml(title), passed,
                        cases.size() - passed);
    html += "<table>\n<tr><th>case</th><th>golden</th><th>actual</th><th>diff</th></tr>\n";
    for (const auto& c : cases) {
        html += fmt::format("<tr><td><b>{}</b><br><span class=\"{}\">{}</span><br>{}</td>", escapeHtml(c.name),
                            c.passed ? "pass" : "fail", c.passed ? "passed" : "FAILED", escapeHtml(c.message));
        html += imageCell("golden", c.goldenPath, reportDir);
        html += imageCell("actual", c.actualPath, reportDir);
        html += imageCell("diff", c.diffPath, reportDir);
        html += "</tr>\n";
    }
    html += "</table>\n</body>\n</html>\n";
    return html;
}

bool writeHtmlReport(const std::string& path, const std::string& title, const std::vector<ReportCase>& cases,
                     Diagnostics& diagnostics) {
    const std::filesystem::path p(path);
    const std::string dir = p.has_parent_path() ? p.parent_path().string() : ".";
    return writeFileAtomically(path, renderHtmlReport(title, cases, dir), diagnostics);
}

}  // namespace fxrt
