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
    size_t passed = 0, failed = 0, updated = 0;
    for (const auto& c : cases) (c.updated ? updated : c.passed ? passed : failed) += 1;
    std::string html;
    html += "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n";
    html += fmt::format("<title>{}</title>\n", escapeHtml(title));
    html +=
        "<style>body{font-family:sans-serif;margin:1em}table{border-collapse:collapse}"
        "td,th{border:1px solid #ccc;padding:4px;vertical-align:top;text-align:center}"
        "img{image-rendering:pixelated;min-width:128px;max-width:384px;background:"
        "repeating-conic-gradient(#ddd 0 25%,#fff 0 50%) 0 0/16px 16px}"
        ".pass{color:#080}.fail{color:#c00}.none{color:#888}.summary{font-size:120%}</style>\n</head>\n<body>\n";
    const std::string counts = updated > 0 && passed == 0 ? fmt::format("{} updated, {} failed", updated, failed)
                               : updated > 0 ? fmt::format("{} passed, {} updated, {} failed", passed, updated, failed)
                                             : fmt::format("{} passed, {} failed", passed, failed);
    html += fmt::format("<h1>{}</h1>\n<p class=\"summary {}\">{} case{}: {}</p>\n", escapeHtml(title),
                        failed ? "fail" : "pass", cases.size(), cases.size() == 1 ? "" : "s", counts);
    if (failed) {
        html += "<p>failed:";
        for (const auto& c : cases)
            if (!c.passed && !c.updated) html += fmt::format(" <a href=\"#{0}\">{1}</a>", escapeUrl(c.name), escapeHtml(c.name));
        html += "</p>\n";
    }
    html += "<table>\n<tr><th>case</th><th>golden</th><th>actual</th><th>diff</th></tr>\n";
    for (const bool failures : {true, false}) {
        for (const auto& c : cases) {
            if ((!c.passed && !c.updated) != failures) continue;
            const char* status = c.updated ? "updated" : c.passed ? "passed" : "FAILED";
            html += fmt::format("<tr id=\"{}\"><td><b>{}</b><br><span class=\"{}\">{}</span><br>{}</td>", escapeUrl(c.name),
                                escapeHtml(c.name), failures ? "fail" : "pass", status, escapeHtml(c.message));
            html += imageCell("golden", c.goldenPath, reportDir);
            html += imageCell("actual", c.actualPath, reportDir);
            html += imageCell("diff", c.diffPath, reportDir);
            html += "</tr>\n";
        }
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
