// fxrt image: the HTML page that shows golden, actual and diff images side by side.
//
// `fxrt test` writes one after a run so a failing golden can be judged by eye without
// tools. Image paths are written relative to the report's folder, so the report and its
// images can be moved or archived together (CI artifacts; `fxrt test` copies the goldens
// into the report's folder for that). A summary comes first, then the failed cases, then
// the others, each group in the order given. Written atomically; a failure is a Diagnostic.
#pragma once

#include <string>
#include <vector>

#include "fxrt/core/diagnostic.h"

namespace fxrt {

struct ReportCase {
    std::string name;
    bool passed = false;
    std::string message;     // the comparison summary or the reason it could not run
    std::string goldenPath;  // any of the three may be empty (e.g. no golden yet)
    std::string actualPath;
    std::string diffPath;
    bool updated = false;    // --update-goldens wrote this case's golden (counted apart from passed)
};

// The page as text; paths are made relative to `reportDir`.
std::string renderHtmlReport(const std::string& title, const std::vector<ReportCase>& cases,
                             const std::string& reportDir);

bool writeHtmlReport(const std::string& path, const std::string& title, const std::vector<ReportCase>& cases,
                     Diagnostics& diagnostics);

}  // namespace fxrt
