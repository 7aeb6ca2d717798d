// fxrt CLI: the machine-readable reports of `fxrt test` (JUnit XML, JSON) and `fxrt render`
// (JSON), for CI systems.
//
// JUnit XML as Jenkins, GitLab and GitHub test reporters read it: one <testsuite> per
// manifest, one <testcase> per case run, a <failure> whose message carries the comparison
// figures and whose text names the actual and diff images and the case's diagnostics
// (docs/schema/junit.xsd is what the tests check it against). JSON: every case with its
// status, figures, paths and positioned diagnostics (docs/schema/test-report.schema.json,
// docs/schema/render-report.schema.json). Both are written atomically.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "fxrt/core/diagnostic.h"
#include "fxrt/image/image_compare.h"
#include "render_session.h"

namespace fxrt::cli {

enum class CaseStatus { Passed, Failed, Updated };
std::string_view toString(CaseStatus status);

struct CaseOutcome {
    std::string name;
    SourceLocation location;     // the case in the manifest
    CaseStatus status = CaseStatus::Failed;
    // Why it failed, one word: "mismatch", "render-error", "no-render", "no-golden", "output".
    std::string failureKind;
    std::string message;         // the line printed after PASS/FAIL
    std::optional<CompareResult> comparison;  // the figures, when images were compared
    CompareTolerance tolerance;
    std::string technique;       // drawn ("" when nothing was drawn)
    std::string goldenPath;      // the manifest's golden (may not exist)
    std::string goldenCopy;      // its copy beside report.html ("" when none)
    std::string actualPath, diffPath;  // "" when not written
    std::vector<std::string> missingTextures;
    Diagnostics diagnostics;     // everything reported while running this case
    double seconds = 0.0;        // wall time of the case
};

struct TestRun {
    std::string manifest;
    std::string renderer;
    std::string outDir;
    std::optional<std::pair<uint32_t, uint32_t>> shard;  // K, N
    bool updateGoldens = false;
    std::vector<CaseOutcome> cases;  // in manifest order
    Diagnostics diagnostics;         // not of one case (the manifest, the context, the report)
    std::string timestamp;           // ISO 8601, UTC
    double seconds = 0.0;
};

std::string junitXml(const TestRun& run);
// `fxrt render --json`: the frame's facts; `wrote` is the PNG written ("" when none).
std::string renderRunJson(const RenderRequest& request, const RenderOutput& result, const std::string& renderer,
                          const std::string& wrote, const Diagnostics& diagnostics, int exitCode);
nlohmann::ordered_json testRunJson(const TestRun& run);

nlohmann::ordered_json diagnosticsJson(const Diagnostics& diagnostics);

// Writes `text` to `path` atomically, refusing to replace an input (core/output_policy.h).
bool writeReportFile(const std::string& path, const std::string& text, const std::vector<std::string>& inputs,
                     Diagnostics& diagnostics);

std::string isoTimestampUtc();

}  // namespace fxrt::cli
