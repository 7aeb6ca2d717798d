#include "test_reports.h"

#include <fmt/format.h>

#include <cmath>
#include <ctime>
#include <filesystem>

#include "diagnostics_output.h"
#include "fxrt/core/output_policy.h"
#include "fxrt/image/image_io.h"

namespace fxrt::cli {

std::string_view toString(CaseStatus status) {
    switch (status) {
    case CaseStatus::Passed: return "passed";
    case CaseStatus::Failed: return "failed";
    case CaseStatus::Updated: return "updated";
    }
    return "failed";
}

namespace {

// Invalid UTF-8 (a hostile effect's bytes in a diagnostic) becomes U+FFFD, as the JSON
// report does it.
std::string validUtf8(const std::string& text) {
    const std::string quoted = nlohmann::json(text).dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
    return nlohmann::json::parse(quoted).get<std::string>();
}

// XML 1.0 attribute values and text: markup escaped, control characters XML cannot carry
// replaced; in attributes newlines and tabs are written as references so they survive.
std::string escapeXml(const std::string& raw, bool attribute = true) {
    const std::string text = validUtf8(raw);
    std::string out;
    out.reserve(text.size());
    for (unsigned char c : text) {
        switch (c) {
        case '&': out += "&amp;"; break;
        case '<': out += "&lt;"; break;
        case '>': out += "&gt;"; break;
        case '"': out += attribute ? "&quot;" : "\""; break;
        case '\n': out += attribute ? "&#10;" : "\n"; break;
        case '\t': out += attribute ? "&#9;" : "\t"; break;
        case '\r': out += "&#13;"; break;
        default: out += c < 0x20 ? '?' : char(c);
        }
    }
    return out;
}

std::string escapeXmlText(const std::string& text) { return escapeXml(text, false); }

std::string seconds(double s) { return fmt::format("{:.3f}", s); }

std::string figures(const CaseOutcome& c) {
    return c.comparison ? c.comparison->summary : c.message;
}

std::string classNameOf(const std::string& manifest) {
    std::string stem = std::filesystem::path(manifest).stem().string();
    for (char& ch : stem)
        if (ch == '.' || ch == ' ') ch = '_';
    return "fxrt." + (stem.empty() ? std::string("manifest") : stem);
}

nlohmann::ordered_json pathOrNull(const std::string& p) { return p.empty() ? nlohmann::ordered_json() : nlohmann::ordered_json(p); }

}  // namespace

nlohmann::ordered_json diagnosticsJson(const Diagnostics& diagnostics) {
    nlohmann::ordered_json items = nlohmann::ordered_json::array();
    for (const auto& d : diagnostics.items()) items.push_back(toJson(d));
    return items;
}

std::string junitXml(const TestRun& run) {
    size_t failures = 0;
    for (const auto& c : run.cases) failures += c.status == CaseStatus::Failed ? 1 : 0;
    // Errors not of one case (the context could not start, ...) count as a suite error.
    const size_t errors = run.diagnostics.hasErrors() ? 1 : 0;
    const std::string suiteName = run.manifest + (run.shard ? fmt::format(" [shard {}/{}]", run.shard->first, run.shard->second) : "");
    std::string x = "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n";
    x += fmt::format("<testsuites name=\"fxrt test\" tests=\"{}\" failures=\"{}\" errors=\"{}\" skipped=\"0\" time=\"{}\">\n",
                     run.cases.size(), failures, errors, seconds(run.seconds));
    x += fmt::format("  <testsuite name=\"{}\" tests=\"{}\" failures=\"{}\" errors=\"{}\" skipped=\"0\" time=\"{}\" "
                     "timestamp=\"{}\" file=\"{}\">\n",
                     escapeXml(suiteName), run.cases.size(), failures, errors, seconds(run.seconds),
                     escapeXml(run.timestamp), escapeXml(run.manifest));
    x += "    <properties>\n";
    x += fmt::format("      <property name=\"renderer\" value=\"{}\"/>\n", escapeXml(run.renderer));
    x += fmt::format("      <property name=\"output\" value=\"{}\"/>\n", escapeXml(run.outDir));
    if (run.updateGoldens) x += "      <property name=\"update-goldens\" value=\"true\"/>\n";
    x += "    </properties>\n";
    const std::string className = escapeXml(classNameOf(run.manifest));
    for (const auto& c : run.cases) {
        x += fmt::format("    <testcase name=\"{}\" classname=\"{}\" file=\"{}\" line=\"{}\" time=\"{}\"",
                         escapeXml(c.name), className, escapeXml(c.location.file), c.location.line, seconds(c.seconds));
        std::string body;
        if (c.status == CaseStatus::Failed) {
            std::string details = c.message + "\n";
            if (!c.goldenPath.empty()) details += "golden: " + c.goldenPath + "\n";
            if (!c.actualPath.empty()) details += "actual: " + c.actualPath + "\n";
            if (!c.diffPath.empty()) details += "diff: " + c.diffPath + "\n";
            for (const auto& t : c.missingTextures) details += "missing texture: " + t + "\n";
            for (const auto& d : c.diagnostics.items()) details += formatGcc(d) + "\n";
            body += fmt::format("      <failure message=\"{}\" type=\"{}\">{}</failure>\n", escapeXml(figures(c)),
                                escapeXml(c.failureKind.empty() ? "failure" : c.failureKind), escapeXmlText(details));
        }
        // Images as attachments (Jenkins' JUnit attachments plugin and GitLab read this form).
        std::string out = c.status == CaseStatus::Passed || c.status == CaseStatus::Updated ? c.message + "\n" : "";
        for (const std::string* p : {&c.actualPath, &c.diffPath})
            if (!p->empty()) out += "[[ATTACHMENT|" + *p + "]]\n";
        if (!out.empty()) body += "      <system-out>" + escapeXmlText(out) + "</system-out>\n";
        std::string err;
        if (c.status != CaseStatus::Failed)
            for (const auto& d : c.diagnostics.items()) err += formatGcc(d) + "\n";
        if (!err.empty()) body += "      <system-err>" + escapeXmlText(err) + "</system-err>\n";
        x += body.empty() ? "/>\n" : ">\n" + body + "    </testcase>\n";
    }
    if (!run.diagnostics.items().empty()) {
        std::string err;
        for (const auto& d : run.diagnostics.items()) err += formatGcc(d) + "\n";
        x += "    <system-err>" + escapeXmlText(err) + "</system-err>\n";
    }
    x += "  </testsuite>\n</testsuites>\n";
    return x;
}

nlohmann::ordered_json testRunJson(const TestRun& run) {
    using J = nlohmann::ordered_json;
    J doc;
    doc["fxrtTestReport"] = 1;
    doc["manifest"] = run.manifest;
    doc["renderer"] = run.renderer;
    doc["output"] = run.outDir;
    doc["timestamp"] = run.timestamp;
    doc["seconds"] = run.seconds;
    doc["updateGoldens"] = run.updateGoldens;
    doc["shard"] = run.shard ? J{{"index", run.shard->first}, {"count", run.shard->second}} : J();
    size_t passed = 0, failed = 0, updated = 0;
    for (const auto& c : run.cases)
        (c.status == CaseStatus::Passed ? passed : c.status == CaseStatus::Updated ? updated : failed) += 1;
    doc["summary"] = {{"total", run.cases.size()}, {"passed", passed}, {"failed", failed}, {"updated", updated}};
    J cases = J::array();
    for (const auto& c : run.cases) {
        J j;
        j["name"] = c.name;
        j["location"] = {{"file", c.location.file}, {"line", c.location.line}, {"column", c.location.column}};
        j["status"] = std::string(toString(c.status));
        j["failure"] = c.status == CaseStatus::Failed ? J(c.failureKind) : J();
        j["message"] = c.message;
        j["technique"] = pathOrNull(c.technique);
        if (c.comparison) {
            const CompareResult& r = c.comparison.value();
            // PSNR of identical images is infinite, which JSON cannot write: null.
            j["figures"] = {{"sizeMatches", r.sizeMatches},
                            {"maxChannelDiff", r.maxChannelDiff},
                            {"pixelsOver", r.pixelsOver},
                            {"shareOver", r.shareOver},
                            {"psnr", std::isfinite(r.psnr) ? J(r.psnr) : J()}};
        } else {
            j["figures"] = J();
        }
        j["tolerance"] = {{"maxChannelDiff", c.tolerance.maxChannelDiff},
                          {"maxPixelsOver", c.tolerance.maxPixelsOver},
                          {"minPsnr", c.tolerance.minPsnr}};
        j["golden"] = pathOrNull(c.goldenPath);
        j["goldenCopy"] = pathOrNull(c.goldenCopy);
        j["actual"] = pathOrNull(c.actualPath);
        j["diff"] = pathOrNull(c.diffPath);
        j["missingTextures"] = c.missingTextures;
        j["seconds"] = c.seconds;
        j["diagnostics"] = diagnosticsJson(c.diagnostics);
        cases.push_back(std::move(j));
    }
    doc["cases"] = std::move(cases);
    doc["diagnostics"] = diagnosticsJson(run.diagnostics);
    return doc;
}

std::string renderRunJson(const RenderRequest& request, const RenderOutput& result, const std::string& renderer,
                          const std::string& wrote, const Diagnostics& diagnostics, int exitCode) {
    using J = nlohmann::ordered_json;
    J doc;
    doc["fxrtRenderReport"] = 1;
    doc["effect"] = request.effectPath;
    doc["technique"] = pathOrNull(result.technique);
    doc["scene"] = request.scene;
    doc["mesh"] = pathOrNull(request.meshPath);
    doc["width"] = request.width;
    doc["height"] = request.height;
    doc["time"] = request.time;
    doc["renderer"] = pathOrNull(renderer);
    const bool drawn = result.image.has_value();
    doc["frames"] = {{"firstFrameMs", drawn ? J(result.firstFrameMs) : J()},
                     {"medianFrameMs", drawn && request.timedFrames > 0 ? J(result.medianFrameMs) : J()},
                     {"timedFrames", request.timedFrames}};
    doc["output"] = pathOrNull(wrote);
    doc["missingTextures"] = result.missingTextures;
    doc["allowMissingTextures"] = request.allowMissingTextures;
    doc["diagnostics"] = diagnosticsJson(diagnostics);
    doc["errorCount"] = diagnostics.errorCount();
    doc["warningCount"] = diagnostics.warningCount();
    doc["exitCode"] = exitCode;
    return doc.dump(2, ' ', false, J::error_handler_t::replace) + "\n";
}

bool writeReportFile(const std::string& path, const std::string& text, const std::vector<std::string>& inputs,
                     Diagnostics& diagnostics) {
    if (auto refusal = outputRefusal(path, inputs)) {
        diagnostics.error({path, 0, 0}, *refusal + "; nothing written");
        return false;
    }
    const std::filesystem::path p(path);
    if (p.has_parent_path()) {
        std::error_code ec;
        std::filesystem::create_directories(p.parent_path(), ec);
    }
    return writeFileAtomically(path, text, diagnostics);
}

std::string isoTimestampUtc() {
    const std::time_t now = std::time(nullptr);
    std::tm tm{};
    gmtime_r(&now, &tm);
    char buffer[32];
    std::strftime(buffer, sizeof buffer, "%Y-%m-%dT%H:%M:%SZ", &tm);
    return buffer;
}

}  // namespace fxrt::cli
