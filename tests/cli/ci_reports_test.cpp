// `fxrt test` and `fxrt render` as CI systems use them (label gl): JUnit and JSON reports
// checked by real consumers (xmllint against docs/schema/junit.xsd, python3-junitparser,
// python3-jsonschema against docs/schema/*.schema.json), sharding, --case, the manifest's
// defaults/defines/includeDirs/time/mesh keys, the output folder, and case output order.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>

#include <nlohmann/json.hpp>

#include "fxrt/image/image_io.h"
#include "run_process.h"

namespace fs = std::filesystem;

namespace {

std::string describe(const ProcessResult& r) {
    return "exit " + std::to_string(r.exitCode) + " signal " + std::to_string(r.signal) + "\nstdout:\n" + r.out +
           "\nstderr:\n" + r.err;
}

std::string slurp(const fs::path& p) {
    std::ifstream in(p, std::ios::binary);
    std::stringstream ss;
    ss << in.rdbuf();
    return ss.str();
}

const std::string kSchemaDir = std::string(FXRT_SOURCE_DIR) + "/docs/schema";
const std::string kTools = std::string(FXRT_SOURCE_DIR) + "/tests/schema";

// Draws Tint (from the include), or GREEN's value in green when GREEN is defined; TIME in
// the blue channel.
const std::string kEffect = "#include \"common.fxh\"\n"
                            "float Time : TIME;\n"
                            "float4 VS(float4 p : POSITION) : POSITION { return float4(p.xy, 0.5, 1); }\n"
                            "float4 PS() : COLOR0 {\n"
                            "#ifdef GREEN\n  return float4(0, GREEN, Time, 1);\n"
                            "#else\n  return float4(Tint.rgb, 1) + float4(0, 0, Time, 0);\n#endif\n}\n"
                            "technique X { pass P { CullMode = None; VertexShader = compile vs_3_0 VS(); "
                            "PixelShader = compile ps_3_0 PS(); } }\n";

// Its texture file does not exist: drawn with the error texture, an error diagnostic.
const std::string kTexturedEffect = "texture T < string ResourceName = \"absent.png\"; >;\nsampler2D S = sampler_state { Texture = <T>; };\n"
                                    "float4 VS(float4 p : POSITION) : POSITION { return float4(p.xy, 0.5, 1); }\n"
                                    "float4 PS() : COLOR0 { return tex2D(S, float2(0.5, 0.5)); }\n"
                                    "technique X { pass P { CullMode = None; VertexShader = compile vs_3_0 VS(); "
                                    "PixelShader = compile ps_3_0 PS(); } }\n";

class CiReports : public ::testing::Test {
protected:
    void SetUp() override {
        const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
        m_dir = fs::path(FXRT_BINARY_DIR) / "test-output" / "ci" / info->name();
        fs::remove_all(m_dir);
        fs::create_directories(m_dir);
        write("fx/inc/common.fxh", "float4 Tint = {1, 0, 0, 1};\n");
        write("fx/e.fx", kEffect);
        write("fx/t.fx", kTexturedEffect);
    }
    fs::path write(const std::string& name, const std::string& text) {
        const fs::path p = m_dir / name;
        fs::create_directories(p.parent_path());
        std::ofstream(p, std::ios::binary) << text;
        return p;
    }
    // A case drawing e.fx 8x8 on the full-screen triangle; `extra` are more keys.
    static std::string testCase(const std::string& name, const std::string& extra = "") {
        return "{\"name\": \"" + name + "\", \"effect\": \"e.fx\", \"scene\": \"fullscreen\", \"size\": [8, 8], "
               "\"golden\": \"goldens/" + name + ".png\"" + extra + "}";
    }
    // A case drawing t.fx, whose texture file is missing; `file` non-empty: T bound to it by
    // the manifest instead (which does not exist either).
    static std::string missingTextureCase(const std::string& name, const std::string& file = "") {
        return "{\"name\": \"" + name + "\", \"effect\": \"t.fx\", \"scene\": \"fullscreen\", \"size\": [8, 8], "
               "\"golden\": \"goldens/" + name + ".png\"" + (file.empty() ? "" : ", \"textures\": {\"T\": \"" + file + "\"}") +
               "}";
    }
    fs::path manifest(const std::vector<std::string>& cases, const std::string& top = "") {
        std::string text = "{" + top + (top.empty() ? "" : ", ") + "\"defaults\": {\"includeDirs\": [\"inc\"]},\n \"cases\": [\n";
        for (size_t i = 0; i < cases.size(); ++i) text += "  " + cases[i] + (i + 1 < cases.size() ? ",\n" : "\n");
        return write("fx/m.json", text + "]}\n");
    }
    ProcessResult test(const fs::path& m, std::vector<std::string> extra = {}) {
        std::vector<std::string> args = {"test", m.string(), "--root", m_dir.string(), "--out", (m_dir / "out").string()};
        args.insert(args.end(), extra.begin(), extra.end());
        return runFxrt(args);
    }
    static ProcessResult python(const std::vector<std::string>& args) { return runProgram(FXRT_PYTHON3, args); }
    static void expectValidJson(const std::string& schema, const fs::path& document) {
        ProcessResult v = python({kTools + "/validate_json.py", kSchemaDir + "/" + schema, document.string()});
        EXPECT_EQ(v.exitCode, 0) << "python3-jsonschema (Draft 2020-12): " << document << "\n" << describe(v);
    }
    static nlohmann::json readJson(const fs::path& p) {
        const std::string text = slurp(p);
        return nlohmann::json::parse(text, nullptr, false);
    }
    fs::path m_dir;
};

std::array<float, 4> centre(const fs::path& png) {
    fxrt::ImageReadResult r = fxrt::readImageFile(png.string());
    if (!r.image) return {-1, -1, -1, -1};
    return r.image->pixel(r.image->width() / 2, r.image->height() / 2);
}

}  // namespace

TEST_F(CiReports, JunitAndJsonReportEveryCaseWithFiguresPathsAndDiagnostics) {
    const fs::path m = manifest({testCase("same"), testCase("changed"), missingTextureCase("no-texture"),
                                 missingTextureCase("bound", "absent-bound.png")});
    ASSERT_EQ(test(m, {"--update-goldens", "--filter", "*a*e*"}).exitCode, 0) << "goldens of same and changed";
    // `changed` now draws green: its golden (red) no longer matches.
    manifest({testCase("same"), testCase("changed", ", \"defines\": [\"GREEN=1\"]"), missingTextureCase("no-texture"),
              missingTextureCase("bound", "absent-bound.png")});
    const fs::path junit = m_dir / "reports" / "junit.xml";
    const fs::path json = m_dir / "reports" / "fxrt.json";
    ProcessResult r = test(m, {"--junit", junit.string(), "--json", json.string()});
    EXPECT_EQ(r.exitCode, 1) << describe(r);
    EXPECT_NE(r.out.find("1 passed, 3 failed"), std::string::npos) << describe(r);

    ProcessResult xsd = runProgram(FXRT_XMLLINT, {"--noout", "--schema", kSchemaDir + "/junit.xsd", junit.string()});
    EXPECT_EQ(xsd.exitCode, 0) << "xmllint against docs/schema/junit.xsd\n" << describe(xsd);
    ProcessResult consumer = python({kTools + "/check_junit.py", junit.string(), "--tests", "4", "--failures", "3",
                                     "--errors", "0", "--case", "same=passed", "--case", "changed=failed",
                                     "--case", "no-texture=failed", "--failure-contains", "changed=max channel diff",
                                     "--failure-contains", "changed=changed.diff.png",
                                     "--failure-contains", "changed=changed.actual.png",
                                     "--case", "bound=failed", "--failure-contains", "no-texture=absent.png",
                                     "--failure-contains", "bound=absent-bound.png"});
    EXPECT_EQ(consumer.exitCode, 0) << "python3-junitparser\n" << describe(consumer);

    expectValidJson("test-report.schema.json", json);
    const nlohmann::json doc = readJson(json);
    ASSERT_TRUE(doc.is_object()) << slurp(json);
    EXPECT_EQ(doc["summary"]["passed"], 1);
    EXPECT_EQ(doc["summary"]["failed"], 3);
    ASSERT_EQ(doc["cases"].size(), 4u);
    EXPECT_EQ(doc["cases"][0]["status"], "passed");
    EXPECT_EQ(doc["cases"][1]["failure"], "mismatch");
    EXPECT_GT(doc["cases"][1]["figures"]["maxChannelDiff"].get<int>(), 100);
    EXPECT_TRUE(fs::exists(doc["cases"][1]["diff"].get<std::string>()));
    EXPECT_TRUE(fs::exists(doc["cases"][1]["actual"].get<std::string>()));
    // A missing texture fails its case, positioned (the effect's texture declaration).
    const nlohmann::json& missing = doc["cases"][2];
    EXPECT_EQ(missing["failure"], "render-error");
    ASSERT_FALSE(missing["diagnostics"].empty());
    bool positioned = false;
    for (const auto& d : missing["diagnostics"])
        positioned = positioned || (d["severity"] == "error" && d["line"].get<int>() > 0 && d["column"].get<int>() > 0);
    EXPECT_TRUE(positioned) << missing.dump(2);
    EXPECT_EQ(missing["missingTextures"], nlohmann::json::array({"T"})) << missing.dump(2);
    EXPECT_TRUE(fs::exists(missing["actual"].get<std::string>())) << "the error texture is there to see";
    EXPECT_EQ(doc["cases"][3]["failure"], "no-render") << doc["cases"][3].dump(2);
    bool atBinding = false;
    for (const auto& d : doc["cases"][3]["diagnostics"])
        atBinding = atBinding || (d["file"] == m.string() && d["line"] == 6 && d["severity"] == "error");
    EXPECT_TRUE(atBinding) << "an error where the manifest binds the file\n" << doc["cases"][3].dump(2);
}

TEST_F(CiReports, AManifestWithErrorsStillWritesReportsThatFail) {
    const fs::path m = write("fx/m.json", "{\"cases\": [{\"name\": \"a\", \"effect\": \"e.fx\", \"golden\": \"a.png\", \"tim\": 1}]}");
    const fs::path junit = m_dir / "junit.xml";
    const fs::path json = m_dir / "r.json";
    ProcessResult r = test(m, {"--junit", junit.string(), "--json", json.string()});
    EXPECT_EQ(r.exitCode, 1) << describe(r);
    EXPECT_NE(r.err.find("m.json:1:63: error: unknown key 'tim' in a case; did you mean 'time'?"), std::string::npos)
        << describe(r);
    ProcessResult xsd = runProgram(FXRT_XMLLINT, {"--noout", "--schema", kSchemaDir + "/junit.xsd", junit.string()});
    EXPECT_EQ(xsd.exitCode, 0) << describe(xsd);
    EXPECT_EQ(python({kTools + "/check_junit.py", junit.string(), "--tests", "0", "--errors", "1"}).exitCode, 0)
        << slurp(junit);
    expectValidJson("test-report.schema.json", json);
    EXPECT_EQ(readJson(json)["diagnostics"][0]["line"], 1);
}

TEST_F(CiReports, ReportsEscapeWhatTheyQuoteAndNeverReplaceAnInput) {
    const std::string odd = "odd <&\\\"'> \\u0001 \\u00e9";  // JSON text for: odd <&"'> U+0001 é
    const fs::path m = manifest({"{\"name\": \"" + odd + "\", \"effect\": \"e.fx\", \"scene\": \"fullscreen\", "
                                 "\"size\": [8, 8], \"golden\": \"goldens/odd.png\"}"});
    const fs::path junit = m_dir / "junit.xml";
    const fs::path json = m_dir / "r.json";
    ProcessResult r = test(m, {"--junit", junit.string(), "--json", json.string()});
    EXPECT_EQ(r.exitCode, 1) << "no golden\n" << describe(r);
    ProcessResult xsd = runProgram(FXRT_XMLLINT, {"--noout", "--schema", kSchemaDir + "/junit.xsd", junit.string()});
    EXPECT_EQ(xsd.exitCode, 0) << describe(xsd) << slurp(junit);
    EXPECT_EQ(python({kTools + "/check_junit.py", junit.string(), "--tests", "1", "--failures", "1"}).exitCode, 0)
        << slurp(junit);
    expectValidJson("test-report.schema.json", json);
    EXPECT_EQ(readJson(json)["cases"][0]["name"], "odd <&\"'> \x01 \xc3\xa9");
    // A report named onto the manifest or the effect is refused; neither changes.
    const std::string manifestText = slurp(m);
    ProcessResult onto = test(m, {"--junit", m.string(), "--json", (m_dir / "fx" / "e.fx").string()});
    EXPECT_EQ(onto.exitCode, 1) << describe(onto);
    EXPECT_NE(onto.err.find("nothing written"), std::string::npos) << describe(onto);
    EXPECT_EQ(slurp(m), manifestText);
    EXPECT_EQ(slurp(m_dir / "fx" / "e.fx"), kEffect);
}

TEST_F(CiReports, UpdateGoldensSaysUpdatedAndNeverWritesFromARenderWithErrors) {
    const fs::path m = manifest({testCase("a"), missingTextureCase("b")});
    ProcessResult r = test(m, {"--update-goldens"});
    EXPECT_EQ(r.exitCode, 1) << describe(r);
    EXPECT_NE(r.out.find("1 updated, 1 failed"), std::string::npos) << describe(r);
    EXPECT_EQ(r.out.find("passed"), std::string::npos) << "updating is not passing\n" << describe(r);
    EXPECT_TRUE(fs::exists(m_dir / "fx" / "goldens" / "a.png"));
    EXPECT_FALSE(fs::exists(m_dir / "fx" / "goldens" / "b.png")) << "a golden from a render with errors";
    EXPECT_NE(slurp(m_dir / "out" / "report.html").find("1 updated, 1 failed"), std::string::npos);
}

TEST_F(CiReports, ShardsRunEveryCaseExactlyOnce) {
    std::vector<std::string> cases;
    std::set<std::string> all;
    for (int i = 0; i < 7; ++i) {
        cases.push_back(testCase("c" + std::to_string(i)));
        all.insert("c" + std::to_string(i));
    }
    const fs::path m = manifest(cases);
    ASSERT_EQ(test(m, {"--update-goldens"}).exitCode, 0);
    for (int n : {1, 2, 3, 9}) {
        std::multiset<std::string> seen;
        for (int k = 1; k <= n; ++k) {
            const fs::path json = m_dir / ("shard" + std::to_string(k) + "of" + std::to_string(n) + ".json");
            ProcessResult r = test(m, {"--shard", std::to_string(k) + "/" + std::to_string(n), "--json", json.string()});
            ASSERT_EQ(r.exitCode, 0) << k << "/" << n << "\n" << describe(r);
            const nlohmann::json doc = readJson(json);
            EXPECT_EQ(doc["shard"]["index"], k);
            for (const auto& c : doc["cases"]) seen.insert(c["name"].get<std::string>());
            if (n == 9 && k == 9) expectValidJson("test-report.schema.json", json);
        }
        EXPECT_EQ(seen.size(), all.size()) << n << " shards ran a case twice or missed one";
        EXPECT_EQ(std::set<std::string>(seen.begin(), seen.end()), all) << n << " shards";
    }
    // The split is by manifest index: shard 2/3 is c1 and c4 whatever the run.
    ProcessResult two = test(m, {"--shard", "2/3"});
    EXPECT_NE(two.out.find("PASS c1 "), std::string::npos) << describe(two);
    EXPECT_NE(two.out.find("PASS c4 "), std::string::npos) << describe(two);
    EXPECT_EQ(two.out.find("PASS c0 "), std::string::npos) << describe(two);
    for (const std::string bad : {"0/2", "3/2", "1/0", "x/2", "1/2/3", "1", "-1/2", "1/"}) {
        ProcessResult r = test(m, {"--shard", bad});
        EXPECT_EQ(r.exitCode, 2) << bad << "\n" << describe(r);
        EXPECT_NE(r.err.find("--shard must be K/N"), std::string::npos) << describe(r);
    }
}

TEST_F(CiReports, CasePicksCasesByNameAndSuggestsForUnknownOnes) {
    const fs::path m = manifest({testCase("alpha"), testCase("beta"), testCase("gamma")});
    ASSERT_EQ(test(m, {"--update-goldens"}).exitCode, 0);
    ProcessResult two = test(m, {"--case", "alpha", "--case", "gamma"});
    EXPECT_EQ(two.exitCode, 0) << describe(two);
    EXPECT_NE(two.out.find("2 passed, 0 failed"), std::string::npos) << describe(two);
    EXPECT_EQ(two.out.find("beta"), std::string::npos) << describe(two);
    ProcessResult unknown = test(m, {"--case", "gama"});
    EXPECT_EQ(unknown.exitCode, 2) << describe(unknown);
    EXPECT_NE(unknown.err.find("--case 'gama'"), std::string::npos) << describe(unknown);
    EXPECT_NE(unknown.err.find("did you mean 'gamma'?"), std::string::npos) << describe(unknown);
}

TEST_F(CiReports, ManifestDefaultsDefinesIncludeDirsAndTimeReachTheRender) {
    const fs::path m = manifest({testCase("red"), testCase("green", ", \"defines\": [\"GREEN=1\"]"),
                                 testCase("timed", ", \"time\": 0.5"), testCase("half-green", "")},
                                "\"tolerance\": {\"maxChannelDiff\": 1}");
    // Defaults carry defines too; a case's define of the same name replaces the default's.
    std::string text = slurp(m);
    text.replace(text.find("\"includeDirs\": [\"inc\"]"), 22, "\"includeDirs\": [\"inc\"], \"time\": 0");
    std::ofstream(m) << text;
    ProcessResult r = test(m, {"--update-goldens"});
    ASSERT_EQ(r.exitCode, 0) << describe(r);
    const auto red = centre(m_dir / "out" / "red.actual.png");
    const auto green = centre(m_dir / "out" / "green.actual.png");
    const auto timed = centre(m_dir / "out" / "timed.actual.png");
    EXPECT_GT(red[0], 0.9f);
    EXPECT_LT(red[2], 0.1f) << "time 0 by default";
    EXPECT_GT(green[1], 0.9f) << "GREEN=1 from the case's defines";
    EXPECT_LT(green[0], 0.1f);
    EXPECT_NEAR(timed[2], 0.5f, 0.02f) << "\"time\": 0.5 is the TIME semantic";
    // -D applies to every case and wins over the manifest's define of the same name.
    ProcessResult cli = test(m, {"-D", "GREEN=0.5", "--case", "green", "--case", "half-green"});
    EXPECT_EQ(cli.exitCode, 1) << describe(cli);
    EXPECT_GT(centre(m_dir / "out" / "half-green.actual.png")[1], 0.45f);
    EXPECT_LT(centre(m_dir / "out" / "green.actual.png")[1], 0.55f) << "-D GREEN=0.5 replaces the case's GREEN=1";
}

TEST_F(CiReports, NewManifestKeysAreCheckedAndPositioned) {
    write("outside/m.obj", "v 0 0 0\n");
    const fs::path m = manifest({testCase("a", ", \"defines\": [\"1BAD\", 3], \"time\": -1,\n \"includeDirs\": [\"../../\"], "
                                               "\"mesh\": \"../../m.obj\"")},
                                "\"$schema\": \"x\"");
    ProcessResult r = test(m);
    EXPECT_EQ(r.exitCode, 1) << describe(r);
    EXPECT_NE(r.err.find("'1BAD' is not a define"), std::string::npos) << describe(r);
    EXPECT_NE(r.err.find("a define (\"NAME\" or \"NAME=VALUE\") must be a non-empty string"), std::string::npos) << describe(r);
    EXPECT_NE(r.err.find("\"time\" is seconds"), std::string::npos) << describe(r);
    EXPECT_NE(r.err.find("include folder '../../' is outside the sandbox root"), std::string::npos) << describe(r);
    EXPECT_NE(r.err.find("m.json:4:"), std::string::npos) << "positioned in the manifest\n" << describe(r);
    EXPECT_NE(r.err.find("mesh '../../m.obj' is outside the sandbox root"), std::string::npos) << describe(r);
    ProcessResult effect = test(write("fx/o.json", "{\"cases\": [{\"name\": \"o\", \"effect\": \"../../o.fx\", \"golden\": \"o.png\"}]}"));
    EXPECT_NE(effect.err.find("effect '../../o.fx' is outside the sandbox root"), std::string::npos)
        << "the message names the effect, not the golden\n" << describe(effect);
    ProcessResult defaults = test(write("fx/d.json", "{\"defaults\": {\"golden\": \"g.png\"}, \"cases\": []}"));
    EXPECT_EQ(defaults.exitCode, 1) << describe(defaults);
    EXPECT_NE(defaults.err.find("d.json:1:15: error: unknown key 'golden' in the defaults"), std::string::npos)
        << describe(defaults);
}

TEST_F(CiReports, OutputFolderIsSelfContainedAndOnlyFxrtsOwnFilesAreCleared) {
    const fs::path m = manifest({testCase("keep"), testCase("dropped")});
    ASSERT_EQ(test(m, {"--update-goldens"}).exitCode, 0);
    ASSERT_TRUE(fs::exists(m_dir / "out" / "dropped.actual.png"));
    write("out/notes.txt", "mine");
    write("out/mine.actual.png", "not fxrt's");
    write("out/golden/mine.png", "not fxrt's either");
    ProcessResult r = test(m, {"--case", "keep"});
    ASSERT_EQ(r.exitCode, 0) << describe(r);
    EXPECT_FALSE(fs::exists(m_dir / "out" / "dropped.actual.png")) << "the previous run's image stayed";
    EXPECT_FALSE(fs::exists(m_dir / "out" / "golden" / "dropped.png")) << "the previous run's golden copy stayed";
    EXPECT_EQ(slurp(m_dir / "out" / "notes.txt"), "mine");
    EXPECT_EQ(slurp(m_dir / "out" / "mine.actual.png"), "not fxrt's");
    EXPECT_EQ(slurp(m_dir / "out" / "golden" / "mine.png"), "not fxrt's either");
    // The report shows the golden copied beside it, by a relative path.
    EXPECT_EQ(slurp(m_dir / "out" / "golden" / "keep.png"), slurp(m_dir / "fx" / "goldens" / "keep.png"));
    const std::string html = slurp(m_dir / "out" / "report.html");
    EXPECT_NE(html.find("src=\"golden/keep.png\""), std::string::npos) << html;
    EXPECT_NE(html.find("src=\"keep.actual.png\""), std::string::npos) << html;
    EXPECT_EQ(html.find("src=\"/"), std::string::npos) << "an absolute path leaves the folder\n" << html;
    EXPECT_EQ(html.find("src=\"../"), std::string::npos) << "a path outside the folder\n" << html;
}

TEST_F(CiReports, EachCasesDiagnosticsFollowItsLineAlsoThroughOnePipe) {
    const fs::path m = manifest({missingTextureCase("first"), testCase("second"),
                                 missingTextureCase("third")});
    ProcessResult r = runFxrtMerged({"test", m.string(), "--root", m_dir.string(), "--out", (m_dir / "out").string()});
    EXPECT_EQ(r.exitCode, 1) << describe(r);
    const size_t first = r.out.find("FAIL first:");
    const size_t firstDiag = r.out.find("absent.png", first == std::string::npos ? 0 : first + 40);
    const size_t second = r.out.find("FAIL second:");
    const size_t third = r.out.find("FAIL third:");
    const size_t thirdDiag = r.out.find("error", third == std::string::npos ? 0 : third + 12);
    ASSERT_NE(first, std::string::npos) << r.out;
    ASSERT_NE(second, std::string::npos) << r.out;
    ASSERT_NE(third, std::string::npos) << r.out;
    EXPECT_LT(first, firstDiag) << r.out;
    EXPECT_LT(firstDiag, second) << "first's diagnostics come before the next case's line\n" << r.out;
    EXPECT_LT(second, third) << "manifest order\n" << r.out;
    EXPECT_NE(thirdDiag, std::string::npos) << r.out;
    EXPECT_NE(r.out.find("FAIL second: golden"), std::string::npos) << "no golden yet\n" << r.out;
}

TEST_F(CiReports, FailLinesNameTheirDiffImage) {
    const fs::path m = manifest({testCase("c")});
    ASSERT_EQ(test(m, {"--update-goldens"}).exitCode, 0);
    ProcessResult r = test(m, {"-D", "GREEN=1"});
    EXPECT_EQ(r.exitCode, 1) << describe(r);
    const std::string diff = (m_dir / "out" / "c.diff.png").string();
    EXPECT_NE(r.out.find("FAIL c: max channel diff"), std::string::npos) << describe(r);
    EXPECT_NE(r.out.find("(diff: " + diff + ")"), std::string::npos) << describe(r);
    EXPECT_TRUE(fs::exists(diff));
}

TEST_F(CiReports, GithubAnnotationsForTestCases) {
    const fs::path m = manifest({missingTextureCase("t")});
    ProcessResult r = test(m, {"--diagnostics-format", "github"});
    EXPECT_EQ(r.exitCode, 1) << describe(r);
    const std::string prefix = "::error file=" + (m_dir / "fx" / "t.fx").string() + ",line=1,col=9::texture 'T' was drawn";
    EXPECT_NE(r.err.find(prefix), std::string::npos) << describe(r);
    EXPECT_NE(r.err.find("::warning file="), std::string::npos) << describe(r);
    EXPECT_EQ(r.err.find(": error: "), std::string::npos) << "no GCC lines in github form\n" << describe(r);
    EXPECT_EQ(test(m, {"--diagnostics-format", "xml"}).exitCode, 2);
}

TEST_F(CiReports, RenderJsonHasTheFramesFactsAndMatchesItsSchema) {
    const fs::path effect = m_dir / "fx" / "e.fx";
    const fs::path png = m_dir / "r.png";
    const fs::path json = m_dir / "render.json";
    ProcessResult ok = runFxrt({"render", effect.string(), "-I", (m_dir / "fx" / "inc").string(), "--scene", "fullscreen",
                                "--size", "16x8", "--timed-frames", "2", "-o", png.string(), "--json", json.string()});
    ASSERT_EQ(ok.exitCode, 0) << describe(ok);
    expectValidJson("render-report.schema.json", json);
    nlohmann::json doc = readJson(json);
    EXPECT_EQ(doc["technique"], "X");
    EXPECT_EQ(doc["width"], 16);
    EXPECT_EQ(doc["height"], 8);
    EXPECT_EQ(doc["output"], png.string());
    EXPECT_NE(doc["renderer"].get<std::string>().find("llvmpipe"), std::string::npos) << doc.dump(2);
    EXPECT_EQ(doc["frames"]["timedFrames"], 2);
    EXPECT_TRUE(doc["frames"]["medianFrameMs"].is_number());
    EXPECT_EQ(doc["exitCode"], 0);

    ProcessResult missing = runFxrt({"render", (m_dir / "fx" / "t.fx").string(), "--scene", "fullscreen", "--size",
                                     "8x8", "--timed-frames", "0", "-o", png.string(), "--json", json.string()});
    EXPECT_EQ(missing.exitCode, 1) << describe(missing);
    expectValidJson("render-report.schema.json", json);
    doc = readJson(json);
    EXPECT_EQ(doc["exitCode"], 1);
    EXPECT_EQ(doc["missingTextures"], nlohmann::json::array({"T"})) << doc.dump(2);
    EXPECT_EQ(doc["output"], png.string()) << "the image is written so the error texture can be seen";
    EXPECT_GE(doc["errorCount"].get<int>(), 1);
    EXPECT_TRUE(doc["frames"]["medianFrameMs"].is_null());

    ProcessResult broken = runFxrt({"render", effect.string(), "--scene", "fullscreen", "-o", png.string(), "--json",
                                    json.string()});  // common.fxh is not found without -I
    EXPECT_EQ(broken.exitCode, 1) << describe(broken);
    expectValidJson("render-report.schema.json", json);
    doc = readJson(json);
    EXPECT_TRUE(doc["output"].is_null());
    EXPECT_TRUE(doc["technique"].is_null());
    ASSERT_FALSE(doc["diagnostics"].empty());
    EXPECT_EQ(doc["diagnostics"][0]["file"], effect.string());
    EXPECT_EQ(doc["diagnostics"][0]["line"], 1);
}

// The README's example workflow is docs/ci/github-workflow.yml, and its steps work: every
// `run:` step but apt-get and cmake runs here against this build tree, for each matrix entry,
// and the shards' JUnit reports together name every case once (tests/schema/run_workflow_locally.py).
TEST(CiWorkflow, ExampleWorkflowRunsLocally) {
    const fs::path work = fs::path(FXRT_BINARY_DIR) / "test-output" / "ci" / "workflow";
    ProcessResult r = runProgram(FXRT_PYTHON3, {kTools + "/run_workflow_locally.py",
                                                std::string(FXRT_SOURCE_DIR) + "/docs/ci/github-workflow.yml",
                                                FXRT_SOURCE_DIR, FXRT_BINARY_DIR, work.string()});
    EXPECT_EQ(r.exitCode, 0) << describe(r);
    EXPECT_NE(r.out.find("2 matrix jobs ran; 3 cases, each once, in 2 JUnit reports"), std::string::npos) << describe(r);
    EXPECT_NE(r.out.find("fxrt test tests/cli/golden/manifest.json --shard 2/2"), std::string::npos) << describe(r);
}

TEST(CiWorkflow, ReadmeShowsTheWorkflowFile) {
    const std::string workflow = slurp(fs::path(FXRT_SOURCE_DIR) / "docs" / "ci" / "github-workflow.yml");
    const std::string readme = slurp(fs::path(FXRT_SOURCE_DIR) / "README.md");
    ASSERT_GT(workflow.size(), 500u);
    EXPECT_NE(readme.find("```yaml\n" + workflow + "```\n"), std::string::npos)
        << "README.md's workflow block differs from docs/ci/github-workflow.yml; paste the file again";
}
