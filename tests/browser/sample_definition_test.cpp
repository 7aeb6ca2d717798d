// Sample files (samples/*.json) and browser scripts: every shipped sample loads, and
// mistakes are diagnostics at the right line.
#include <gtest/gtest.h>

#include <filesystem>

#include "samples/browser/browser_script.h"
#include "samples/browser/sample_definition.h"

namespace fxrt::samples {
namespace {

const std::string kSamples = std::string(FXRT_SOURCE_DIR) + "/samples";

TEST(SampleDefinition, EveryShippedSampleLoads) {
    std::vector<std::string> files = listSampleFiles(kSamples);
    ASSERT_GE(files.size(), 2u) << "samples/*.json missing";
    for (const std::string& f : files) {
        SampleResult r = loadSampleFile(f);
        EXPECT_TRUE(r.sample) << f << ":\n" << formatGcc(r.diagnostics);
        EXPECT_FALSE(r.diagnostics.hasErrors()) << formatGcc(r.diagnostics);
        if (!r.sample) continue;
        const SampleEffect* e = r.sample->currentEffect();
        ASSERT_NE(e, nullptr) << f;
        EXPECT_TRUE(std::filesystem::is_regular_file(e->file)) << e->file;
    }
}

TEST(SampleDefinition, DualParaboloidIsTheShowcase) {
    SampleResult r = loadSampleFile(kSamples + "/dual_paraboloid.json");
    ASSERT_TRUE(r.sample) << formatGcc(r.diagnostics);
    const SampleDefinition& s = *r.sample;
    EXPECT_EQ(s.scene, SceneKind::Environment);
    EXPECT_EQ(s.mapping, EnvironmentMapping::Paraboloid);
    for (uint32_t i = 0; i < kMappingCount; ++i) EXPECT_TRUE(s.mappings[i]) << toString(EnvironmentMapping(i));
    ASSERT_TRUE(s.environment);
    EXPECT_EQ(s.environment->technique, "RenderScene");
    EXPECT_EQ(s.currentEffect()->techniques.generate, "GenerateParaboloidMaps");
    EXPECT_EQ(s.currentEffect()->showTargets, (std::vector<std::string>{"FrontMap", "BackMap"}));
    EXPECT_TRUE(std::filesystem::path(s.currentEffect()->file).is_absolute());
}

// What a reload of each file must compile: the showcase draws three techniques of its effect.
TEST(SampleDefinition, TechniquesDrawnFromEachFile) {
    SampleResult r = loadSampleFile(kSamples + "/dual_paraboloid.json");
    ASSERT_TRUE(r.sample) << formatGcc(r.diagnostics);
    SampleDefinition s = *r.sample;
    const std::string paraboloid = s.currentEffect()->file;
    EXPECT_EQ(s.techniquesDrawnFrom(paraboloid),
              (std::vector<std::string>{"GenerateParaboloidMaps", "ParaboloidReflection", "RenderScene"}));
    s.mapping = EnvironmentMapping::Cube;
    const std::string cube = s.currentEffect()->file;
    EXPECT_EQ(s.techniquesDrawnFrom(cube), (std::vector<std::string>{"GenerateCubeMap", "CubeReflection"}));
    EXPECT_EQ(s.techniquesDrawnFrom(paraboloid), (std::vector<std::string>{"RenderScene"})) << "the environment only";

    SampleDefinition mesh;
    mesh.scene = SceneKind::Mesh;
    mesh.effects.push_back({});
    mesh.effects[0].file = "/x/lit.fx";
    EXPECT_TRUE(mesh.techniquesDrawnFrom("/x/lit.fx").empty()) << "no technique named: the first one, i.e. all";
    EXPECT_EQ(mesh.techniquesDrawnFrom("/x/lit.fx", "Picked"), (std::vector<std::string>{"Picked"}));
}

TEST(SampleDefinition, UnknownKeyIsAnErrorAtItsLineWithASuggestion) {
    const std::string text = "{\n  \"name\": \"x\",\n  \"scene\": \"mesh\",\n  \"camra\": {}\n}\n";
    SampleResult r = parseSample(text, "/tmp/x.json");
    ASSERT_TRUE(r.diagnostics.hasErrors());
    bool found = false;
    for (const Diagnostic& d : r.diagnostics.items()) {
        if (d.message.find("camra") == std::string::npos) continue;
        found = true;
        EXPECT_EQ(d.location.line, 4u);
        EXPECT_EQ(d.location.column, 3u);
        EXPECT_NE(d.message.find("camera"), std::string::npos) << d.message;
    }
    EXPECT_TRUE(found) << formatGcc(r.diagnostics);
}

TEST(SampleDefinition, InvalidJsonIsPositioned) {
    SampleResult r = parseSample("{\n  \"name\": \"x\",\n  oops\n}\n", "/tmp/x.json");
    ASSERT_FALSE(r.sample);
    ASSERT_TRUE(r.diagnostics.hasErrors());
    EXPECT_EQ(r.diagnostics.items()[0].location.line, 3u) << formatGcc(r.diagnostics);
}

TEST(SampleDefinition, MissingEffectFileIsAnError) {
    SampleResult r = parseSample(R"({"scene": "mesh", "effect": {"file": "no/such.fx"}})", "/tmp/x.json");
    EXPECT_FALSE(r.sample);
    ASSERT_TRUE(r.diagnostics.hasErrors());
    EXPECT_NE(r.diagnostics.items()[0].message.find("not found"), std::string::npos);
}

TEST(SampleDefinition, MeshFilesBesideTheBuiltInMeshes) {
    const std::string fx = std::string(FXRT_SOURCE_DIR) + "/effects/basic_lit.fx";
    const std::string dir = std::string(FXRT_SOURCE_DIR) + "/tests/fixtures/mesh/";
    SampleResult r = parseSample(R"({"scene": "mesh", "mesh": "quad.OBJ", "effect": {"file": ")" + fx + R"("}})",
                                 dir + "x.json");
    // quad.OBJ does not exist (the fixture is quad.obj): the kind comes from the extension in
    // any case, the file must be there.
    ASSERT_TRUE(r.diagnostics.hasErrors());
    EXPECT_NE(r.diagnostics.items()[0].message.find("quad.OBJ\" not found"), std::string::npos) << formatGcc(r.diagnostics);
    r = parseSample(R"({"scene": "mesh", "mesh": "quad.gltf", "effect": {"file": ")" + fx + R"("}})", dir + "x.json");
    ASSERT_TRUE(r.sample) << formatGcc(r.diagnostics);
    EXPECT_EQ(r.sample->mesh, MeshKind::File);
    EXPECT_EQ(r.sample->meshFile, dir + "quad.gltf");
    r = parseSample(R"({"scene": "mesh", "mesh": "teapot", "effect": {"file": ")" + fx + R"("}})", dir + "x.json");
    ASSERT_TRUE(r.diagnostics.hasErrors());
    EXPECT_NE(r.diagnostics.items()[0].message.find("or a .gltf, .glb or .obj file"), std::string::npos)
        << formatGcc(r.diagnostics);
}

TEST(SampleDefinition, ParametersAndCamera) {
    std::string fx = std::string(FXRT_SOURCE_DIR) + "/effects/basic_lit.fx";
    SampleResult r = parseSample(R"({"scene": "mesh", "effect": {"file": ")" + fx +
                                     R"("}, "parameters": {"Tint": [0, 1, 0, 1], "SpecularPower": 8, "On": true},
                                     "camera": {"distance": 2.5, "yawDegrees": 90}})",
                                 "/tmp/x.json");
    ASSERT_TRUE(r.sample) << formatGcc(r.diagnostics);
    ASSERT_EQ(r.sample->parameters.size(), 3u);
    EXPECT_EQ(r.sample->parameters[0].name, "On");  // JSON objects are read sorted by key
    EXPECT_EQ(r.sample->parameters[0].numbers, std::vector<float>{1.0f});
    EXPECT_EQ(r.sample->parameters[2].numbers, (std::vector<float>{0, 1, 0, 1}));
    EXPECT_FLOAT_EQ(r.sample->camera.distance, 2.5f);
    EXPECT_NEAR(r.sample->camera.yaw, 1.5708f, 1e-4);
}

TEST(BrowserScript, ParsesCommands) {
    ScriptResult r = parseScript("# comment\nframes 3\nscreenshot a.png  # trailing\nset Tint 0 1 0 1\nwait-reload\nquit\n",
                                 "s.txt");
    ASSERT_FALSE(r.diagnostics.hasErrors()) << formatGcc(r.diagnostics);
    ASSERT_EQ(r.commands.size(), 5u);
    EXPECT_EQ(r.commands[0].op, ScriptOp::Frames);
    EXPECT_EQ(r.commands[0].numbers, std::vector<float>{3});
    EXPECT_EQ(r.commands[1].args, std::vector<std::string>{"a.png"});
    EXPECT_EQ(r.commands[2].args, std::vector<std::string>{"Tint"});
    EXPECT_EQ(r.commands[2].numbers, (std::vector<float>{0, 1, 0, 1}));
    EXPECT_EQ(r.commands[3].op, ScriptOp::WaitReload);
    EXPECT_TRUE(r.commands[3].numbers.empty());
    EXPECT_EQ(r.commands[4].location.line, 6u);
}

TEST(BrowserScript, MistakesArePositioned) {
    ScriptResult r = parseScript("frames 2\n  screnshot a.png\nframes x\ncopy a\n", "s.txt");
    ASSERT_EQ(r.diagnostics.errorCount(), 3u) << formatGcc(r.diagnostics);
    const auto& d = r.diagnostics.items();
    EXPECT_EQ(d[0].location.line, 2u);
    EXPECT_EQ(d[0].location.column, 3u);
    EXPECT_NE(d[0].message.find("screenshot"), std::string::npos) << "no suggestion: " << d[0].message;
    EXPECT_EQ(d[1].location.line, 3u);
    EXPECT_EQ(d[2].location.line, 4u);
}

}  // namespace
}  // namespace fxrt::samples
