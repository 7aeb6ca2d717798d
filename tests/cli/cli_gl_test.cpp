// `fxrt render` and `fxrt test` end to end on a headless OSMesa context (label gl).
#include <gtest/gtest.h>

#include <array>
#include <filesystem>
#include <vector>
#include <fstream>
#include <sstream>

#include "fxrt/image/image_io.h"
#include "run_process.h"

namespace fs = std::filesystem;

namespace {

const std::string kBasicLit = std::string(FXRT_SOURCE_DIR) + "/effects/basic_lit.fx";

std::string describe(const ProcessResult& r) {
    return "exit " + std::to_string(r.exitCode) + " signal " + std::to_string(r.signal) + "\nstdout:\n" + r.out +
           "\nstderr:\n" + r.err;
}

class CliGl : public ::testing::Test {
protected:
    void SetUp() override {
        const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
        m_dir = fs::path(FXRT_BINARY_DIR) / "test-output" / "cli-gl" / info->name();
        fs::remove_all(m_dir);
        fs::create_directories(m_dir);
    }
    void writeManifest(const std::string& tint) {
        std::ofstream(m_dir / "manifest.json")
            << R"({"cases": [
  {"name": "lit-sphere", "effect": ")" << kBasicLit << R"(", "technique": "Main", "scene": "sphere",
   "size": [48, 32], "params": {"Tint": )" << tint << R"(}, "golden": "goldens/lit-sphere.png",
   "tolerance": {"maxChannelDiff": 2, "maxPixelsOver": 0.001, "minPsnr": 40}},
  {"name": "lit-cube", "effect": ")" << kBasicLit << R"(", "scene": "cube", "size": [32, 32],
   "golden": "goldens/lit-cube.png"}
]})";
    }
    fs::path m_dir;
};

}  // namespace

TEST_F(CliGl, RenderWritesAPngOfTheRequestedSizeAndReportsTheRenderer) {
    const std::string out = (m_dir / "lit.png").string();
    ProcessResult r = runFxrt({"render", kBasicLit, "--size", "64x48", "--timed-frames", "2", "-o", out});
    ASSERT_EQ(r.exitCode, 0) << describe(r);
    EXPECT_NE(r.out.find("renderer: "), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("frame time"), std::string::npos) << r.out;
    fxrt::ImageReadResult image = fxrt::readImageFile(out);
    ASSERT_TRUE(image.image.has_value());
    EXPECT_EQ(image.image->width(), 64u);
    EXPECT_EQ(image.image->height(), 48u);
    // The lit sphere covers the centre and not the corner.
    const auto centre = image.image->pixel(32, 24);
    const auto corner = image.image->pixel(0, 0);
    EXPECT_GT(centre[0] + centre[1] + centre[2], corner[0] + corner[1] + corner[2] + 0.1f)
        << "centre " << centre[0] << "," << centre[1] << "," << centre[2];
}

TEST_F(CliGl, RenderSetChangesTheImage) {
    const std::string red = (m_dir / "red.png").string();
    const std::string blue = (m_dir / "blue.png").string();
    ASSERT_EQ(runFxrt({"render", kBasicLit, "--size", "32x32", "--timed-frames", "0", "--set", "Tint=1,0,0,1", "-o", red}).exitCode, 0);
    ASSERT_EQ(runFxrt({"render", kBasicLit, "--size", "32x32", "--timed-frames", "0", "--set", "Tint=[0,0,1,1]", "-o", blue}).exitCode, 0);
    const auto r = fxrt::readImageFile(red).image->pixel(16, 16);
    const auto b = fxrt::readImageFile(blue).image->pixel(16, 16);
    EXPECT_GT(r[0], r[2]) << "Tint red";
    EXPECT_GT(b[2], b[0]) << "Tint blue";
}

TEST_F(CliGl, RenderRejectsBadRequestsWithClearMessages) {
    const std::string out = (m_dir / "x.png").string();
    ProcessResult count = runFxrt({"render", kBasicLit, "--set", "Tint=1,0", "-o", out});
    EXPECT_EQ(count.exitCode, 1) << describe(count);
    EXPECT_NE(count.err.find("takes 4 value"), std::string::npos) << count.err;
    ProcessResult name = runFxrt({"render", kBasicLit, "--set", "Tnt=1,0,0,1", "-o", out});
    EXPECT_EQ(name.exitCode, 1) << describe(name);
    EXPECT_NE(name.err.find("did you mean 'Tint'"), std::string::npos) << name.err;
    ProcessResult technique = runFxrt({"render", kBasicLit, "--technique", "Nope", "-o", out});
    EXPECT_EQ(technique.exitCode, 1) << describe(technique);
    ProcessResult scene = runFxrt({"render", kBasicLit, "--scene", "spere", "-o", out});
    EXPECT_EQ(scene.exitCode, 1) << describe(scene);
    EXPECT_NE(scene.err.find("did you mean 'sphere'"), std::string::npos) << scene.err;
    EXPECT_EQ(runFxrt({"render", kBasicLit, "--size", "0x5", "-o", out}).exitCode, 2);
    EXPECT_EQ(runFxrt({"render", kBasicLit, "--set", "Tint=red", "-o", out}).exitCode, 2);
    EXPECT_FALSE(fs::exists(out)) << "nothing is written for a failed render";
    EXPECT_EQ(runFxrt({"bench"}).exitCode, 2) << "bench without --out";
}

TEST_F(CliGl, TestCommandCreatesGoldensPassesThenCatchesAChange) {
    writeManifest("[1, 0, 0, 1]");
    const std::string manifest = (m_dir / "manifest.json").string();
    const std::string out = (m_dir / "out").string();

    ProcessResult missing = runFxrt({"test", manifest, "--root", FXRT_SOURCE_DIR, "--out", out});
    EXPECT_EQ(missing.exitCode, 1) << "no goldens yet\n" << describe(missing);
    EXPECT_NE(missing.out.find("--update-goldens"), std::string::npos) << missing.out;

    ProcessResult update = runFxrt({"test", manifest, "--root", FXRT_SOURCE_DIR, "--update-goldens", "--out", out});
    ASSERT_EQ(update.exitCode, 0) << describe(update);
    ASSERT_TRUE(fs::exists(m_dir / "goldens" / "lit-sphere.png"));

    ProcessResult pass = runFxrt({"test", manifest, "--root", FXRT_SOURCE_DIR, "--out", out});
    EXPECT_EQ(pass.exitCode, 0) << describe(pass);
    EXPECT_NE(pass.out.find("2 passed, 0 failed"), std::string::npos) << pass.out;

    ProcessResult filtered = runFxrt({"test", manifest, "--root", FXRT_SOURCE_DIR, "--filter", "*cube", "--out", out});
    EXPECT_EQ(filtered.exitCode, 0) << describe(filtered);
    EXPECT_NE(filtered.out.find("1 passed, 0 failed"), std::string::npos) << filtered.out;
    EXPECT_EQ(runFxrt({"test", manifest, "--root", FXRT_SOURCE_DIR, "--filter", "nomatch", "--out", out}).exitCode, 1);

    writeManifest("[0, 0, 1, 1]");  // the sphere is now blue: its golden must not match
    ProcessResult fail = runFxrt({"test", manifest, "--root", FXRT_SOURCE_DIR, "--out", out});
    EXPECT_EQ(fail.exitCode, 1) << describe(fail);
    EXPECT_NE(fail.out.find("FAIL lit-sphere"), std::string::npos) << fail.out;
    EXPECT_NE(fail.out.find("1 passed, 1 failed"), std::string::npos) << fail.out;
    EXPECT_TRUE(fs::exists(out + "/lit-sphere.actual.png"));
    EXPECT_TRUE(fs::exists(out + "/lit-sphere.diff.png"));
    EXPECT_FALSE(fs::exists(out + "/lit-cube.diff.png")) << "no diff for a passing case";
    std::ifstream report(out + "/report.html");
    std::stringstream html;
    html << report.rdbuf();
    EXPECT_NE(html.str().find("lit-sphere.diff.png"), std::string::npos);
    EXPECT_NE(html.str().find("1 passed, 1 failed"), std::string::npos);
}

TEST_F(CliGl, TestManifestMistakesArePositioned) {
    std::ofstream(m_dir / "bad.json") << "{\"cases\": [\n  {\"name\": \"a\", \"effect\": \"e.fx\", \"golden\": \"a.png\",\n   \"tolerence\": {}}\n]}";
    ProcessResult r = runFxrt({"test", (m_dir / "bad.json").string(), "--out", (m_dir / "out").string()});
    EXPECT_EQ(r.exitCode, 1) << describe(r);
    EXPECT_NE(r.err.find("bad.json:3:4: error: unknown key 'tolerence'"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("did you mean 'tolerance'"), std::string::npos) << r.err;
}

// HLSL that fxc accepts and glslang needs rewritten renders with fxc's meaning
// (tests/fixtures/compat/render: each effect draws one known colour on the full-screen quad).
TEST_F(CliGl, RewrittenHlslRendersWithFxcsMeaning) {
    const fs::path dir = fs::path(FXRT_SOURCE_DIR) / "tests" / "fixtures" / "compat" / "render";
    struct Case {
        const char* effect;
        std::vector<std::string> extra;
        std::array<float, 3> rgb;
    };
    const Case cases[] = {
        {"global_write.fx", {}, {0.5f, 0, 0}},
        {"global_write.fx", {"--set", "Scale=0.5"}, {1, 0, 0}},  // the host still sets it by name
        {"static_init_call.fx", {}, {0, 0.5f, 0}},
        {"array_varyings.fx", {}, {0, 0, 0.75f}},
        {"casts_and_lists.fx", {}, {1, 0.5f, 0}},
        {"any_all_matrix_arrays.fx", {}, {0.5f, 0.5f, 0.75f}},
    };
    int n = 0;
    for (const auto& c : cases) {
        const std::string out = (m_dir / (std::to_string(n++) + ".png")).string();
        std::vector<std::string> args = {"render", (dir / c.effect).string(), "--scene", "fullscreen", "--size", "8x8",
                                         "--timed-frames", "0", "-o", out};
        args.insert(args.end(), c.extra.begin(), c.extra.end());
        ProcessResult r = runFxrt(args);
        ASSERT_EQ(r.exitCode, 0) << c.effect << "\n" << describe(r);
        fxrt::ImageReadResult image = fxrt::readImageFile(out);
        ASSERT_TRUE(image.image.has_value()) << out;
        const auto p = image.image->pixel(4, 4);
        for (int k = 0; k < 3; ++k) EXPECT_NEAR(p[k], c.rgb[k], 0.01f) << c.effect << " channel " << k << " (" << out << ")";
    }
}

// D3D content conventions: an effect that sets no render state (CullMode stays CCW) sees the
// outside of every built-in scene, and its front faces (VFACE > 0): green, never red or black.
TEST_F(CliGl, DefaultStatesShowTheOutsideAndFrontFacesOfEveryScene) {
    const std::string effect = (m_dir / "default_states.fx").string();
    std::ofstream(effect) << "float4x4 WVP : WORLDVIEWPROJECTION;\n"
                             "float4 VS(float4 p : POSITION) : POSITION { return mul(p, WVP); }\n"
                             "float4 VSQuad(float4 p : POSITION) : POSITION { return float4(p.xy, 0.5, 1); }\n"
                             "float4 PS(float face : VFACE) : COLOR0 { return face > 0 ? float4(0, 1, 0, 1) : float4(1, 0, 0, 1); }\n"
                             "technique Mesh { pass P { VertexShader = compile vs_3_0 VS(); PixelShader = compile ps_3_0 PS(); } }\n"
                             "technique Quad { pass P { VertexShader = compile vs_3_0 VSQuad(); PixelShader = compile ps_3_0 PS(); } }\n";
    for (const char* scene : {"sphere", "cube", "plane", "fullscreen"}) {
        const std::string out = (m_dir / (std::string(scene) + ".png")).string();
        ProcessResult r = runFxrt({"render", effect, "--scene", scene, "--technique",
                                   std::string(scene) == "fullscreen" ? "Quad" : "Mesh", "--size", "32x32", "--timed-frames", "0",
                                   "-o", out});
        ASSERT_EQ(r.exitCode, 0) << scene << "\n" << describe(r);
        const auto p = fxrt::readImageFile(out).image->pixel(16, 16);
        EXPECT_GT(p[1], 0.9f) << scene << ": the centre shows no front face (" << p[0] << ", " << p[1] << ", " << p[2] << ")";
        EXPECT_LT(p[0], 0.1f) << scene << ": the centre shows a back face (the inside)";
    }
}
