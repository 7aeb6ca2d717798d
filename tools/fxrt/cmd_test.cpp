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

// The command line of `fxrt test`.
struct TestOptions {
    std::string manifestPath;
    ContextKind kind = ContextKind::OSMesa;
    DiagnosticsFormat format = DiagnosticsFormat::Gcc;
    std::optional<std::pair<uint32_t, uint32_t>> shard;
    std::optional<std::string> junitPath, jsonPath;
    bool update = false;
    std::string filter;
    std::vector<std::string> wanted;  // --case
    fs::path outDir;
};

// Returns the usage error, "" when the command line is good.
std::string parseTestOptions(const ParsedArgs& args, TestOptions& o) {
    if (args.positionals.size() != 1) return "give exactly one manifest";
    o.manifestPath = args.positionals[0];
    if (auto c = args.value("context")) {
        auto parsed = parseContextKind(*c);
        if (!parsed) return fmt::format("--context must be osmesa or egl, not '{}'", *c);
        o.kind = *parsed;
    }
    if (auto f = args.value("diagnostics-format")) {
        auto parsed = parseDiagnosticsFormat(*f);
        if (!parsed) return fmt::format("--diagnostics-format must be gcc, json or github, not '{}'", *f);
        o.format = *parsed;
    }
    if (auto s = args.value("shard")) {
        o.shard = parseShard(*s);
        if (!o.shard) return fmt::format("--shard must be K/N with 1 <= K <= N, not '{}'", *s);
    }
    o.junitPath = args.value("junit");
    o.jsonPath = args.value("json");
    if ((o.junitPath && o.junitPath->empty()) || (o.jsonPath && o.jsonPath->empty())) return "--junit and --json need a file name";
    o.update = args.has("update-goldens");
    o.filter = args.value("filter").value_or("");
    o.wanted = args.all("case");
    o.outDir = fs::path(args.value("out").value_or("fxrt-test-output"));
    return {};
}

void fail(CaseOutcome& o, std::string kind, std::string why) {
    o.status = CaseStatus::Failed;
    o.failureKind = std::move(kind);
    o.message = std::move(why);
}

std::string firstError(const Diagnostics& diagnostics) {
    for (const auto& d : diagnostics.items())
        if (d.severity == Severity::Error) return d.message;
    return {};
}

// The case's line; its diagnostics go under it.
void printCaseLine(const CaseOutcome& o) {
    switch (o.status) {
    case CaseStatus::Passed: std::printf("PASS %s (%s)\n", o.name.c_str(), o.message.c_str()); break;
    case CaseStatus::Updated: std::printf("UPDATED %s -> %s\n", o.name.c_str(), o.goldenPath.c_str()); break;
    case CaseStatus::Failed:
        std::printf("FAIL %s: %s%s\n", o.name.c_str(), o.message.c_str(),
                    o.diffPath.empty() ? "" : fmt::format(" (diff: {})", o.diffPath).c_str());
        break;
    }
    std::fflush(stdout);
}

ReportCase reportCase(const CaseOutcome& o) {
    ReportCase rc;
    rc.name = o.name;
    rc.passed = o.status != CaseStatus::Failed;
    rc.updated = o.status == CaseStatus::Updated;
    rc.message = o.message;
    rc.goldenPath = o.goldenCopy;
    rc.actualPath = o.actualPath;
    rc.diffPath = o.diffPath;
    return rc;
}

// One run of `fxrt test` after its command line was checked.
class TestCommand {
public:
    TestCommand(TestOptions options, LoadOptions loadOptions, std::chrono::steady_clock::time_point started)
        : m_options(std::move(options)), m_load(std::move(loadOptions)), m_started(started), m_folder(m_options.outDir),
          m_reporter(m_options.format), m_inputs{m_options.manifestPath} {
        m_run.manifest = m_options.manifestPath;
        m_run.timestamp = isoTimestampUtc();
        m_run.shard = m_options.shard;
        m_run.updateGoldens = m_options.update;
        m_run.outDir = m_folder.dir().string();
    }

    int run();

private:
    int finish(int code);
    void runError(const Diagnostics& d) {
        m_run.diagnostics.append(d);
        m_reporter.report(d);
    }
    std::string unknownCase(const TestManifest& manifest) const;
    std::vector<const TestCase*> selectCases(const TestManifest& manifest, size_t& matching) const;
    bool prepareOutputFolder(const TestManifest& manifest);
    CaseOutcome runCase(const TestCase& tc, RenderSession& session);
    std::string uniqueBaseName(const std::string& caseName);
    RenderRequest caseRequest(const TestCase& tc) const;
    void judge(CaseOutcome& o, const TestCase& tc, const RenderOutput& r, const std::string& base,
               const std::vector<std::string>& caseInputs);
    void writeGolden(CaseOutcome& o, const TestCase& tc, const Image& image);
    void compareWithGolden(CaseOutcome& o, const TestCase& tc, const Image& image, const std::string& base);
    void copyGolden(CaseOutcome& o, const TestCase& tc, const std::string& base, std::vector<std::string> inputs);
    int summarize(const std::vector<ReportCase>& report);

    const TestOptions m_options;
    const LoadOptions m_load;
    const std::chrono::steady_clock::time_point m_started;
    TestRun m_run;
    OutputFolder m_folder;
    DiagnosticReporter m_reporter;
    std::vector<std::string> m_inputs;  // every file the run read: no report may replace one
    std::set<std::string> m_bases;      // the cases' file names so far
};

int TestCommand::run() {
    TestManifest manifest = loadTestManifest(m_options.manifestPath, {m_load.root, m_load.allowPathsOutside});
    runError(manifest.diagnostics);
    if (manifest.diagnostics.hasErrors()) return finish(kExitError);
    if (std::string error = unknownCase(manifest); !error.empty()) return usageError("test", error);
    size_t matching = 0;
    const std::vector<const TestCase*> selected = selectCases(manifest, matching);
    if (matching == 0) {
        Diagnostics none;
        none.error({m_options.manifestPath, 0, 0}, m_options.filter.empty() && m_options.wanted.empty()
                                                       ? "the manifest has no cases"
                                                       : "no case matches --filter/--case");
        runError(none);
        return finish(kExitError);
    }
    if (selected.empty()) {
        // More shards than cases: this shard has nothing to run, which is not a failure.
        std::printf("shard %u/%u: no case (of %zu selected)\n0 passed, 0 failed\n", m_run.shard->first, m_run.shard->second,
                    matching);
        return finish(kExitOk);
    }

    Diagnostics setup;
    std::unique_ptr<RenderSession> session = RenderSession::create(m_options.kind, setup);
    runError(setup);
    if (!session || !prepareOutputFolder(manifest)) return finish(kExitError);
    m_run.renderer = session->renderer();
    std::printf("renderer: %s\n", m_run.renderer.c_str());
    if (m_run.shard)
        std::printf("shard %u/%u: %zu of %zu cases\n", m_run.shard->first, m_run.shard->second, selected.size(), matching);

    std::vector<ReportCase> report;
    for (const TestCase* tc : selected) {
        CaseOutcome o = runCase(*tc, *session);
        printCaseLine(o);
        m_reporter.report(o.diagnostics);
        report.push_back(reportCase(o));
        m_run.cases.push_back(std::move(o));
    }
    return summarize(report);
}

// Every way out writes the reports asked for, so a CI system never reads a stale file or
// none: a manifest with errors is a suite error in JUnit, not an empty pass.
int TestCommand::finish(int code) {
    m_run.seconds = secondsSince(m_started);
    Diagnostics io;
    if (m_options.junitPath) writeReportFile(*m_options.junitPath, junitXml(m_run), m_inputs, io);
    if (m_options.jsonPath)
        writeReportFile(*m_options.jsonPath,
                        testRunJson(m_run).dump(2, ' ', false, nlohmann::ordered_json::error_handler_t::replace) + "\n",
                        m_inputs, io);
    m_reporter.report(io);
    m_reporter.finish();
    return io.hasErrors() && code == kExitOk ? kExitError : code;
}

// The usage error for a --case the manifest does not have ("" when it has them all).
std::string TestCommand::unknownCase(const TestManifest& manifest) const {
    for (const std::string& name : m_options.wanted) {
        bool found = false;
        std::vector<std::string_view> names;
        for (const auto& c : manifest.cases) {
            found = found || c.name == name;
            names.push_back(c.name);
        }
        if (found) continue;
        const std::string best = closestMatch(name, names);
        return fmt::format("--case '{}': {} has no such case{}", name, m_options.manifestPath,
                           best.empty() ? "" : fmt::format(" (did you mean '{}'?)", best));
    }
    return {};
}

// The cases this shard runs; `matching` counts those --filter and --case select in all shards.
std::vector<const TestCase*> TestCommand::selectCases(const TestManifest& manifest, size_t& matching) const {
    const std::vector<std::string>& wanted = m_options.wanted;
    std::vector<const TestCase*> selected;
    for (size_t i = 0; i < manifest.cases.size(); ++i) {
        const TestCase& c = manifest.cases[i];
        if (!m_options.filter.empty() && !matchesFilter(c.name, m_options.filter)) continue;
        if (!wanted.empty() && std::find(wanted.begin(), wanted.end(), c.name) == wanted.end()) continue;
        ++matching;
        // Shards split by the case's index in the manifest: stable whatever is filtered.
        if (m_run.shard && i % m_run.shard->second != m_run.shard->first - 1) continue;
        selected.push_back(&c);
    }
    return selected;
}

// Creates the folder and removes the previous run's files from it, never a golden, an effect
// or a texture of this manifest.
bool TestCommand::prepareOutputFolder(const TestManifest& manifest) {
    std::error_code ec;
    fs::create_directories(m_folder.dir(), ec);
    if (ec) {
        Diagnostics mkdir;
        mkdir.error({m_folder.dir().string(), 0, 0}, "cannot create folder: " + ec.message());
        runError(mkdir);
        return false;
    }
    std::vector<std::string> keep = {m_options.manifestPath};
    for (const auto& c : manifest.cases) {
        keep.push_back(c.goldenPath);
        keep.push_back(c.request.effectPath);
        for (const auto& t : c.request.textures) keep.push_back(t.path);
    }
    m_folder.clearPrevious(keep);
    return true;
}

CaseOutcome TestCommand::runCase(const TestCase& tc, RenderSession& session) {
    const auto caseStarted = std::chrono::steady_clock::now();
    CaseOutcome o;
    o.name = tc.name;
    o.location = tc.location;
    o.tolerance = tc.tolerance;
    o.goldenPath = tc.goldenPath;
    const std::string base = uniqueBaseName(tc.name);
    RenderOutput r = session.render(caseRequest(tc));
    o.diagnostics.append(r.diagnostics);
    o.technique = r.technique;
    o.missingTextures = r.missingTextures;
    m_inputs.insert(m_inputs.end(), r.inputs.begin(), r.inputs.end());
    std::vector<std::string> caseInputs = r.inputs;
    caseInputs.push_back(m_options.manifestPath);
    judge(o, tc, r, base, caseInputs);
    if (o.status != CaseStatus::Failed && o.diagnostics.hasErrors()) fail(o, "output", "writing its output failed");
    copyGolden(o, tc, base, caseInputs);
    o.seconds = secondsSince(caseStarted);
    return o;
}

// The case's name as a file name, numbered where two cases come out the same.
std::string TestCommand::uniqueBaseName(const std::string& caseName) {
    std::string base = safeFileName(caseName);
    for (int n = 2; !m_bases.insert(base).second; ++n) base = safeFileName(caseName) + "-" + std::to_string(n);
    return base;
}

// The manifest's -I/-D first, the command line's after them (a -D wins over a define of the
// same name in the manifest).
RenderRequest TestCommand::caseRequest(const TestCase& tc) const {
    RenderRequest request = tc.request;
    for (const auto& dir : m_load.includeDirs) request.loadOptions.includeDirs.push_back(dir);
    for (const auto& define : m_load.defines) mergeDefine(request.loadOptions.defines, define);
    request.loadOptions.allowPathsOutside = m_load.allowPathsOutside;
    request.loadOptions.root = m_load.root.empty() ? PathSandbox::defaultRoot(m_options.manifestPath) : m_load.root;
    return request;
}

// Writes the actual image and decides the case: passed, updated or why it failed.
void TestCommand::judge(CaseOutcome& o, const TestCase& tc, const RenderOutput& r, const std::string& base,
                        const std::vector<std::string>& caseInputs) {
    const bool update = m_options.update;
    const std::string actualPath = (m_folder.dir() / (base + ".actual.png")).string();
    if (!r.image) return fail(o, "no-render", "could not render: " + firstError(r.diagnostics));
    if (auto refusal = outputRefusal(update ? tc.goldenPath : actualPath, caseInputs))
        return fail(o, "output", *refusal + "; nothing written");
    if (PathSandbox::resolved(actualPath) == PathSandbox::resolved(tc.goldenPath))
        return fail(o, "output",
                    fmt::format("golden {} is where the actual image goes; name another golden or --out", tc.goldenPath));
    if (writePngFile(*r.image, actualPath, o.diagnostics)) {
        m_folder.record(actualPath);
        o.actualPath = actualPath;
    }
    if (r.diagnostics.hasErrors()) {
        // Drawn, but wrong (an error texture, a GL error, ...): never a pass, never a golden.
        fail(o, "render-error", fmt::format("the render had {}: {}{}", plural(r.diagnostics.errorCount(), "error"),
                                            firstError(r.diagnostics), update ? "; no golden written" : ""));
    } else if (update) {
        writeGolden(o, tc, *r.image);
    } else {
        compareWithGolden(o, tc, *r.image, base);
    }
}

void TestCommand::writeGolden(CaseOutcome& o, const TestCase& tc, const Image& image) {
    std::error_code ec;
    fs::create_directories(fs::path(tc.goldenPath).parent_path(), ec);
    if (writePngFile(image, tc.goldenPath, o.diagnostics)) {
        o.status = CaseStatus::Updated;
        o.message = "golden updated: " + tc.goldenPath;
    } else {
        fail(o, "output", "could not write the golden " + tc.goldenPath);
    }
}

// Passed within the tolerance, or a mismatch with its diff image beside the actual one.
void TestCommand::compareWithGolden(CaseOutcome& o, const TestCase& tc, const Image& image, const std::string& base) {
    ImageReadResult golden = readImageFile(tc.goldenPath);
    if (!golden.image) {
        o.diagnostics.append(golden.diagnostics);
        return fail(o, "no-golden",
                    fmt::format("golden {} unreadable or missing (create it with --update-goldens)", tc.goldenPath));
    }
    CompareResult cmp = compareImages(*golden.image, image, tc.tolerance);
    o.message = cmp.summary;
    if (cmp.passed) {
        o.status = CaseStatus::Passed;
    } else {
        fail(o, "mismatch", cmp.summary);
        const std::string diffPath = (m_folder.dir() / (base + ".diff.png")).string();
        if (!cmp.diff.empty() && writePngFile(cmp.diff, diffPath, o.diagnostics)) {
            m_folder.record(diffPath);
            o.diffPath = diffPath;
        }
    }
    cmp.diff = Image();
    o.comparison = std::move(cmp);
}

// The golden beside report.html, for the report to show; the case's result stands either way.
void TestCommand::copyGolden(CaseOutcome& o, const TestCase& tc, const std::string& base, std::vector<std::string> inputs) {
    const std::string goldenCopy = (m_folder.dir() / "golden" / (base + ".png")).string();
    inputs.push_back(tc.goldenPath);
    if (outputRefusal(goldenCopy, inputs)) return;  // never onto an input or the golden itself
    DiskFileSystem disk;
    auto bytes = disk.readFile(tc.goldenPath);
    if (!bytes) return;
    std::error_code ec;
    fs::create_directories(fs::path(goldenCopy).parent_path(), ec);
    Diagnostics ignored;  // the report then shows "no golden"
    if (writeFileAtomically(goldenCopy, *bytes, ignored)) {
        m_folder.record(goldenCopy);
        o.goldenCopy = goldenCopy;
    }
}

// The HTML report and the summary line.
int TestCommand::summarize(const std::vector<ReportCase>& report) {
    size_t passed = 0, failed = 0, updated = 0;
    for (const auto& c : m_run.cases)
        (c.status == CaseStatus::Passed ? passed : c.status == CaseStatus::Updated ? updated : failed) += 1;
    const std::string reportPath = (m_folder.dir() / "report.html").string();
    Diagnostics io;
    std::string title = "fxrt test " + m_options.manifestPath;
    if (m_run.shard) title += fmt::format(" (shard {}/{})", m_run.shard->first, m_run.shard->second);
    if (writeHtmlReport(reportPath, title, report, io)) {
        m_folder.record(reportPath);
        std::printf("report: %s\n", reportPath.c_str());
    }
    runError(io);
    if (m_options.update)
        std::printf("%zu updated, %zu failed\n", updated, failed);
    else
        std::printf("%zu passed, %zu failed\n", passed, failed);
    std::fflush(stdout);
    return finish(failed == 0 && !io.hasErrors() ? kExitOk : kExitError);
}

}  // namespace

int runTest(const ParsedArgs& args) {
    const auto started = std::chrono::steady_clock::now();
    TestOptions options;
    if (std::string error = parseTestOptions(args, options); !error.empty()) return usageError("test", error);
    TestCommand command(std::move(options), loadOptionsFrom(args), started);
    return command.run();
}

}  // namespace fxrt::cli
