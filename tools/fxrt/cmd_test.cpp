// `fxrt test`: renders every case of a golden-image manifest and compares it with its
// golden (tolerances, never hashes). One line per case, a summary, an HTML report showing
// golden/actual/diff side by side; actual and diff PNGs for every failure.
#include <fmt/format.h>

#include <fnmatch.h>

#include <cstdio>
#include <filesystem>

#include "commands.h"
#include "fxrt/core/output_policy.h"
#include "fxrt/core/path_sandbox.h"
#include "fxrt/image/html_report.h"
#include "fxrt/image/image_compare.h"
#include "fxrt/image/image_io.h"
#include "render_session.h"
#include "test_manifest.h"

namespace fxrt::cli {

std::optional<ContextKind> parseContextKind(const std::string& text);

namespace {

// A pattern with glob characters is a glob; plain text matches as a substring.
bool matchesFilter(const std::string& name, const std::string& pattern) {
    if (pattern.find_first_of("*?[") == std::string::npos) return name.find(pattern) != std::string::npos;
    return fnmatch(pattern.c_str(), name.c_str(), 0) == 0;
}

std::string safeFileName(const std::string& name) {
    std::string out;
    for (unsigned char c : name) out += (std::isalnum(c) || c == '_' || c == '-' || c == '.') ? char(c) : '_';
    return out.empty() ? std::string("_") : out;
}

}  // namespace

int runTest(const ParsedArgs& args) {
    namespace fs = std::filesystem;
    if (args.positionals.size() != 1) return usageError("test", "give exactly one manifest");
    ContextKind kind = ContextKind::OSMesa;
    if (auto c = args.value("context")) {
        auto parsed = parseContextKind(*c);
        if (!parsed) return usageError("test", fmt::format("--context must be osmesa or egl, not '{}'", *c));
        kind = *parsed;
    }
    const bool update = args.has("update-goldens");
    const std::string filter = args.value("filter").value_or("");
    const fs::path outDir = args.value("out").value_or("fxrt-test-output");

    DiagnosticReporter reporter(DiagnosticsFormat::Gcc);
    const LoadOptions loadOptions = loadOptionsFrom(args);
    TestManifest manifest = loadTestManifest(args.positionals[0], {loadOptions.root, loadOptions.allowPathsOutside});
    reporter.report(manifest.diagnostics);
    if (manifest.diagnostics.hasErrors()) return kExitError;

    std::vector<const TestCase*> selected;
    for (const auto& c : manifest.cases)
        if (filter.empty() || matchesFilter(c.name, filter)) selected.push_back(&c);
    if (selected.empty()) {
        std::fprintf(stderr, "fxrt test: no case matches%s\n", filter.empty() ? "" : (" --filter " + filter).c_str());
        return kExitError;
    }

    Diagnostics setup;
    std::unique_ptr<RenderSession> session = RenderSession::create(kind, setup);
    reporter.report(setup);
    if (!session) return kExitError;
    std::error_code ec;
    fs::create_directories(outDir, ec);
    if (ec) {
        reporter.report(Diagnostic{Severity::Error, {outDir.string(), 0, 0}, "cannot create folder: " + ec.message()});
        return kExitError;
    }
    std::printf("renderer: %s\n", session->renderer().c_str());

    size_t passed = 0, failed = 0;
    std::vector<ReportCase> report;
    for (const TestCase* tc : selected) {
        ReportCase rc;
        rc.name = tc->name;
        rc.goldenPath = tc->goldenPath;
        auto fail = [&](const std::string& why) {
            ++failed;
            rc.passed = false;
            rc.message = why;
            std::printf("FAIL %s: %s\n", tc->name.c_str(), why.c_str());
        };
        RenderRequest request = tc->request;
        request.loadOptions.includeDirs = loadOptions.includeDirs;
        request.loadOptions.defines = loadOptions.defines;
        request.loadOptions.allowPathsOutside = loadOptions.allowPathsOutside;
        request.loadOptions.root = loadOptions.root.empty() ? PathSandbox::defaultRoot(args.positionals[0]) : loadOptions.root;
        RenderOutput r = session->render(request);
        reporter.report(r.diagnostics);
        if (!r.image) {
            rc.goldenPath = fs::exists(tc->goldenPath) ? tc->goldenPath : "";
            fail("could not render (diagnostics above)");
            report.push_back(rc);
            continue;
        }
        const std::string base = safeFileName(tc->name);
        const std::string actualPath = (outDir / (base + ".actual.png")).string();
        std::vector<std::string> inputs = r.inputs;
        inputs.push_back(args.positionals[0]);
        if (auto refusal = outputRefusal(update ? tc->goldenPath : actualPath, inputs)) {
            fail(*refusal + "; nothing written");
            report.push_back(rc);
            continue;
        }
        if (PathSandbox::resolved(actualPath) == PathSandbox::resolved(tc->goldenPath)) {
            fail(fmt::format("golden {} is where the actual image goes; name another golden or --out", tc->goldenPath));
            report.push_back(rc);
            continue;
        }
        Diagnostics io;
        if (writePngFile(*r.image, actualPath, io)) rc.actualPath = actualPath;
        if (r.diagnostics.hasErrors()) {
            // Drawn, but wrong (an error texture, ...): never a pass, never a golden.
            rc.goldenPath = fs::exists(tc->goldenPath) ? tc->goldenPath : "";
            fail(update ? "the render had errors (diagnostics above); no golden written"
                        : "the render had errors (diagnostics above)");
            reporter.report(io);
            report.push_back(rc);
            continue;
        }

        if (update) {
            fs::create_directories(fs::path(tc->goldenPath).parent_path(), ec);
            if (writePngFile(*r.image, tc->goldenPath, io)) {
                ++passed;
                rc.passed = true;
                rc.message = "golden updated";
                std::printf("UPDATED %s -> %s\n", tc->name.c_str(), tc->goldenPath.c_str());
            } else {
                fail("could not write the golden");
            }
            reporter.report(io);
            report.push_back(rc);
            continue;
        }
        ImageReadResult golden = readImageFile(tc->goldenPath);
        if (!golden.image) {
            rc.goldenPath.clear();
            reporter.report(golden.diagnostics);
            fail(fmt::format("golden {} unreadable or missing (create it with --update-goldens)", tc->goldenPath));
            reporter.report(io);
            report.push_back(rc);
            continue;
        }
        CompareResult cmp = compareImages(*golden.image, *r.image, tc->tolerance);
        if (cmp.passed) {
            ++passed;
            rc.passed = true;
            rc.message = cmp.summary;
            std::printf("PASS %s (%s)\n", tc->name.c_str(), cmp.summary.c_str());
        } else {
            if (!cmp.diff.empty()) {
                const std::string diffPath = (outDir / (base + ".diff.png")).string();
                if (writePngFile(cmp.diff, diffPath, io)) rc.diffPath = diffPath;
            }
            fail(cmp.summary);
        }
        reporter.report(io);
        report.push_back(rc);
    }
    const std::string reportPath = (outDir / "report.html").string();
    Diagnostics io;
    if (writeHtmlReport(reportPath, "fxrt test " + args.positionals[0], report, io))
        std::printf("report: %s\n", reportPath.c_str());
    reporter.report(io);
    std::printf("%zu passed, %zu failed\n", passed, failed);
    return failed == 0 && !io.hasErrors() ? kExitOk : kExitError;
}

}  // namespace fxrt::cli
