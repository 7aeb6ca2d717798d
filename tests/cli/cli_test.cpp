// The fxrt CLI as a user meets it: exit codes, diagnostic formats, each subcommand's output.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <regex>
#include <sstream>

#include "run_process.h"

namespace fs = std::filesystem;
using Json = nlohmann::json;

namespace {

const char* kGoodEffect = R"(float4x4 WorldViewProjection : WORLDVIEWPROJECTION;
float4 Tint < string UIName = "Tint"; > = {1, 0, 0, 1};
float Unused = 2.0;
texture EnvMap : RENDERCOLORTARGET < int2 Dimensions = {64, 64}; string Format = "A8R8G8B8"; >;
sampler EnvSampler = sampler_state {
    Texture = <EnvMap>;
    MinFilter = Linear; MagFilter = Linear;
    AddressU = Border; AddressV = Border;
    BorderColor = {0.25, 0.5, 0.75, 1.0};
};
struct VSOut { float4 pos : POSITION; float2 uv : TEXCOORD0; };
VSOut VS(float3 p : POSITION, float2 uv : TEXCOORD0) {
    VSOut o;
    o.pos = mul(float4(p, 1), WorldViewProjection);
    o.uv = uv;
    return o;
}
float4 PS(VSOut i) : COLOR0 { return tex2D(EnvSampler, i.uv) * Tint; }
technique Main {
    pass P0 {
        VertexShader = compile vs_3_0 VS();
        PixelShader = compile ps_3_0 PS();
        CullMode = CW;
        ZEnable = true;
    }
}
)";

// Line 4 misspells a render state value.
const char* kBadEffect = R"(float4 VS(float3 p : POSITION) : POSITION { return float4(p, 1); }
float4 PS() : COLOR0 { return 1; }
technique Main { pass P0 { VertexShader = compile vs_3_0 VS(); PixelShader = compile ps_3_0 PS();
    CullMode = Sideways; } }
)";

class Cli : public ::testing::Test {
protected:
    void SetUp() override {
        const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
        m_dir = fs::path(FXRT_BINARY_DIR) / "test-output" / "cli" / info->name();
        fs::remove_all(m_dir);
        fs::create_directories(m_dir);
    }
    std::string write(const std::string& name, const std::string& text) {
        fs::path p = m_dir / name;
        fs::create_directories(p.parent_path());
        std::ofstream(p, std::ios::binary) << text;
        return p.string();
    }
    static std::string read(const std::string& path) {
        std::ifstream in(path, std::ios::binary);
        std::stringstream ss;
        ss << in.rdbuf();
        return ss.str();
    }
    fs::path m_dir;
};

std::string describe(const ProcessResult& r) {
    return "exit " + std::to_string(r.exitCode) + " signal " + std::to_string(r.signal) + "\nstdout:\n" + r.out +
           "\nstderr:\n" + r.err;
}

}  // namespace

TEST_F(Cli, VersionNamesFxrtAndTheCompilers) {
    ProcessResult r = runFxrt({"--version"});
    ASSERT_EQ(r.exitCode, 0) << describe(r);
    EXPECT_EQ(r.out.rfind("fxrt ", 0), 0u) << r.out;
    EXPECT_NE(r.out.find("glslang"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("SPIRV-Cross"), std::string::npos) << r.out;
}

TEST_F(Cli, HelpListsEveryCommandAndExitsZero) {
    ProcessResult r = runFxrt({"--help"});
    ASSERT_EQ(r.exitCode, 0) << describe(r);
    for (const char* c : {"check", "reflect", "compile", "convert"})
        EXPECT_NE(r.out.find(c), std::string::npos) << "missing " << c << " in\n" << r.out;
    ProcessResult sub = runFxrt({"check", "--help"});
    EXPECT_EQ(sub.exitCode, 0) << describe(sub);
    EXPECT_NE(sub.out.find("--diagnostics-format"), std::string::npos) << sub.out;
}

TEST_F(Cli, UsageErrorsExitTwoWithAHint) {
    EXPECT_EQ(runFxrt({}).exitCode, 2);
    ProcessResult unknown = runFxrt({"chek", "a.fx"});
    EXPECT_EQ(unknown.exitCode, 2) << describe(unknown);
    EXPECT_NE(unknown.err.find("did you mean 'check'"), std::string::npos) << unknown.err;
    ProcessResult option = runFxrt({"check", "--strikt", "a.fx"});
    EXPECT_EQ(option.exitCode, 2) << describe(option);
    EXPECT_NE(option.err.find("--strict"), std::string::npos) << option.err;
    EXPECT_EQ(runFxrt({"check"}).exitCode, 2) << "no file is a usage error";
    EXPECT_EQ(runFxrt({"check", "--diagnostics-format", "xml", "a.fx"}).exitCode, 2);
    EXPECT_EQ(runFxrt({"convert", "a.fx"}).exitCode, 2) << "convert without -o";
    EXPECT_EQ(runFxrt({"compile", "a.fx"}).exitCode, 2) << "compile without --out";
    EXPECT_EQ(runFxrt({"check", "-I"}).exitCode, 2) << "-I without a value";
}

TEST_F(Cli, CheckAcceptsAValidEffect) {
    const std::string fx = write("good.fx", kGoodEffect);
    ProcessResult r = runFxrt({"check", fx});
    EXPECT_EQ(r.exitCode, 0) << describe(r);
    EXPECT_NE(r.out.find("OK"), std::string::npos) << r.out;
}

// A crash anywhere under a command (glslang has crashed on valid HLSL) is a positioned
// diagnostic naming the input and exit 3, never a signal: the command runs in a child.
TEST_F(Cli, ACrashWhileCheckingIsADiagnosticAndExitThree) {
    const std::string fx = write("good.fx", kGoodEffect);
    ::setenv("FXRT_TEST_CRASH_CHILD", "1", 1);
    ProcessResult r = runFxrt({"check", fx});
    ::unsetenv("FXRT_TEST_CRASH_CHILD");
    EXPECT_EQ(r.signal, 0) << describe(r);
    EXPECT_EQ(r.exitCode, 3) << describe(r);
    // SIGSEGV, or SIGABRT where AddressSanitizer reports the SEGV first.
    EXPECT_NE(r.err.find(fx + ":1:1: error: 'fxrt check' crashed (signal "), std::string::npos) << describe(r);
}

// --technique compiles a subset: the rest is listed as not compiled, a wrong name is an error.
TEST_F(Cli, CheckTechniqueCompilesOnlyThoseNamed) {
    const std::string fx = std::string(FXRT_SOURCE_DIR) + "/effects/dual_paraboloid_environment_map.fx";
    ProcessResult one = runFxrt({"check", "--technique", "ParaboloidReflection", fx});
    EXPECT_EQ(one.exitCode, 0) << describe(one);
    EXPECT_NE(one.out.find("1 runnable, "), std::string::npos) << one.out;
    EXPECT_NE(one.out.find(" not compiled"), std::string::npos) << one.out;
    ProcessResult wrong = runFxrt({"check", "-t", "ParaboloidReflecton", fx});
    EXPECT_EQ(wrong.exitCode, 1) << describe(wrong);
    EXPECT_NE(wrong.err.find("technique 'ParaboloidReflecton' is not in the effect; did you mean 'ParaboloidReflection'?"),
              std::string::npos)
        << wrong.err;
}

TEST_F(Cli, CheckReportsGccStyleDiagnosticWithLineAndColumn) {
    const std::string fx = write("bad.fx", kBadEffect);
    ProcessResult r = runFxrt({"check", fx});
    EXPECT_EQ(r.exitCode, 1) << describe(r);
    const std::regex positioned("(^|\n)" + std::regex_replace(fx, std::regex(R"([.^$|()\[\]{}*+?\\])"), R"(\$&)") +
                                R"(:4:[1-9][0-9]*: error: [^\n]+)");
    EXPECT_TRUE(std::regex_search(r.err, positioned)) << "expected '" << fx << ":4:COL: error: ...' in\n" << r.err;
    EXPECT_NE(r.out.find("FAIL"), std::string::npos) << r.out;
}

TEST_F(Cli, CheckWithManyFilesFailsWhenAnyFails) {
    const std::string good = write("good.fx", kGoodEffect);
    const std::string bad = write("bad.fx", kBadEffect);
    EXPECT_EQ(runFxrt({"check", good, good}).exitCode, 0);
    ProcessResult r = runFxrt({"check", good, bad, good});
    EXPECT_EQ(r.exitCode, 1) << describe(r);
    EXPECT_NE(r.out.find("OK"), std::string::npos) << "the good files are still reported\n" << r.out;
}

TEST_F(Cli, MissingFileIsAnErrorNamingIt) {
    const std::string missing = (m_dir / "nope.fx").string();
    ProcessResult r = runFxrt({"check", missing});
    EXPECT_EQ(r.exitCode, 1) << describe(r);
    EXPECT_NE(r.err.find(missing), std::string::npos) << r.err;
}

TEST_F(Cli, JsonDiagnosticsAreOneDocumentWithPositions) {
    const std::string fx = write("bad.fx", kBadEffect);
    ProcessResult r = runFxrt({"check", "--diagnostics-format", "json", fx});
    EXPECT_EQ(r.exitCode, 1) << describe(r);
    Json doc = Json::parse(r.err, nullptr, false);
    ASSERT_FALSE(doc.is_discarded()) << "stderr is not JSON:\n" << r.err;
    ASSERT_TRUE(doc["diagnostics"].is_array());
    ASSERT_FALSE(doc["diagnostics"].empty());
    const Json& d = doc["diagnostics"][0];
    EXPECT_EQ(d["file"], fx);
    EXPECT_EQ(d["line"], 4);
    EXPECT_GT(d["column"].get<int>(), 0);
    EXPECT_EQ(d["severity"], "error");
    EXPECT_FALSE(d["message"].get<std::string>().empty());
    EXPECT_GE(doc["errorCount"].get<int>(), 1);

    ProcessResult ok = runFxrt({"check", "--diagnostics-format=json", write("good.fx", kGoodEffect)});
    EXPECT_EQ(ok.exitCode, 0) << describe(ok);
    Json okDoc = Json::parse(ok.err, nullptr, false);
    ASSERT_FALSE(okDoc.is_discarded()) << ok.err;
    EXPECT_EQ(okDoc["errorCount"], 0);
}

// GitHub Actions workflow commands: one "::error file=F,line=L,col=C::message" per error,
// from check and compile; what the runner reads for an annotation is escaped (% CR LF, and
// ':' ',' in properties).
TEST_F(Cli, GithubDiagnosticsAreWorkflowCommandsForCheckAndCompile) {
    const std::string fx = write("bad, name.fx", kBadEffect);
    std::string escaped = fx;
    escaped.replace(escaped.find(','), 1, "%2C");
    for (const std::string& command : {"check", "compile"}) {
        std::vector<std::string> args = {command, "--diagnostics-format", "github", fx};
        if (command == "compile") args.insert(args.end(), {"--out", (m_dir / "out").string()});
        ProcessResult r = runFxrt(args);
        EXPECT_EQ(r.exitCode, 1) << describe(r);
        const std::regex annotation("(^|\n)::error file=" + std::regex_replace(escaped, std::regex(R"([.^$|()\[\]{}*+?\\])"), R"(\$&)") +
                                    ",line=4,col=[0-9]+::[^\n]*Sideways");
        EXPECT_TRUE(std::regex_search(r.err, annotation)) << command << "\n" << describe(r);
        EXPECT_EQ(r.err.find(": error: "), std::string::npos) << "GCC lines in github form\n" << describe(r);
    }
    EXPECT_EQ(runFxrt({"compile", "--diagnostics-format", "xml", fx, "--out", (m_dir / "o").string()}).exitCode, 2);
    ProcessResult ok = runFxrt({"check", "--diagnostics-format", "github", write("good.fx", kGoodEffect)});
    EXPECT_EQ(ok.exitCode, 0) << describe(ok);
    EXPECT_EQ(ok.err.find("::error"), std::string::npos) << describe(ok);
}

// The manifests and JSON effects the project ships match their schemas, checked by a real
// validator (python3-jsonschema, Draft 2020-12); so do the schemas themselves.
TEST_F(Cli, ShippedManifestsAndJsonEffectsMatchTheirSchemas) {
    const std::string src = FXRT_SOURCE_DIR;
    std::vector<std::string> manifests, effects;
    for (const auto& e : fs::recursive_directory_iterator(src + "/tests")) {
        const std::string path = e.path().string();
        if (e.path().filename() == "manifest.json" ||
            (e.path().extension() == ".json" && path.find("/install/consumer/effects/") != std::string::npos))
            manifests.push_back(path);
    }
    for (const auto& e : fs::directory_iterator(src + "/effects"))
        if (e.path().extension() == ".json" && e.path().string().find(".schema.") == std::string::npos)
            effects.push_back(e.path().string());
    std::sort(manifests.begin(), manifests.end());
    ASSERT_GE(manifests.size(), 3u) << "tests/cli/golden and the install test's consumer";
    ASSERT_GE(effects.size(), 4u);
    const std::string validate = src + "/tests/schema/validate_json.py";
    std::vector<std::string> args = {validate, src + "/docs/schema/test-manifest.schema.json"};
    args.insert(args.end(), manifests.begin(), manifests.end());
    ProcessResult m = runProgram(FXRT_PYTHON3, args);
    EXPECT_EQ(m.exitCode, 0) << describe(m);
    args = {validate, src + "/effects/fxrt-effect.schema.json"};
    args.insert(args.end(), effects.begin(), effects.end());
    ProcessResult e = runProgram(FXRT_PYTHON3, args);
    EXPECT_EQ(e.exitCode, 0) << describe(e);
    // The validator rejects what the schema forbids (a test that can fail): an unknown key.
    const std::string bad = write("bad-manifest.json", R"({"cases": [{"name": "a", "effect": "e.fx", "golden": "a.png", "tim": 1}]})");
    ProcessResult rejected = runProgram(FXRT_PYTHON3, {validate, src + "/docs/schema/test-manifest.schema.json", bad});
    EXPECT_EQ(rejected.exitCode, 1) << describe(rejected);
    EXPECT_NE(rejected.err.find("/cases/0"), std::string::npos) << describe(rejected);
}

TEST_F(Cli, DefinesAndIncludeDirsReachThePreprocessor) {
    const std::string fx = write("main/uses.fx", std::string("#include \"lib.fxh\"\n#ifndef TINT_ON\n#error TINT_ON must be defined\n#endif\n") +
                                                    kGoodEffect);
    write("libdir/lib.fxh", "float LibValue = 1.0;\n");
    const std::string libdir = (m_dir / "libdir").string();
    ProcessResult none = runFxrt({"check", fx});
    EXPECT_EQ(none.exitCode, 1) << describe(none);
    ProcessResult noDefine = runFxrt({"check", "-I", libdir, fx});
    EXPECT_EQ(noDefine.exitCode, 1) << describe(noDefine);
    EXPECT_NE(noDefine.err.find(":3:"), std::string::npos) << "the #error line\n" << noDefine.err;
    ProcessResult both = runFxrt({"check", "-I" + libdir, "-DTINT_ON=1", fx});
    EXPECT_EQ(both.exitCode, 0) << describe(both);
    ProcessResult longForms = runFxrt({"check", "--include-dir", libdir, "--define", "TINT_ON", fx});
    EXPECT_EQ(longForms.exitCode, 0) << describe(longForms);
}

TEST_F(Cli, ConvertWritesJsonThatLoadsBackAndNeverOverwritesWithoutForce) {
    const std::string fx = write("good.fx", kGoodEffect);
    const std::string out = (m_dir / "good.json").string();
    ProcessResult first = runFxrt({"convert", fx, "-o", out});
    ASSERT_EQ(first.exitCode, 0) << describe(first);
    Json doc = Json::parse(read(out), nullptr, false);
    ASSERT_FALSE(doc.is_discarded()) << "not JSON:\n" << read(out);
    ProcessResult recheck = runFxrt({"check", out});
    EXPECT_EQ(recheck.exitCode, 0) << "the converted JSON must load and compile\n" << describe(recheck);

    std::ofstream(out, std::ios::binary) << "user work";
    ProcessResult refused = runFxrt({"convert", fx, "-o", out});
    EXPECT_EQ(refused.exitCode, 1) << describe(refused);
    EXPECT_NE(refused.err.find("--force"), std::string::npos) << refused.err;
    EXPECT_EQ(read(out), "user work") << "an existing file must survive";

    ProcessResult forced = runFxrt({"convert", fx, "-o", out, "--force"});
    EXPECT_EQ(forced.exitCode, 0) << describe(forced);
    EXPECT_NE(read(out), "user work");

    ProcessResult self = runFxrt({"convert", out, "-o", out, "--force"});
    EXPECT_EQ(self.exitCode, 1) << "converting a file onto itself is refused\n" << describe(self);

    size_t files = 0;
    for (const auto& e : fs::directory_iterator(m_dir)) files += e.path().filename().string()[0] == '.' ? 100 : 1;
    EXPECT_EQ(files, 2u) << "no temporary files left behind";
}

TEST_F(Cli, ConvertWritesNothingWhenTheInputHasErrors) {
    const std::string out = (m_dir / "bad.json").string();
    ProcessResult r = runFxrt({"convert", write("bad.fx", kBadEffect), "-o", out});
    EXPECT_EQ(r.exitCode, 1) << describe(r);
    EXPECT_FALSE(fs::exists(out));
}

// fxrt reflect embeds a pass's render state as the JSON effect form writes it: one spelling
// of every state (floats in their shortest form, whole numbers without ".0").
TEST_F(Cli, ReflectSpellsRenderStatesAsTheJsonEffectForm) {
    const std::string fx = write("states.fx", "float4 VS(float3 p : POSITION) : POSITION { return float4(p, 1); }\n"
                                              "float4 PS() : COLOR0 { return 1; }\n"
                                              "technique T { pass P { VertexShader = compile vs_3_0 VS(); "
                                              "PixelShader = compile ps_3_0 PS(); DepthBias = 0.1; "
                                              "SlopeScaleDepthBias = 2.0; CullMode = None; ColorWriteEnable = 7; } }\n");
    const std::string json = (m_dir / "states.json").string();
    ProcessResult converted = runFxrt({"convert", fx, "-o", json});
    ASSERT_EQ(converted.exitCode, 0) << describe(converted);
    ProcessResult reflected = runFxrt({"reflect", "--json", fx});
    ASSERT_EQ(reflected.exitCode, 0) << describe(reflected);
    std::ifstream in(json);
    const Json effect = Json::parse(in, nullptr, false);
    const Json reflection = Json::parse(reflected.out, nullptr, false);
    ASSERT_FALSE(effect.is_discarded());
    ASSERT_FALSE(reflection.is_discarded()) << reflected.out;
    const Json& written = effect["techniques"][0]["passes"][0]["renderState"];
    const Json& reflectedStates = reflection["techniques"][0]["passes"][0]["renderState"];
    EXPECT_EQ(reflectedStates, written);
    EXPECT_EQ(reflectedStates.dump(), R"({"colorWriteMask":7,"cullMode":"None","depthBias":0.1,"slopeScaleDepthBias":2})");
}

TEST_F(Cli, ReflectJsonDescribesTheWholeEffect) {
    ProcessResult r = runFxrt({"reflect", "--json", write("good.fx", kGoodEffect)});
    ASSERT_EQ(r.exitCode, 0) << describe(r);
    Json doc = Json::parse(r.out, nullptr, false);
    ASSERT_FALSE(doc.is_discarded()) << r.out;

    const Json* wvp = nullptr;
    const Json* tint = nullptr;
    const Json* unused = nullptr;
    for (const Json& p : doc["parameters"]) {
        if (p["name"] == "WorldViewProjection") wvp = &p;
        if (p["name"] == "Tint") tint = &p;
        if (p["name"] == "Unused") unused = &p;
    }
    ASSERT_TRUE(wvp && tint && unused) << doc["parameters"].dump(1);
    EXPECT_EQ((*wvp)["type"], "float4x4");
    EXPECT_EQ((*wvp)["semantic"], "WORLDVIEWPROJECTION");
    EXPECT_EQ((*tint)["type"], "float4");
    EXPECT_EQ((*tint)["default"], Json::array({1.0, 0.0, 0.0, 1.0}));
    ASSERT_EQ((*tint)["annotations"].size(), 1u);
    EXPECT_EQ((*tint)["annotations"][0]["name"], "UIName");
    EXPECT_EQ((*tint)["annotations"][0]["value"], "Tint");
    EXPECT_EQ((*tint)["usedBy"], Json::array({"Main/P0"}));
    EXPECT_TRUE((*unused)["usedBy"].empty()) << "an unused parameter is kept and marked unused";

    ASSERT_EQ(doc["textures"].size(), 1u);
    EXPECT_EQ(doc["textures"][0]["renderTarget"]["format"], "RGBA8");
    EXPECT_EQ(doc["textures"][0]["renderTarget"]["size"], Json::array({64, 64}));

    ASSERT_EQ(doc["samplers"].size(), 1u);
    const Json& s = doc["samplers"][0];
    EXPECT_EQ(s["texture"], "EnvMap");
    EXPECT_EQ(s["minFilter"], "Linear");
    EXPECT_EQ(s["addressU"], "Border");
    EXPECT_EQ(s["borderColor"], Json::array({0.25, 0.5, 0.75, 1.0}));
    EXPECT_TRUE(s.contains("mipFilter")) << "every state is present (null when unset)";

    ASSERT_EQ(doc["techniques"].size(), 1u);
    const Json& t = doc["techniques"][0];
    EXPECT_EQ(t["name"], "Main");
    EXPECT_EQ(t["runnable"], true);
    ASSERT_EQ(t["passes"].size(), 1u);
    const Json& p = t["passes"][0];
    ASSERT_EQ(p["shaders"].size(), 2u);
    EXPECT_EQ(p["shaders"][0]["stage"], "Vertex");
    EXPECT_EQ(p["shaders"][0]["entry"], "VS");
    EXPECT_EQ(p["shaders"][0]["profile"], "vs_3_0");
    EXPECT_EQ(p["shaders"][1]["stage"], "Pixel");
    EXPECT_EQ(p["renderState"]["cullMode"], "CW");
    EXPECT_EQ(p["renderState"]["zEnable"], true);
    EXPECT_FALSE(p["renderState"].contains("zFunc")) << "unset states are not invented";
    EXPECT_TRUE(p["targets"].is_null()) << "no Script: the host framebuffer";
    EXPECT_EQ(p["parameterUsed"]["Tint"], true);
    EXPECT_EQ(p["parameterUsed"]["Unused"], false);
    std::vector<std::string> semantics;
    for (const Json& v : p["vertexInputs"]) semantics.push_back(v["semantic"]);
    EXPECT_NE(std::find(semantics.begin(), semantics.end(), "POSITION0"), semantics.end()) << p["vertexInputs"].dump();
    EXPECT_NE(std::find(semantics.begin(), semantics.end(), "TEXCOORD0"), semantics.end()) << p["vertexInputs"].dump();
    ASSERT_EQ(p["samplers"].size(), 1u);
    EXPECT_EQ(p["samplers"][0]["sampler"], "EnvSampler");

    ASSERT_FALSE(doc["blocks"].empty());
    bool foundMatrix = false;
    for (const Json& m : doc["blocks"][0]["members"])
        if (m["name"] == "WorldViewProjection") {
            foundMatrix = true;
            EXPECT_EQ(m["size"], 64);
            EXPECT_EQ(m["matrixStride"], 16);
        }
    EXPECT_TRUE(foundMatrix) << doc["blocks"].dump(1);
}

TEST_F(Cli, ReflectTextShowsTechniquesAndParameters) {
    ProcessResult r = runFxrt({"reflect", write("good.fx", kGoodEffect)});
    ASSERT_EQ(r.exitCode, 0) << describe(r);
    EXPECT_NE(r.out.find("float4x4 WorldViewProjection : WORLDVIEWPROJECTION"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("pass P0"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("(unused)"), std::string::npos) << r.out;
}

TEST_F(Cli, CompileWritesGlslAndSpirvPerPassAndStage) {
    const std::string out = (m_dir / "out").string();
    ProcessResult r = runFxrt({"compile", write("good.fx", kGoodEffect), "--out", out});
    ASSERT_EQ(r.exitCode, 0) << describe(r);
    for (const char* stage : {"vertex", "pixel"}) {
        const std::string base = out + "/Main.P0." + stage;
        ASSERT_TRUE(fs::exists(base + ".glsl")) << base << ".glsl\n" << r.out;
        EXPECT_NE(read(base + ".glsl").find("#version 450"), std::string::npos);
        const std::string spv = read(base + ".spv");
        ASSERT_GE(spv.size(), 20u);
        uint32_t magic = 0;
        std::memcpy(&magic, spv.data(), 4);
        EXPECT_EQ(magic, 0x07230203u) << "SPIR-V magic number";
    }
    EXPECT_TRUE(fs::exists(out + "/reflection.json"));
}

TEST_F(Cli, CompileWritesNothingOnErrors) {
    const std::string out = (m_dir / "out").string();
    ProcessResult r = runFxrt({"compile", write("bad.fx", kBadEffect), "--out", out});
    EXPECT_EQ(r.exitCode, 1) << describe(r);
    EXPECT_FALSE(fs::exists(out));
}
