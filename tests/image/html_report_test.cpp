#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "fxrt/image/html_report.h"

using namespace fxrt;
namespace fs = std::filesystem;

TEST(HtmlReport, ShowsEveryCaseWithRelativeImagePathsAndCounts) {
    const fs::path dir = fs::path(FXRT_BINARY_DIR) / "test-output" / "image" / "report";
    fs::remove_all(dir);
    fs::create_directories(dir / "cases");
    std::vector<ReportCase> cases = {
        {"red sphere", true, "max channel diff 0", (dir / "cases/red.png").string(), (dir / "cases/red.actual.png").string(), ""},
        {"blue <cube>", false, "FAIL: PSNR below 40", (dir / "cases/blue.png").string(),
         (dir / "cases/blue.actual.png").string(), (dir / "cases/blue.diff.png").string()},
    };
    Diagnostics d;
    ASSERT_TRUE(writeHtmlReport((dir / "report.html").string(), "goldens", cases, d));
    std::ifstream in(dir / "report.html");
    std::stringstream ss;
    ss << in.rdbuf();
    const std::string html = ss.str();
    EXPECT_NE(html.find("1 passed, 1 failed"), std::string::npos);
    EXPECT_NE(html.find("src=\"cases/blue.diff.png\""), std::string::npos) << "paths must be relative to the report";
    EXPECT_NE(html.find("blue &lt;cube&gt;"), std::string::npos) << "names must be HTML-escaped";
    EXPECT_EQ(html.find("<cube>"), std::string::npos);
    EXPECT_NE(html.find("no diff"), std::string::npos) << "a missing image is said, not a broken link";
}

TEST(HtmlReport, PathsWithSpacesArePercentEncoded) {
    const std::string html = renderHtmlReport("t", {{"c", false, "", "/r/a b.png", "", ""}}, "/r");
    EXPECT_NE(html.find("src=\"a%20b.png\""), std::string::npos) << html;
}

TEST(HtmlReport, SummaryFirstThenFailuresBeforePasses) {
    const std::vector<ReportCase> cases = {{"first-pass", true, "", "", "", ""},
                                           {"second-fail", false, "", "", "", ""},
                                           {"third-pass", true, "", "", "", ""}};
    const std::string html = renderHtmlReport("t", cases, "/r");
    const size_t summary = html.find("3 cases: 2 passed, 1 failed");
    ASSERT_NE(summary, std::string::npos) << html;
    const size_t fail = html.find("<tr id=\"second-fail\">");
    const size_t pass1 = html.find("<tr id=\"first-pass\">");
    const size_t pass3 = html.find("<tr id=\"third-pass\">");
    ASSERT_NE(fail, std::string::npos) << html;
    EXPECT_LT(summary, fail);
    EXPECT_LT(fail, pass1) << "failures come first";
    EXPECT_LT(pass1, pass3) << "each group keeps the given order";
}

TEST(HtmlReport, UpdatedGoldensAreCountedAsUpdatedNotPassed) {
    ReportCase c{"u", true, "golden updated", "", "", ""};
    c.updated = true;
    const std::string html = renderHtmlReport("t", {c}, "/r");
    EXPECT_NE(html.find("1 case: 1 updated, 0 failed"), std::string::npos) << html;
    EXPECT_EQ(html.find("passed,"), std::string::npos) << html;
}
