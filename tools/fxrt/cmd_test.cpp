// `fxrt test`: renders every case of a golden-image manifest and compares it with its
// golden (tolerances, never hashes). One line per case with its diagnostics under it, a
// summary, an HTML report showing golden/actual/diff side by side (goldens copied beside
// it), actual and diff PNGs, and on request JUnit XML and JSON reports for CI.
#include <fmt/format.h>

#include <fnmatch.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <set>

#include "commands.h"
#include "fxrt/core/file_system.h"
#include "fxrt/core/output_policy.h"
#include "fxrt/core/path_sandbox.h"
#include "fxrt/image/html_report.h"
#include "fxrt/image/image_compare.h"
#include "fxrt/image/image_io.h"
#include "render_session.h"
#include "test_manifest.h"
#include "test_reports.h"

namespace fxrt::cli {

std::optional<ContextKind> parseContextKind(const std::string& text);

namespace {

namespace fs = std::filesystem;

// A pattern with glob characters is a glob; plain text matches as a substring.
bool matchesFilter(const std::string& name, const std::string& pattern) {
    if (pattern.find_first_of("*?[") == std::string::npos) return name.find(pattern) != std::string::npos;
    return fnmatch(pattern.c_str(), name.c_str(), 0) == 0;
}

std::string safeFileName(const std::string& name) {
    std::string out;
    for (unsigned char c : name) out += (std::isalnum(c) || c == '_' || c == '-' || c == '.') ? char(c) : '_';
    if (out.empty() || out == "." || out == "..") out = "_" + out;
    return out;
}

// "K/N", 1 <= K <= N <= 100000, digits only.
std::optional<std::pair<uint32_t, uint32_t>> parseShard(const std::string& text) {
    const size_t slash = text.find('/');
    if (slash == std::string::npos) return std::nullopt;
    auto number = [](std::string_view digits) -> std::optional<uint32_t> {
        if (digits.empty() || digits.size() > 6) return std::nullopt;
        uint32_t v = 0;
        for (char c : digits) {
            if (c < '0' || c > '9') return std::nullopt;
            v = v * 10 + uint32_t(c - '0');
        }
        return v;
    };
    auto k = number(std::string_view(text).substr(0, slash));
    auto n = number(std::string_view(text).substr(slash + 1));
    if (!k || !n || *n < 1 || *n > 100000 || *k < 1 || *k > *n) return std::nullopt;
    return std::make_pair(*k, *n);
}

// What a run of `fxrt test` wrote into its output folder is listed in this file, so the next
// run removes exactly those files (the previous run's images and report) and never a file
// the user put there, whatever its name.
constexpr const char* kWrittenList = ".fxrt-test-output";

bool isFxrtOutputName(const std::string& rel) {
    auto endsWith = [&](std::string_view s) { return rel.size() >= s.size() && rel.compare(rel.size() - s.size(), s.size(), s) == 0; };
    if (rel.find("..") != std::string::npos || rel.empty() || rel[0] == '/') return false;
    if (rel == "report.html") return true;
    if (rel.find('/') == std::string::npos) return endsWith(".actual.png") || endsWith(".diff.png");
    return rel.rfind("golden/", 0) == 0 && rel.find('/', 7) == std::string::npos && endsWith(".png");
}

class OutputFolder {
public:
    explicit OutputFolder(fs::path dir) : m_dir(std::move(dir)) {}

    // Removes the files the previous run listed (regular files with fxrt's names only, never
    // one of `keep`: a golden or input that a later manifest put there) and starts a new list.
    void clearPrevious(const std::vector<std::string>& keep) {
        std::set<std::string> kept;
        for (const auto& k : keep) kept.insert(PathSandbox::resolved(k));
        std::ifstream in(m_dir / kWrittenList);
        std::string rel;
        std::error_code ec;
        while (std::getline(in, rel)) {
            if (!isFxrtOutputName(rel)) continue;
            const fs::path p = m_dir / rel;
            if (fs::symlink_status(p, ec).type() == fs::file_type::regular && !kept.count(PathSandbox::resolved(p.string())))
                fs::remove(p, ec);
        }
        in.close();
        fs::remove(m_dir / "golden", ec);  // only when empty
        std::ofstream(m_dir / kWrittenList, std::ios::trunc);
    }

    void record(const std::string& path) {
        const std::string rel = fs::path(path).lexically_relative(m_dir).generic_string();
        if (!isFxrtOutputName(rel)) return;
        std::ofstream(m_dir / kWrittenList, std::ios::app) << rel << "\n";
    }

    const fs::path& dir() const { return m_dir; }

private:
    fs::path m_dir;
};

std::string plural(size_t n, const char* word) { return fmt::format("{} {}{}", n, word, n == 1 ? "" : "s"); }

double secondsSince(std::chrono::steady_clock::time_point start) {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

}  // namespace

int runTest(const ParsedArgs& args) {
    const auto started = std::chrono::steady_clock::now();
    if (args.positionals.size() != 1) return usageError("test", "give exactly one manifest");
    const std::string manifestPath = args.positionals[0];
    ContextKind kind = ContextKind::OSMesa;
    if (auto c = args.value("context")) {
        auto parsed = parseContextKind(*c);
        if (!parsed) return usageError("test", fmt::format("--context must be osmesa or egl, not '{}'", *c));
        kind = *parsed;
    }
    DiagnosticsFormat format = DiagnosticsFormat::Gcc;
    if (auto f = args.value("diagnostics-format")) {
        auto parsed = parseDiagnosticsFormat(*f);
        if (!parsed) return usageError("test", fmt::format("--diagnostics-format must be gcc, json or github, not '{}'", *f));
        format = *parsed;
    }
    TestRun run;
    run.manifest = manifestPath;
    run.timestamp = isoTimestampUtc();
    if (auto s = args.value("shard")) {
        run.shard = parseShard(*s);
        if (!run.shard) return usageError("test", fmt::format("--shard must be K/N with 1 <= K <= N, not '{}'", *s));
    }
    const std::optional<std::string> junitPath = args.value("junit");
    const std::optional<std::string> jsonPath = args.value("json");
    if ((junitPath && junitPath->empty()) || (jsonPath && jsonPath->empty()))
        return usageError("test", "--junit and --json need a file name");
    run.updateGoldens = args.has("update-goldens");
    const bool update = run.updateGoldens;
    const std::string filter = args.value("filter").value_or("");
    OutputFolder folder(fs::path(args.value("out").value_or("fxrt-test-output")));
    const OutputFolder& out = folder;
    run.outDir = out.dir().string();

    DiagnosticReporter reporter(format);
    const LoadOptions loadOptions = loadOptionsFrom(args);
    std::vector<std::string> inputs = {manifestPath};

    // Every way out writes the reports asked for, so a CI system never reads a stale file or
    // none: a manifest with errors is a suite error in JUnit, not an empty pass.
    auto finish = [&](int code) {
        run.seconds = secondsSince(started);
        Diagnostics io;
        if (junitPath) writeReportFile(*junitPath, junitXml(run), inputs, io);
        if (jsonPath)
            writeReportFile(*jsonPath,
                            testRunJson(run).dump(2, ' ', false, nlohmann::ordered_json::error_handler_t::replace) + "\n",
                            inputs, io);
        reporter.report(io);
        reporter.finish();
        return io.hasErrors() && code == kExitOk ? kExitError : code;
    };
    auto runError = [&](const Diagnostics& d) {
        run.diagnostics.append(d);
        reporter.report(d);
    };

    TestManifest manifest = loadTestManifest(manifestPath, {loadOptions.root, loadOptions.allowPathsOutside});
    runError(manifest.diagnostics);
    if (manifest.diagnostics.hasErrors()) return finish(kExitError);

    const std::vector<std::string> wanted = args.all("case");
    for (const std::string& name : wanted) {
        bool found = false;
        std::vector<std::string_view> names;
        for (const auto& c : manifest.cases) {
            found = found || c.name == name;
            names.push_back(c.name);
        }
        if (!found) {
            const std::string best = closestMatch(name, names);
            return usageError("test", fmt::format("--case '{}': {} has no such case{}", name, manifestPath,
                                                  best.empty() ? "" : fmt::format(" (did you mean '{}'?)", best)));
        }
    }
    std::vector<const TestCase*> selected;
    size_t matching = 0;
    for (size_t i = 0; i < manifest.cases.size(); ++i) {
        const TestCase& c = manifest.cases[i];
        if (!filter.empty() && !matchesFilter(c.name, filter)) continue;
        if (!wanted.empty() && std::find(wanted.begin(), wanted.end(), c.name) == wanted.end()) continue;
        ++matching;
        // Shards split by the case's index in the manifest: stable whatever is filtered.
        if (run.shard && i % run.shard->second != run.shard->first - 1) continue;
        selected.push_back(&c);
    }
    if (matching == 0) {
        Diagnostics none;
        none.error({manifestPath, 0, 0}, filter.empty() && wanted.empty() ? "the manifest has no cases"
                                                                          : "no case matches --filter/--case");
        runError(none);
        return finish(kExitError);
    }
    if (selected.empty()) {
        // More shards than cases: this shard has nothing to run, which is not a failure.
        std::printf("shard %u/%u: no case (of %zu selected)\n0 passed, 0 failed\n", run.shard->first, run.shard->second,
                    matching);
        return finish(kExitOk);
    }

    Diagnostics setup;
    std::unique_ptr<RenderSession> session = RenderSession::create(kind, setup);
    runError(setup);
    if (!session) return finish(kExitError);
    std::error_code ec;
    fs::create_directories(out.dir(), ec);
    if (ec) {
        Diagnostics mkdir;
        mkdir.error({out.dir().string(), 0, 0}, "cannot create folder: " + ec.message());
        runError(mkdir);
        return finish(kExitError);
    }
    std::vector<std::string> keep = {manifestPath};
    for (const auto& c : manifest.cases) {
        keep.push_back(c.goldenPath);
        keep.push_back(c.request.effectPath);
        for (const auto& t : c.request.textures) keep.push_back(t.path);
    }
    folder.clearPrevious(keep);
    run.renderer = session->renderer();
    std::printf("renderer: %s\n", run.renderer.c_str());
    if (run.shard)
        std::printf("shard %u/%u: %zu of %zu cases\n", run.shard->first, run.shard->second, selected.size(), matching);

    std::set<std::string> bases;
    std::vector<ReportCase> report;
    for (const TestCase* tc : selected) {
        const auto caseStarted = std::chrono::steady_clock::now();
        CaseOutcome o;
        o.name = tc->name;
        o.location = tc->location;
        o.tolerance = tc->tolerance;
        o.goldenPath = tc->goldenPath;
        Diagnostics& io = o.diagnostics;
        std::string base = safeFileName(tc->name);
        for (int n = 2; !bases.insert(base).second; ++n) base = safeFileName(tc->name) + "-" + std::to_string(n);
        auto failWith = [&](std::string kind, std::string why) {
            o.status = CaseStatus::Failed;
            o.failureKind = std::move(kind);
            o.message = std::move(why);
        };

        RenderRequest request = tc->request;
        // The manifest's -I/-D first, the command line's after them (a -D wins over a define
        // of the same name in the manifest).
        for (const auto& dir : loadOptions.includeDirs) request.loadOptions.includeDirs.push_back(dir);
        for (const auto& define : loadOptions.defines) mergeDefine(request.loadOptions.defines, define);
        request.loadOptions.allowPathsOutside = loadOptions.allowPathsOutside;
        request.loadOptions.root = loadOptions.root.empty() ? PathSandbox::defaultRoot(manifestPath) : loadOptions.root;
        RenderOutput r = session->render(request);
        io.append(r.diagnostics);
        o.technique = r.technique;
        o.missingTextures = r.missingTextures;
        inputs.insert(inputs.end(), r.inputs.begin(), r.inputs.end());
        std::vector<std::string> caseInputs = r.inputs;
        caseInputs.push_back(manifestPath);
        const std::string actualPath = (out.dir() / (base + ".actual.png")).string();
        const std::string goldenCopy = (out.dir() / "golden" / (base + ".png")).string();
        auto copyGolden = [&] {
            std::vector<std::string> copyInputs = caseInputs;
            copyInputs.push_back(tc->goldenPath);
            if (outputRefusal(goldenCopy, copyInputs)) return;  // never onto an input or the golden itself
            DiskFileSystem disk;
            auto bytes = disk.readFile(tc->goldenPath);
            if (!bytes) return;
            fs::create_directories(fs::path(goldenCopy).parent_path(), ec);
            Diagnostics ignored;  // the report then shows "no golden"; the case's result stands
            if (writeFileAtomically(goldenCopy, *bytes, ignored)) {
                folder.record(goldenCopy);
                o.goldenCopy = goldenCopy;
            }
        };
        auto firstError = [&]() -> std::string {
            for (const auto& d : r.diagnostics.items())
                if (d.severity == Severity::Error) return d.message;
            return {};
        };

        if (!r.image) {
            failWith("no-render", "could not render: " + firstError());
        } else if (auto refusal = outputRefusal(update ? tc->goldenPath : actualPath, caseInputs)) {
            failWith("output", *refusal + "; nothing written");
        } else if (PathSandbox::resolved(actualPath) == PathSandbox::resolved(tc->goldenPath)) {
            failWith("output", fmt::format("golden {} is where the actual image goes; name another golden or --out",
                                           tc->goldenPath));
        } else {
            if (writePngFile(*r.image, actualPath, io)) {
                folder.record(actualPath);
                o.actualPath = actualPath;
            }
            if (r.diagnostics.hasErrors()) {
                // Drawn, but wrong (an error texture, a GL error, ...): never a pass, never a golden.
                failWith("render-error", fmt::format("the render had {}: {}{}", plural(r.diagnostics.errorCount(), "error"),
                                                     firstError(), update ? "; no golden written" : ""));
            } else if (update) {
                fs::create_directories(fs::path(tc->goldenPath).parent_path(), ec);
                if (writePngFile(*r.image, tc->goldenPath, io)) {
                    o.status = CaseStatus::Updated;
                    o.message = "golden updated: " + tc->goldenPath;
                } else {
                    failWith("output", "could not write the golden " + tc->goldenPath);
                }
            } else if (ImageReadResult golden = readImageFile(tc->goldenPath); !golden.image) {
                io.append(golden.diagnostics);
                failWith("no-golden", fmt::format("golden {} unreadable or missing (create it with --update-goldens)",
                                                  tc->goldenPath));
            } else {
                CompareResult cmp = compareImages(*golden.image, *r.image, tc->tolerance);
                o.message = cmp.summary;
                if (cmp.passed) {
                    o.status = CaseStatus::Passed;
                } else {
                    failWith("mismatch", cmp.summary);
                    if (!cmp.diff.empty()) {
                        const std::string diffPath = (out.dir() / (base + ".diff.png")).string();
                        if (writePngFile(cmp.diff, diffPath, io)) {
                            folder.record(diffPath);
                            o.diffPath = diffPath;
                        }
                    }
                }
                cmp.diff = Image();
                o.comparison = std::move(cmp);
            }
        }
        if (o.status != CaseStatus::Failed && io.hasErrors()) failWith("output", "writing its output failed");
        copyGolden();
        o.seconds = secondsSince(caseStarted);

        // The case's line, then its diagnostics under it.
        switch (o.status) {
        case CaseStatus::Passed: std::printf("PASS %s (%s)\n", o.name.c_str(), o.message.c_str()); break;
        case CaseStatus::Updated: std::printf("UPDATED %s -> %s\n", o.name.c_str(), o.goldenPath.c_str()); break;
        case CaseStatus::Failed:
            std::printf("FAIL %s: %s%s\n", o.name.c_str(), o.message.c_str(),
                        o.diffPath.empty() ? "" : fmt::format(" (diff: {})", o.diffPath).c_str());
            break;
        }
        std::fflush(stdout);
        reporter.report(o.diagnostics);

        ReportCase rc;
        rc.name = o.name;
        rc.passed = o.status != CaseStatus::Failed;
        rc.updated = o.status == CaseStatus::Updated;
        rc.message = o.message;
        rc.goldenPath = o.goldenCopy;
        rc.actualPath = o.actualPath;
        rc.diffPath = o.diffPath;
        report.push_back(std::move(rc));
        run.cases.push_back(std::move(o));
    }

    size_t passed = 0, failed = 0, updated = 0;
    for (const auto& c : run.cases) (c.status == CaseStatus::Passed ? passed : c.status == CaseStatus::Updated ? updated : failed) += 1;
    const std::string reportPath = (out.dir() / "report.html").string();
    Diagnostics io;
    std::string title = "fxrt test " + manifestPath;
    if (run.shard) title += fmt::format(" (shard {}/{})", run.shard->first, run.shard->second);
    if (writeHtmlReport(reportPath, title, report, io)) {
        folder.record(reportPath);
        std::printf("report: %s\n", reportPath.c_str());
    }
    runError(io);
    if (update)
        std::printf("%zu updated, %zu failed\n", updated, failed);
    else
        std::printf("%zu passed, %zu failed\n", passed, failed);
    std::fflush(stdout);
    return finish(failed == 0 && !io.hasErrors() ? kExitOk : kExitError);
}

}  // namespace fxrt::cli
