// Content written for Direct3D hosts, rendered with `fxrt render` as such a host would
// (label gl): FX Composer / SAS scripts (Draw=Buffer, ScriptExternal, loops), the semantic
// and name vocabulary hosts bind, mesh files with tangent frames, camera, time and image
// sequences. Fixtures: tests/fixtures/sas, tests/fixtures/mesh.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "../support/dds_writer.h"
#include "../support/image_checks.h"
#include "fxrt/image/image_io.h"
#include "render_fixture.h"
#include "run_process.h"

namespace fs = std::filesystem;

namespace {

const fs::path kSas = fs::path(FXRT_SOURCE_DIR) / "tests" / "fixtures" / "sas";
const fs::path kMesh = fs::path(FXRT_SOURCE_DIR) / "tests" / "fixtures" / "mesh";

class Content : public RenderFixture {
protected:
    const char* outputFolder() const override { return "content"; }
    fxrt::Image render(std::vector<std::string> args, const std::string& name, ProcessResult* result = nullptr) {
        return renderImage(std::move(args), name, result);
    }
};

float luminance(const fxrt::Image& image, uint32_t x, uint32_t y) {
    const auto p = image.pixel(x, y);
    return (p[0] + p[1] + p[2]) / 3.0f;
}

bool uniform(const fxrt::Image& image) { return fxrt::test::isUniform(image); }

// An FX Composer bloom applied to a picture: a white square on black comes back with a glow
// around it (bright pass, two blurs at half size, composite), which only happens when every
// pass draws its full-screen quad into the target its Script names.
TEST_F(Content, SasBloomRunsItsScriptOnAnInputImage) {
    fxrt::Image input(64, 64);
    for (uint32_t y = 0; y < 64; ++y)
        for (uint32_t x = 0; x < 64; ++x) {
            const bool square = x >= 28 && x < 36 && y >= 28 && y < 36;
            input.setPixel(x, y, square ? std::array<float, 4>{1, 1, 1, 1} : std::array<float, 4>{0, 0, 0, 1});
        }
    fxrt::Diagnostics written;
    ASSERT_TRUE(fxrt::writePngFile(input, (m_dir / "input.png").string(), written));
    const fxrt::Image out =
        render({(kSas / "bloom.fx").string(), "--input", (m_dir / "input.png").string(), "--size", "64x64"}, "bloom.png");
    EXPECT_GT(luminance(out, 32, 32), 0.95f) << "the square itself";
    EXPECT_GT(luminance(out, 40, 32), 0.08f) << "a glow right of the square (bloom)";
    EXPECT_GT(luminance(out, 32, 24), 0.08f) << "a glow above the square (the vertical blur)";
    EXPECT_LT(luminance(out, 2, 2), 0.02f) << "black far from it";
    EXPECT_LT(luminance(out, 61, 61), 0.02f) << "black far from it";

    // Without --input the scene is the test card: still a picture, never the clear colour.
    EXPECT_FALSE(uniform(render({(kSas / "bloom.fx").string(), "--size", "48x32"}, "card.png")));
}

TEST_F(Content, ReflectShowsTheScriptStepsAndWhatEachPassDraws) {
    ProcessResult r = runFxrt({"reflect", (kSas / "bloom.fx").string(), "--json"});
    ASSERT_EQ(r.exitCode, 0) << describe(r);
    const auto j = nlohmann::json::parse(r.out);
    EXPECT_EQ(j["sas"]["scriptOrder"], "postprocess");
    EXPECT_EQ(j["sas"]["technique"], "Bloom");
    const auto& t = j["techniques"][0];
    // ClearSet* are folded into the Clear steps they feed.
    ASSERT_EQ(t["script"].size(), 9u) << t["script"].dump();
    EXPECT_EQ(t["script"][0], "RenderColorTarget0=SceneTexture");
    EXPECT_EQ(t["script"][2], "Clear=Color (0, 0, 0, 1)");
    EXPECT_EQ(t["script"][4], "ScriptExternal=color");
    EXPECT_EQ(t["script"][8], "Pass=Composite");
    for (const auto& p : t["passes"]) EXPECT_EQ(p["draw"], "buffer") << p["name"];
    ProcessResult text = runFxrt({"reflect", (kSas / "bloom.fx").string()});
    EXPECT_NE(text.out.find("script: RenderColorTarget0=SceneTexture;"), std::string::npos) << text.out;
    EXPECT_NE(text.out.find("(draws a full-screen quad)"), std::string::npos) << text.out;
}

// A pass without a Script whose vertex shader transforms nothing is drawn a full-screen
// quad: reflect says so (text and JSON), and render does not claim it drew the sphere.
TEST_F(Content, ScreenSpacePassesAreShownAsQuadsByReflectAndRender) {
    for (const auto& [file, space] : {std::pair{"post_clip.fx", "clipSpace"}, std::pair{"post_pixels.fx", "pixels"}}) {
        ProcessResult r = runFxrt({"reflect", (kSas / file).string(), "--json"});
        ASSERT_EQ(r.exitCode, 0) << describe(r);
        const auto j = nlohmann::json::parse(r.out);
        EXPECT_EQ(j["techniques"][0]["passes"][0]["screenSpace"], space) << file;
        EXPECT_EQ(j["techniques"][0]["passes"][0]["draw"], "geometry") << file;
    }
    ProcessResult text = runFxrt({"reflect", (kSas / "post_pixels.fx").string()});
    EXPECT_NE(text.out.find("(screen-space vertex shader: draws a full-screen quad in pixels)"), std::string::npos)
        << text.out;
    ProcessResult render = runFxrt({"render", (kSas / "post_clip.fx").string(), "--size", "8x8", "-o", (m_dir / "q.png").string()});
    ASSERT_EQ(render.exitCode, 0) << describe(render);
    EXPECT_NE(render.out.find("scene: none (every pass draws a full-screen quad or nothing)"), std::string::npos) << render.out;
    ProcessResult sphere = runFxrt({"reflect", (fs::path(FXRT_SOURCE_DIR) / "effects" / "basic_lit.fx").string(), "--json"});
    EXPECT_EQ(nlohmann::json::parse(sphere.out)["techniques"][0]["passes"][0]["screenSpace"], "no");
}

// DigitalRune names the viewport size by macro, packed into a plain vector (`float4
// AOParameters1; #define ViewportSize AOParameters1.xy`): the host sets those components, so
// the pass is drawn in pixels and covers the target, and the other components keep the
// author's default (here P.zw) or the preview value (Q.zw), which never overwrites the size.
TEST_F(Content, AViewportSizeNamedByMacroDrawsAPixelSpaceQuadAndLeavesTheOtherComponents) {
    const std::string effect = (m_dir / "macro_viewport.fx").string();
    std::ofstream(effect) << "float4 P = float4(0, 0, 0.25, 0.75);\n"
                             "#define ViewportSize P.xy\n"
                             "float4 Q;\n"
                             "#define ScreenSize Q.xy\n"
                             "float4 VS(float4 position : POSITION) : POSITION {\n"
                             "  position.xy /= ViewportSize;\n"
                             "  position.xy = position.xy * float2(2, -2) - float2(1, -1);\n"
                             "  return position; }\n"
                             "float4 VSPreviewed(float4 position : POSITION) : POSITION {\n"
                             "  position.xy /= ScreenSize;\n"
                             "  position.xy = position.xy * float2(2, -2) - float2(1, -1);\n"
                             "  return position; }\n"
                             "float4 PS() : COLOR0 { return float4(P.z, P.w, 0.5, 1); }\n"
                             "float4 PSPreviewed() : COLOR0 { return float4(Q.zw * 0.5, 0.25, 1); }\n"
                             "technique Default { pass P0 { VertexShader = compile vs_3_0 VS(); "
                             "PixelShader = compile ps_3_0 PS(); } }\n"
                             "technique Previewed { pass P0 { VertexShader = compile vs_3_0 VSPreviewed(); "
                             "PixelShader = compile ps_3_0 PSPreviewed(); } }\n";
    ProcessResult text = runFxrt({"reflect", effect});
    ASSERT_EQ(text.exitCode, 0) << describe(text);
    EXPECT_NE(text.out.find("float4 P  [host: VIEWPORTSIZE in .xy, by #define ViewportSize]"), std::string::npos)
        << text.out;
    EXPECT_NE(text.out.find("(screen-space vertex shader: draws a full-screen quad in pixels)"), std::string::npos)
        << text.out;
    ProcessResult json = runFxrt({"reflect", effect, "--json"});
    const auto binding = nlohmann::json::parse(json.out)["parameters"][0]["hostBinding"];
    EXPECT_EQ(binding["by"], "macro");
    EXPECT_EQ(binding["macro"], "ViewportSize");
    EXPECT_EQ(binding["components"], "xy");

    // 16x8: a size read the wrong way round, or left at 1, would not cover the target.
    const std::array<std::pair<uint32_t, uint32_t>, 5> probes{{{0, 0}, {15, 0}, {0, 7}, {15, 7}, {8, 4}}};
    const fxrt::Image byDefault = render({effect, "--technique", "Default", "--size", "16x8"}, "default.png");
    for (const auto& [x, y] : probes) {
        const auto c = byDefault.pixel(x, y);
        EXPECT_NEAR(c[0], 0.25f, 0.01f) << x << "," << y;
        EXPECT_NEAR(c[1], 0.75f, 0.01f) << x << "," << y;
        EXPECT_NEAR(c[2], 0.5f, 0.01f) << x << "," << y;
    }
    ProcessResult r;
    const fxrt::Image previewed = render({effect, "--technique", "Previewed", "--size", "16x8"}, "previewed.png", &r);
    for (const auto& [x, y] : probes) {
        const auto c = previewed.pixel(x, y);
        EXPECT_NEAR(c[0], 0.5f, 0.01f) << x << "," << y << "\n" << r.err;  // Q.zw previewed as 1
        EXPECT_NEAR(c[1], 0.5f, 0.01f) << x << "," << y;
        EXPECT_NEAR(c[2], 0.25f, 0.01f) << x << "," << y;
    }
}

// A pass Script that only clears clears the targets in force (here the host's, after a pass
// that drew white): the frame is the clear colour.
TEST_F(Content, APassScriptThatOnlyClearsClearsTheCurrentTargets) {
    const std::string effect = (m_dir / "clear_only.fx").string();
    std::ofstream(effect) << "float4 Red = {1, 0, 0, 1};\n"
                             "float4 VS(float3 p : POSITION) : POSITION { return float4(p, 1); }\n"
                             "float4 PS() : COLOR { return 1; }\n"
                             "technique T < string Script = \"Pass=White; Pass=Clear;\"; > {\n"
                             "  pass White < string Script = \"Draw=Buffer;\"; > { VertexShader = compile vs_3_0 VS(); PixelShader = compile ps_3_0 PS(); }\n"
                             "  pass Clear < string Script = \"ClearSetColor=Red; Clear=Color;\"; > { VertexShader = compile vs_3_0 VS(); PixelShader = compile ps_3_0 PS(); }\n"
                             "}\n";
    const auto p = render({effect, "--size", "8x8"}, "clear_only.png").pixel(4, 4);
    EXPECT_NEAR(p[0], 1.0f, 0.01f);
    EXPECT_NEAR(p[1], 0.0f, 0.01f) << "the clear-only pass did not clear";
}

// LoopByCount=Count runs the pass Count times; LoopGetIndex hands each run its index.
TEST_F(Content, SasLoopsRunThePassCountTimesWithItsIndex) {
    const fxrt::Image out = render({(kSas / "loop.fx").string(), "--size", "8x8"}, "loop.png");
    const auto p = out.pixel(4, 4);
    EXPECT_NEAR(p[0], 0.3f, 0.01f) << "three additive runs of 0.1";
    EXPECT_NEAR(p[1], 0.5f, 0.01f) << "only the run with index 2 adds green";
    const fxrt::Image twice = render({(kSas / "loop.fx").string(), "--size", "8x8", "--set", "Count=5"}, "loop5.png");
    EXPECT_NEAR(twice.pixel(4, 4)[0], 0.5f, 0.01f) << "the count is the parameter's value at draw time";
}

// A texture nobody gave a file shows the magenta checker whatever its kind; a 2D array or a
// volume once sampled the black of an incomplete texture instead.
TEST_F(Content, UnboundArrayAndVolumeTexturesShowTheChecker) {
    const std::string effect = (m_dir / "arrays.fx").string();
    std::ofstream(effect) << "Texture2DArray Layers;\nTexture3D Volume;\nSamplerState Point { Filter = MIN_MAG_MIP_POINT; };\n"
                             "struct V { float4 p : SV_Position; float2 uv : TEXCOORD0; };\n"
                             "V VS(float3 p : POSITION, float2 uv : TEXCOORD0) { V o; o.p = float4(p, 1); o.uv = uv; return o; }\n"
                             "float4 PS(V i) : SV_Target { return i.uv.x < 0.5 ? Layers.Sample(Point, float3(i.uv * 4, 0))\n"
                             "                                                 : Volume.Sample(Point, float3(i.uv * 4, 0.5)); }\n"
                             "technique10 T { pass P < string Script = \"Draw=Buffer;\"; > { SetVertexShader(CompileShader(vs_4_0, VS()));\n"
                             "  SetGeometryShader(NULL); SetPixelShader(CompileShader(ps_4_0, PS())); } }\n";
    const fxrt::Image out = render({effect, "--size", "32x16"}, "arrays.png");
    for (uint32_t x : {4u, 20u}) {
        float brightest = 0;
        for (uint32_t y = 0; y < 16; ++y) brightest = std::max(brightest, out.pixel(x, y)[0]);
        EXPECT_GT(brightest, 0.9f) << "no magenta in column " << x << (x < 16 ? " (2D array)" : " (volume)");
    }
}

// Nested loops multiply; a Script that would run billions of passes a frame stops with a
// message instead of hanging the host.
TEST_F(Content, ARunawayScriptStopsWithAMessage) {
    ProcessResult r = runFxrt({"render", (kSas / "nested_loops.fx").string(), "--size", "4x4", "--timed-frames", "0", "-o",
                               (m_dir / "x.png").string()});
    EXPECT_EQ(r.exitCode, 1) << describe(r);
    EXPECT_NE(r.err.find("Script runs more than 65536 steps in one frame"), std::string::npos) << r.err;
}

// XNA and DXSDK hosts set World/View/Projection by name: fxrt binds them the same way, and
// reflect says so.
TEST_F(Content, MatricesAndLightsNamedTheD3DWayAreBound) {
    const fxrt::Image out = render({(kSas / "named_matrices.fx").string(), "--size", "32x32"}, "named.png");
    EXPECT_FALSE(uniform(out)) << "World/View/Projection were left at zero";
    ProcessResult r = runFxrt({"reflect", (kSas / "named_matrices.fx").string(), "--json"});
    ASSERT_EQ(r.exitCode, 0) << describe(r);
    const auto j = nlohmann::json::parse(r.out);
    EXPECT_EQ(j["parameters"][0]["hostBinding"]["value"], "WORLD");
    EXPECT_EQ(j["parameters"][0]["hostBinding"]["by"], "name");
    EXPECT_EQ(j["parameters"][3]["hostBinding"]["value"], "LIGHTDIRECTION");
    // A value set by hand wins over a binding made by name.
    ProcessResult set;
    const fxrt::Image dark =
        render({(kSas / "named_matrices.fx").string(), "--size", "32x32", "--set", "LightDirection=0,0,1"}, "set.png", &set);
    EXPECT_LT(luminance(dark, 16, 16), luminance(out, 16, 16)) << "light from behind the sphere";
}

TEST_F(Content, AMisspeltSemanticAndAnUnsetMatrixAreReported) {
    ProcessResult check = runFxrt({"check", (kSas / "unset_matrix.fx").string()});
    EXPECT_EQ(check.exitCode, 0) << describe(check);
    EXPECT_NE(check.err.find("unset_matrix.fx:2:10: warning: semantic 'WorldViewProjecton' of parameter 'WorldViewProj' is "
                             "not one the host binds; did you mean 'WORLDVIEWPROJECTION'?"),
              std::string::npos)
        << check.err;
    ProcessResult render;
    this->render({(kSas / "unset_matrix.fx").string(), "--size", "8x8"}, "unset.png", &render);
    EXPECT_NE(render.err.find("warning: matrix 'WorldViewProj' is never set: semantic 'WorldViewProjecton' is not one the "
                              "host binds, no default value and no --set"),
              std::string::npos)
        << render.err;
}

TEST_F(Content, TimeAndImageSequences) {
    const fxrt::Image at = render({(kSas / "time.fx").string(), "--size", "4x4", "--time", "1.25"}, "time.png");
    EXPECT_NEAR(at.pixel(2, 2)[0], 0.25f, 0.01f);
    EXPECT_NEAR(at.pixel(2, 2)[1], 0.0f, 0.01f) << "ELAPSEDTIME of a single frame is 0";

    ProcessResult r = runFxrt({"render", (kSas / "time.fx").string(), "--size", "4x4", "--frames", "3", "--fps", "4", "--time",
                               "0.25", "-o", (m_dir / "seq").string() + "/"});
    ASSERT_EQ(r.exitCode, 0) << describe(r);
    EXPECT_NE(r.out.find("wrote 3 frames"), std::string::npos) << r.out;
    const float expected[3] = {0.25f, 0.5f, 0.75f};
    for (int i = 0; i < 3; ++i) {
        char name[32];
        std::snprintf(name, sizeof name, "frame_%04d.png", i);
        auto image = fxrt::readImageFile((m_dir / "seq" / name).string());
        ASSERT_TRUE(image.image) << name;
        EXPECT_NEAR(image.image->pixel(1, 1)[0], expected[i], 0.01f) << name;
        if (i > 0) EXPECT_NEAR(image.image->pixel(1, 1)[1], 1.0f, 0.01f) << name << ": ELAPSEDTIME = 1/fps";
    }
    ProcessResult pattern = runFxrt({"render", (kSas / "time.fx").string(), "--size", "4x4", "--frames", "2", "-o",
                                     (m_dir / "shot_%03d.png").string()});
    ASSERT_EQ(pattern.exitCode, 0) << describe(pattern);
    EXPECT_TRUE(fs::exists(m_dir / "shot_001.png"));
    ProcessResult bad = runFxrt({"render", (kSas / "time.fx").string(), "--frames", "2", "-o", (m_dir / "one.png").string()});
    EXPECT_EQ(bad.exitCode, 2) << describe(bad);
    EXPECT_NE(bad.err.find("-o must be a folder or a pattern"), std::string::npos) << bad.err;
}

TEST_F(Content, CameraOption) {
    const fxrt::Image front = render({(kSas / "named_matrices.fx").string(), "--size", "32x32"}, "front.png");
    const fxrt::Image behind = render({(kSas / "named_matrices.fx").string(), "--size", "32x32", "--camera",
                                       "eye=0,0,-3 target=0,0,0", "--camera", "fov=30"},
                                      "behind.png");
    EXPECT_NE(luminance(front, 16, 16), luminance(behind, 16, 16)) << "the other side of the lit sphere";
    for (const char* bad : {"eye=1,2", "fov=200", "eyes=0,0,3", "eye=0,0,0 target=0,0,0", "up=0,0,0"}) {
        ProcessResult r = runFxrt({"render", (kSas / "named_matrices.fx").string(), "--camera", bad, "-o",
                                   (m_dir / "x.png").string()});
        EXPECT_EQ(r.exitCode, 2) << bad << "\n" << describe(r);
        EXPECT_NE(r.err.find("--camera"), std::string::npos) << r.err;
    }
}

// Tangent-space normal mapping on a loaded mesh: the normal map tilts the right half of the
// quad towards +u (the tangent), which faces the host's light; the left half faces away.
TEST_F(Content, NormalMappingOnLoadedMeshes) {
    for (const char* mesh : {"quad.gltf", "quad.glb", "quad.obj"}) {
        const fxrt::Image out = render({(kMesh / "normal_map.fx").string(), "--mesh", (kMesh / mesh).string(), "--size", "32x32",
                                        "--root", kMesh.string()},
                                       std::string(mesh) + ".png");
        EXPECT_GT(luminance(out, 22, 16), 0.4f) << mesh << ": the half tilted towards the light";
        EXPECT_LT(luminance(out, 9, 16), 0.05f) << mesh << ": the half tilted away";
    }
    // The built-in meshes carry tangents and binormals too.
    EXPECT_FALSE(uniform(render({(kMesh / "normal_map.fx").string(), "--scene", "sphere", "--size", "32x32"}, "sphere.png")));
}

TEST_F(Content, MeshFilesThatCannotBeUsedAreDiagnostics) {
    ProcessResult escape = runFxrt({"render", (kMesh / "normal_map.fx").string(), "--mesh", (kMesh / "escape.gltf").string(),
                                    "--root", kMesh.string(), "-o", (m_dir / "x.png").string()});
    EXPECT_EQ(escape.exitCode, 1) << describe(escape);
    EXPECT_NE(escape.err.find("escape.gltf"), std::string::npos) << escape.err;
    EXPECT_NE(escape.err.find("outside the sandbox root"), std::string::npos) << escape.err;
    EXPECT_FALSE(fs::exists(m_dir / "x.png"));

    std::ofstream(m_dir / "broken.obj") << "v 1 2\nf 1 2 3\n";
    ProcessResult broken = runFxrt({"render", (kMesh / "normal_map.fx").string(), "--mesh", (m_dir / "broken.obj").string(),
                                    "-o", (m_dir / "y.png").string()});
    EXPECT_EQ(broken.exitCode, 1) << describe(broken);
    EXPECT_NE(broken.err.find("broken.obj"), std::string::npos) << broken.err;

    ProcessResult unknown = runFxrt({"render", (kMesh / "normal_map.fx").string(), "--mesh", (kMesh / "normal_map.fx").string(),
                                     "-o", (m_dir / "z.png").string()});
    EXPECT_EQ(unknown.exitCode, 1) << describe(unknown);
    EXPECT_NE(unknown.err.find("unknown mesh format '.fx'"), std::string::npos) << unknown.err;
}

// D3D9 draws with an element missing from the vertex declaration; a previewing host stands
// in for the application's data, with a warning that says what the mesh has and what the
// input reads: skinning data the rest pose, a per-instance matrix the identity, a second set
// of an attribute the first set, anything else D3D9's (0,0,0,1). D3D10 samples' own
// spellings of the standard semantics (POS, TEXTURE0) read the standard streams.
TEST_F(Content, AMissingVertexInputIsAWarningThatSaysWhatTheMeshHas) {
    const std::string effect = (m_dir / "skinned.fx").string();
    std::ofstream(effect) << "float4x4 WVP : WORLDVIEWPROJECTION;\n"
                             "float4 VS(float4 p : POSITION, float4 w : BLENDWEIGHT, int4 i : BLENDINDICES, float4 f : FOG,\n"
                             "          inout float4 c : COLOR0) : POSITION {\n"
                             "  c = float4(w.x + i.x, w.w, f.w, 1); return mul(p, WVP); }\n"
                             "float4 PS(float4 c : COLOR0) : COLOR { return c; }\n"
                             "technique T { pass P { VertexShader = compile vs_3_0 VS(); PixelShader = compile ps_3_0 PS(); } }\n";
    ProcessResult r;
    const fxrt::Image out = render({effect, "--size", "16x16"}, "skinned.png", &r);
    EXPECT_NE(r.err.find("warning: technique 'T' pass 'P' reads vertex input BLENDWEIGHT0 which the mesh does not have (it "
                         "has POSITION0, NORMAL0, TEXCOORD0, COLOR0, TANGENT0, BINORMAL0); it reads (1, 0, 0, 0), the rest pose "
                         "there"),
              std::string::npos)
        << r.err;
    EXPECT_NE(r.err.find("reads vertex input BLENDINDICES0 which the mesh does not have"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("reads vertex input FOG0 which the mesh does not have (it has POSITION0, NORMAL0, TEXCOORD0, COLOR0, "
                         "TANGENT0, BINORMAL0); it reads (0, 0, 0, 1) there"),
              std::string::npos)
        << r.err;
    const auto centre = out.pixel(8, 8);
    EXPECT_NEAR(centre[0], 1.0f, 0.01f) << "weight x = 1 on bone index 0";
    EXPECT_NEAR(centre[1], 0.0f, 0.01f) << "weight w = 0";
    EXPECT_NEAR(centre[2], 1.0f, 0.01f) << "an unknown input reads w = 1";

    // XNA/MonoGame instancing: the world matrix in the vertex stream, and a second UV set.
    const std::string instanced = (m_dir / "instanced.fx").string();
    std::ofstream(instanced) << "float4x4 VP : VIEWPROJECTION;\n"
                                "struct VSIn { float4 p : POSITION; float2 uv1 : TEXCOORD1; };\n"
                                "float4 VS(VSIn v, float4x4 world : TEXCOORD4, out float2 uv : TEXCOORD0) : POSITION {\n"
                                "  uv = v.uv1; return mul(mul(v.p, transpose(world)), VP); }\n"
                                "float4 PS(float2 uv : TEXCOORD0) : COLOR { return float4(uv, 0, 1); }\n"
                                "technique T { pass P { VertexShader = compile vs_3_0 VS(); PixelShader = compile ps_3_0 PS(); } }\n";
    ProcessResult ri;
    const fxrt::Image drawn = render({instanced, "--size", "16x16"}, "instanced.png", &ri);
    EXPECT_NE(ri.err.find("reads vertex input TEXCOORD4 which the mesh does not have (it has POSITION0, NORMAL0, TEXCOORD0, "
                          "COLOR0, TANGENT0, BINORMAL0); it reads the identity matrix there"),
              std::string::npos)
        << ri.err;
    EXPECT_NE(ri.err.find("reads vertex input TEXCOORD1 which the mesh does not have (it has POSITION0, NORMAL0, TEXCOORD0, "
                          "COLOR0, TANGENT0, BINORMAL0); it reads the mesh's TEXCOORD0 there"),
              std::string::npos)
        << ri.err;
    EXPECT_FALSE(uniform(drawn)) << "the identity instance transform draws the sphere, coloured by its UVs";

    // NVIDIA / FX Composer effects: the tangent frame in texture coordinates, named for it.
    const std::string nvidia = (m_dir / "nvidia_tangents.fx").string();
    std::ofstream(nvidia) << "float4x4 WVP : WORLDVIEWPROJECTION;\n"
                             "struct VSIn { float4 p : POSITION; float3 Tangent : TEXCOORD6; float3 Binorm : TEXCOORD7; };\n"
                             "float4 VS(VSIn v, out float3 t : TEXCOORD0) : POSITION {\n"
                             "  t = abs(v.Tangent) + abs(v.Binorm); return mul(v.p, WVP); }\n"
                             "float4 PS(float3 t : TEXCOORD0) : COLOR { return float4(t, 1); }\n"
                             "technique T { pass P { VertexShader = compile vs_3_0 VS(); PixelShader = compile ps_3_0 PS(); } }\n";
    ProcessResult rn;
    render({nvidia, "--size", "8x8"}, "nvidia.png", &rn);
    EXPECT_NE(rn.err.find("reads vertex input TEXCOORD6 which the mesh does not have (it has POSITION0, NORMAL0, TEXCOORD0, "
                          "COLOR0, TANGENT0, BINORMAL0); it reads the mesh's TANGENT0 (its name 'v_Tangent' says so) there"),
              std::string::npos)
        << rn.err;
    EXPECT_NE(rn.err.find("reads vertex input TEXCOORD7 which the mesh does not have"), std::string::npos) << rn.err;
    EXPECT_NE(rn.err.find("it reads the mesh's BINORMAL0 (its name"), std::string::npos) << rn.err;
    EXPECT_EQ(drawn.pixel(0, 0)[2], drawn.pixel(8, 8)[2]);
    EXPECT_NE(drawn.pixel(0, 0), drawn.pixel(8, 8)) << "the sphere covers the centre, not the corner";

    const std::string d3d10 = (m_dir / "d3d10_layout.fx").string();
    std::ofstream(d3d10) << "matrix WVP : WORLDVIEWPROJECTION;\n"
                            "struct VSIn { float4 Pos : POS; float2 Tex : TEXTURE0; };\n"
                            "struct VSOut { float4 Pos : SV_POSITION; float2 Tex : TEXCOORD0; };\n"
                            "VSOut VS(VSIn i) { VSOut o; o.Pos = mul(i.Pos, WVP); o.Tex = i.Tex; return o; }\n"
                            "float4 PS(VSOut i) : SV_Target { return float4(i.Tex, 0, 1); }\n"
                            "technique10 T { pass P { SetVertexShader(CompileShader(vs_4_0, VS())); SetGeometryShader(NULL);\n"
                            "  SetPixelShader(CompileShader(ps_4_0, PS())); } }\n";
    ProcessResult aliased;
    const fxrt::Image uv = render({d3d10, "--size", "16x16"}, "d3d10.png", &aliased);
    EXPECT_EQ(aliased.err.find("does not have"), std::string::npos) << aliased.err;
    EXPECT_FALSE(uniform(uv)) << "the UVs came from TEXCOORD0";
}

// An int/uint vertex input reads integers: the mesh's floats rounded (GL leaves a float stream
// read into an integer input undefined; llvmpipe handed over the float's bits, 1.0f read as
// 1065353216), and an input the mesh lacks its stand-in (BLENDINDICES 0, the rest pose).
TEST_F(Content, IntegerVertexInputsReadTheMeshRounded) {
    const std::string effect = (m_dir / "integer_inputs.fx").string();
    std::ofstream(effect) << "float4x4 WVP : WORLDVIEWPROJECTION;\n"
                             "struct VSIn { float4 p : POSITION; int3 n : NORMAL; uint2 uv : TEXCOORD0; int4 c : COLOR0;\n"
                             "              int4 bone : BLENDINDICES; };\n"
                             "struct VSOut { float4 p : SV_Position; float4 c : COLOR0; };\n"
                             "VSOut VS(VSIn v) {\n"
                             "  VSOut o; o.p = mul(v.p, WVP);\n"
                             "  const bool rounded = all(abs(v.n) <= 1) && all(v.uv <= 1) && all(v.c == 1) && all(v.bone == 0);\n"
                             "  o.c = rounded ? float4(0, 1, 0, 1) : float4(1, 0, 0, 1); return o; }\n"
                             "float4 PS(VSOut i) : SV_Target { return i.c; }\n"
                             "technique10 T { pass P { SetVertexShader(CompileShader(vs_4_0, VS())); SetGeometryShader(NULL);\n"
                             "  SetPixelShader(CompileShader(ps_4_0, PS())); } }\n";
    ProcessResult r;
    const fxrt::Image out = render({effect, "--size", "16x16"}, "integer_inputs.png", &r);
    const auto centre = out.pixel(8, 8);
    EXPECT_NEAR(centre[0], 0.0f, 0.01f) << "red: an integer input read something else than its rounded value\n" << r.err;
    EXPECT_NEAR(centre[1], 1.0f, 0.01f) << r.err;
    for (uint32_t y = 0; y < 16; ++y)
        for (uint32_t x = 0; x < 16; ++x) EXPECT_LT(out.pixel(x, y)[0], 0.01f) << "red at " << x << "," << y;
}

// The host's full-screen quad feeds an integer texture coordinate the texel coordinates of the
// target (DXSDK GPUSpectrogram: `uint2 tex : TEXTURE0` over 0..width, 0..height, divided by
// `g_TextureSize`, which the host sets to the target's size): pixel (x, y) reads (x, y).
TEST_F(Content, AnIntegerTexcoordOnTheFullScreenQuadHoldsTexels) {
    const std::string effect = (m_dir / "texel_gradient.fx").string();
    std::ofstream(effect) << "float2 g_TextureSize;\n"
                             "struct VSIn { float3 pos : POSITION; uint2 texel : TEXCOORD0; };\n"
                             "struct VSOut { float4 pos : SV_Position; float2 texel : TEXCOORD0; };\n"
                             "VSOut VS(VSIn i) { VSOut o; o.pos = float4(i.pos.xy, 0.5, 1); o.texel = i.texel; return o; }\n"
                             "float4 PS(VSOut i) : SV_Target {\n"
                             "  uint2 t = (uint2)i.texel;\n"
                             "  return float4(t / g_TextureSize, t.x == 3 && t.y == 5 ? 1 : 0, 1); }\n"
                             "technique10 T { pass P { SetVertexShader(CompileShader(vs_4_0, VS())); SetGeometryShader(NULL);\n"
                             "  SetPixelShader(CompileShader(ps_4_0, PS())); } }\n";
    ProcessResult r;
    const fxrt::Image out = render({effect, "--size", "16x8"}, "texel_gradient.png", &r);
    EXPECT_EQ(r.err.find("g_TextureSize = 1"), std::string::npos) << "host-set, not a preview value:\n" << r.err;
    for (const auto& [x, y] : {std::pair<uint32_t, uint32_t>{0, 0}, {15, 7}, {8, 2}, {3, 5}, {12, 0}, {0, 6}}) {
        const auto p = out.pixel(x, y);
        EXPECT_NEAR(p[0], float(x) / 16.0f, 0.01f) << "texel x at " << x << "," << y << "\n" << r.err;
        EXPECT_NEAR(p[1], float(y) / 8.0f, 0.01f) << "texel y (0 at the top) at " << x << "," << y;
        EXPECT_NEAR(p[2], x == 3 && y == 5 ? 1.0f : 0.0f, 0.01f) << "exactly one texel is (3, 5): at " << x << "," << y;
    }
}

// HLSL matrix swizzles (zero- and one-based) read the elements fxc reads: glslang alone
// compiles them to wrong values with only a warning.
TEST_F(Content, MatrixSwizzlesReadTheElementsTheyName) {
    const std::string effect = (m_dir / "swizzle.fx").string();
    std::ofstream(effect) << "float4x4 WVP : WORLDVIEWPROJECTION;\n"
                             "float4x4 M = {1, 0, 0, 0,  0, 1, 0, 0,  0, 0, 1, 0,  0.25, 0.5, 0.75, 1};\n"
                             "float4 VS(float4 p : POSITION) : POSITION { return mul(p, WVP); }\n"
                             "float4 PS() : COLOR { return float4(M._m30_m31 * 0.5 + M._42_43 * 0.5, M._m32, M._44); }\n"
                             "technique T { pass P { VertexShader = compile vs_3_0 VS(); PixelShader = compile ps_3_0 PS(); } }\n";
    ProcessResult r;
    const fxrt::Image out = render({effect, "--size", "8x8"}, "swizzle.png", &r);
    EXPECT_EQ(r.err.find("matrix swizzle"), std::string::npos) << r.err;
    const auto centre = out.pixel(4, 4);
    EXPECT_NEAR(centre[0], 0.375f, 0.01f);
    EXPECT_NEAR(centre[1], 0.625f, 0.01f);
    EXPECT_NEAR(centre[2], 0.75f, 0.01f);
}

// Struct parameters, HLSL-packed (a float3 right after a float, a struct after a float2):
// the effect compiles (GLSL has no such packing; SPIRV-Cross refused the block) and each
// member is a parameter named the D3DX way, set with --set and read where it was written.
TEST_F(Content, StructParameterMembersAreSetByTheirD3DNames) {
    const std::string effect = (m_dir / "struct_parameters.fx").string();
    std::ofstream(effect) << "float4x4 WVP : WORLDVIEWPROJECTION;\n"
                             "struct Inner { float2 k; float s; };\n"
                             "struct Light { float range; float3 color; Inner inner[2]; float4x4 m; bool on; };\n"
                             "Light lights[2];\n"
                             "float after;\n"
                             "float4 VS(float4 p : POSITION) : POSITION { return mul(p, WVP); }\n"
                             "float4 PS() : COLOR { Light l = lights[1];\n"
                             "  return float4(l.color.r * l.range, l.inner[1].k.y + l.m[3].y, l.on ? after : 0, 1); }\n"
                             "technique T { pass P { VertexShader = compile vs_3_0 VS(); PixelShader = compile ps_3_0 PS(); } }\n";
    ProcessResult r;
    const fxrt::Image out =
        render({effect, "--size", "8x8", "--set", "lights[1].color=0.5,0,0", "--set", "lights[1].range=0.5", "--set",
                "lights[1].inner[1].k=0,0.25", "--set", "lights[1].m=1,0,0,0,0,1,0,0,0,0,1,0,0,0.25,0,1", "--set",
                "lights[1].on=1", "--set", "after=0.75", "--set", "lights[0].color=1,1,1"},
               "struct_parameters.png", &r);
    const auto centre = out.pixel(4, 4);
    EXPECT_NEAR(centre[0], 0.25f, 0.01f) << r.err;
    EXPECT_NEAR(centre[1], 0.5f, 0.01f);
    EXPECT_NEAR(centre[2], 0.75f, 0.01f);
    // reflect lists the members with the struct.
    const ProcessResult reflected = runFxrt({"reflect", effect});
    EXPECT_NE(reflected.out.find("float2 lights[1].inner[1].k"), std::string::npos) << reflected.out;
    EXPECT_NE(reflected.out.find(" lights[0].on"), std::string::npos) << reflected.out;

    // A struct array too large to list member by member (hostile, or a huge table) is a warning.
    const std::string huge = (m_dir / "huge_struct.fx").string();
    std::ofstream(huge) << "struct S { float a; float b; };\n"
                           "S table[3000];\n"
                           "float4 PS(float2 uv : TEXCOORD0) : COLOR0 { return table[int(uv.x * 2999)].a; }\n"
                           "technique T { pass P { PixelShader = compile ps_3_0 PS(); } }\n";
    const ProcessResult big = runFxrt({"reflect", huge});
    EXPECT_EQ(big.exitCode, 0) << big.err;
    EXPECT_NE(big.err.find("struct parameter 'table' has more than 4096 members"), std::string::npos) << big.err;
    EXPECT_EQ(big.out.find("table[0].a"), std::string::npos);
}

// The DXSDK PostProcess convention: a kernel in pixels (`PixelKernel`) reaches the shader as
// texels through `TexelKernel < string ConvertPixelsToTexels = "PixelKernel"; >`, divided by
// the target's size every frame; a name that is not a parameter is a warning.
TEST_F(Content, ConvertPixelsToTexelsDividesTheKernelByTheTargetSize) {
    const std::string effect = (m_dir / "pixels_to_texels.fx").string();
    std::ofstream(effect) << "float2 PixelKernel[2] = { {2, 4}, {-8, 1} };\n"
                             "float2 TexelKernel[2] < string ConvertPixelsToTexels = \"PixelKernel\"; >;\n"
                             "float4 Stray < string ConvertPixelsToTexels = \"NoSuchKernel\"; >;\n"
                             "float4 PS(float2 uv : TEXCOORD0) : COLOR0 {\n"
                             "  return float4(TexelKernel[0] * 4, -TexelKernel[1].x * 2, TexelKernel[1].y * 8 + Stray.x); }\n"
                             "technique PostProcess { pass P0 { PixelShader = compile ps_2_0 PS(); ZEnable = false; } }\n";
    ProcessResult r;
    const fxrt::Image out = render({effect, "--size", "16x32"}, "pixels_to_texels.png", &r);
    const auto centre = out.pixel(8, 16);
    EXPECT_NEAR(centre[0], 0.5f, 0.01f) << r.err;   // 2 / 16 * 4
    EXPECT_NEAR(centre[1], 0.5f, 0.01f);            // 4 / 32 * 4
    EXPECT_NEAR(centre[2], 1.0f, 0.01f);            // 8 / 16 * 2
    EXPECT_NEAR(centre[3], 0.25f, 0.01f);            // 1 / 32 * 8; Stray stays 0
    EXPECT_NE(r.err.find("ConvertPixelsToTexels = \"NoSuchKernel\" on 'Stray' names no parameter"), std::string::npos) << r.err;
    EXPECT_EQ(r.err.find("TexelKernel = 1"), std::string::npos) << "host-set, not a preview value:\n" << r.err;
}

// A D3D9 pass with a vertex shader alone (`PixelShader = NULL;`, or none written) is drawn with
// default texture stages: the vertex shader's COLOR0, white where it writes none. A pass that
// sets a texture-stage state stays not runnable, with the state named.
TEST_F(Content, AVertexShaderOnlyPassDrawsItsDiffuseColour) {
    const std::string effect = (m_dir / "vertex_only.fx").string();
    std::ofstream(effect) << "float4x4 WVP : WORLDVIEWPROJECTION;\n"
                             "void VS(float4 p : POSITION, out float4 o : POSITION, out float4 c : COLOR0) {\n"
                             "  o = mul(p, WVP); c = float4(0.25, 0.5, 0.75, 1); }\n"
                             "float4 VSPlain(float4 p : POSITION) : POSITION { return mul(p, WVP); }\n"
                             "technique Coloured { pass P { VertexShader = compile vs_2_0 VS(); PixelShader = NULL; } }\n"
                             "technique White { pass P { VertexShader = compile vs_1_1 VSPlain(); } }\n"
                             "technique Staged { pass P { VertexShader = compile vs_2_0 VS(); ColorOp[0] = SelectArg1; } }\n";
    ProcessResult r;
    const fxrt::Image coloured = render({effect, "--size", "8x8"}, "coloured.png", &r);
    const auto c = coloured.pixel(4, 4);
    EXPECT_NEAR(c[0], 0.25f, 0.01f) << r.err;
    EXPECT_NEAR(c[1], 0.5f, 0.01f);
    EXPECT_NEAR(c[2], 0.75f, 0.01f);
    EXPECT_NE(r.err.find("'Staged' cannot run on OpenGL: fixed-function state 'ColorOp[0]'"), std::string::npos) << r.err;
    const fxrt::Image white = render({effect, "--size", "8x8", "-t", "White"}, "white.png", &r);
    EXPECT_NEAR(white.pixel(4, 4)[0], 1.0f, 0.01f) << r.err;
    EXPECT_NEAR(white.pixel(0, 0)[0], 0.0f, 0.01f) << "the sphere, not a full-screen quad";
}

// A skybox as D3D content writes it: the vertex shader keeps only the rotation of VIEW, so the
// eye sits at the centre of the mesh, and CullMode = CCW culls every triangle of the host's
// outward-wound sphere. The host draws it inward-wound, as the application's mesh is: the whole
// frame shows the sky, every pixel a front face (VFACE > 0), and a note names the pass.
const char* const kSkyboxEffect =
    "float4x4 View : VIEW;\n"
    "float4x4 Projection : PROJECTION;\n"
    "struct VOut { float4 pos : POSITION; float3 dir : TEXCOORD0; };\n"
    "VOut VS(float3 p : POSITION) {\n"
    "  float4x4 rotation = View; rotation[3] = float4(0, 0, 0, 1);\n"
    "  VOut o; o.pos = mul(mul(float4(p, 1), rotation), Projection); o.dir = p; return o; }\n"
    "float4 PS(float3 dir : TEXCOORD0, float face : VFACE) : COLOR0 {\n"
    "  return face > 0 ? float4(0, 1, abs(normalize(dir).z), 1) : float4(1, 0, 0, 1); }\n";

TEST_F(Content, ASkyboxSeenFromInsideItsMeshIsDrawnInwardWound) {
    const std::string effect = (m_dir / "skybox.fx").string();
    std::ofstream(effect) << kSkyboxEffect
                          << "technique Sky { pass Dome { VertexShader = compile vs_3_0 VS(); PixelShader = compile ps_3_0 PS();\n"
                             "  CullMode = CCW; } }\n";
    ProcessResult r;
    const fxrt::Image sky = render({effect, "--size", "32x32"}, "sky.png", &r);
    for (const auto [x, y] : {std::pair{0u, 0u}, {31u, 0u}, {0u, 31u}, {31u, 31u}, {16u, 16u}}) {
        const auto p = sky.pixel(x, y);
        EXPECT_GT(p[1], 0.9f) << "no sky at " << x << "," << y << "\n" << r.err;
        EXPECT_LT(p[0], 0.1f) << "a back face at " << x << "," << y << " (VFACE must say front)";
    }
    EXPECT_NE(r.err.find("note"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("pass 'Dome': every triangle of the mesh faced away from the camera"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("drawn inward-wound"), std::string::npos) << r.err;
}

// Draws that legitimately pass no samples keep the mesh as it is: an outward draw of an object
// behind the camera (flipped, it still draws nothing), and a pass with the stencil test on,
// where both windings matter as they are (z-fail shadow volumes).
TEST_F(Content, ADrawThatLegitimatelyDrawsNothingIsNotFlipped) {
    const std::string behind = (m_dir / "behind.fx").string();
    std::ofstream(behind) << "float4x4 WVP : WORLDVIEWPROJECTION;\n"
                             "float4 VS(float4 p : POSITION) : POSITION { return mul(p, WVP); }\n"
                             "float4 PS() : COLOR0 { return float4(0, 1, 0, 1); }\n"
                             "technique T { pass P { VertexShader = compile vs_3_0 VS(); PixelShader = compile ps_3_0 PS();\n"
                             "  CullMode = CCW; } }\n";
    ProcessResult r;
    const fxrt::Image away =
        render({behind, "--size", "16x16", "--camera", "eye=0,0,3 target=0,0,6"}, "away.png", &r);
    EXPECT_TRUE(uniform(away)) << "the sphere is behind the camera\n" << r.err;
    EXPECT_EQ(r.err.find("inward-wound"), std::string::npos) << r.err;

    const std::string stencil = (m_dir / "stencil.fx").string();
    std::ofstream(stencil) << kSkyboxEffect
                           << "technique Sky { pass Dome { VertexShader = compile vs_3_0 VS(); PixelShader = compile ps_3_0 PS();\n"
                              "  CullMode = CCW; StencilEnable = true; StencilFunc = Always; StencilPass = Incr; } }\n";
    const fxrt::Image culled = render({stencil, "--size", "16x16"}, "stencil.png", &r);
    EXPECT_TRUE(uniform(culled)) << "with the stencil test on the mesh is drawn as it is\n" << r.err;
    EXPECT_EQ(r.err.find("inward-wound"), std::string::npos) << r.err;
}

// With no --technique, a depth-only technique first in the file (a shadow pass writing no
// colour) is passed over for the first one that draws something to look at.
TEST_F(Content, TheDefaultTechniqueIsTheFirstThatWritesColour) {
    const std::string effect = (m_dir / "shadow_first.fx").string();
    std::ofstream(effect) << "float4x4 WVP : WORLDVIEWPROJECTION;\n"
                             "float4 VS(float4 p : POSITION) : POSITION { return mul(p, WVP); }\n"
                             "float4 PS() : COLOR { return float4(0, 1, 0, 1); }\n"
                             "technique Shadow { pass P { VertexShader = compile vs_2_0 VS(); PixelShader = NULL;\n"
                             "  ColorWriteEnable = 0; } }\n"
                             "technique Scene { pass P { VertexShader = compile vs_2_0 VS(); PixelShader = compile ps_2_0 PS(); } }\n";
    ProcessResult r;
    const fxrt::Image out = render({effect, "--size", "8x8"}, "shadow_first.png", &r);
    EXPECT_NE(r.out.find("technique: Scene"), std::string::npos) << r.out << r.err;
    EXPECT_NEAR(out.pixel(4, 4)[1], 1.0f, 0.01f);
}

// An array member of a varying struct (`float4 Offset[3] : TEXCOORD1`, as SMAA passes its
// offsets): element i is TEXCOORD(1 + i) on both sides, so the program links and each element
// arrives where it was written.
TEST_F(Content, ArrayVaryingsLinkElementByElement) {
    const std::string effect = (m_dir / "array_varying.fx").string();
    std::ofstream(effect) << "float4x4 WVP : WORLDVIEWPROJECTION;\n"
                             "struct V { float2 uv : TEXCOORD0; float4 offset[3] : TEXCOORD1; float4 pos : SV_Position; };\n"
                             "struct P { float2 uv : TEXCOORD0; float4 offset[3] : TEXCOORD1; };\n"
                             "V VS(float4 p : POSITION) { V v; v.uv = 0; v.pos = mul(p, WVP);\n"
                             "  v.offset[0] = float4(0.1, 0, 0, 0); v.offset[1] = float4(0, 0.5, 0, 0);\n"
                             "  v.offset[2] = float4(0, 0, 0.9, 1); return v; }\n"
                             "float4 PS(P i) : SV_Target { return float4(i.offset[0].x, i.offset[1].y, i.offset[2].z, 1); }\n"
                             "technique10 T { pass P0 { SetVertexShader(CompileShader(vs_4_0, VS())); SetGeometryShader(NULL);\n"
                             "  SetPixelShader(CompileShader(ps_4_0, PS())); } }\n";
    ProcessResult r;
    const fxrt::Image out = render({effect, "--size", "8x8"}, "array_varying.png", &r);
    const auto centre = out.pixel(4, 4);
    EXPECT_NEAR(centre[0], 0.1f, 0.01f) << r.err;
    EXPECT_NEAR(centre[1], 0.5f, 0.01f);
    EXPECT_NEAR(centre[2], 0.9f, 0.01f);
}

// A tessellated pass draws the mesh's triangles as 3-point patches (golden
// `tessellated-pass-on-the-sphere`); a hull shader that takes other patches says so.
TEST_F(Content, AHullShaderTakingQuadPatchesIsAnErrorOnATriangleMesh) {
    std::string text;
    {
        std::ifstream in(fs::path(FXRT_SOURCE_DIR) / "tests/fixtures/content/tessellated.fx");
        text.assign(std::istreambuf_iterator<char>(in), {});
    }
    for (const char* from : {"InputPatch<ControlPoint, 3> patch)", "InputPatch<ControlPoint, 3> patch, uint"}) {
        const size_t at = text.find(from);
        ASSERT_NE(at, std::string::npos) << from;
        text.replace(text.find("3>", at), 2, "4>");
    }
    const std::string effect = (m_dir / "quad_patches.fx").string();
    std::ofstream(effect) << text;
    ProcessResult r = runFxrt({"render", effect, "--size", "8x8", "-o", (m_dir / "quad.png").string()});
    EXPECT_EQ(r.exitCode, 1) << describe(r);
    EXPECT_NE(r.err.find("its hull shader takes 4-point patches; the mesh has triangles (3-point patches)"), std::string::npos)
        << r.err;
}

// DDS as real effects name them: a BC1 2D texture uploaded compressed, an RGBA8 cube map
// with a colour per face, a volume texture; a cube file sampled as 2D is refused by message.
TEST_F(Content, DdsTexturesTwoDCubeAndVolume) {
    using namespace fxrt::test;
    auto write = [&](const char* name, const std::vector<uint8_t>& bytes) {
        std::ofstream(m_dir / name, std::ios::binary).write(reinterpret_cast<const char*>(bytes.data()), std::streamsize(bytes.size()));
    };
    DdsSpec bc1;
    bc1.fourCC = fourCC("DXT1");
    write("red_bc1.dds", ddsFile(bc1, bc1Block(0xF800)));
    DdsSpec rgba;
    rgba.width = rgba.height = 1;
    rgba.rgbBits = 32;
    rgba.rMask = 0xff;
    rgba.gMask = 0xff00;
    rgba.bMask = 0xff0000;
    rgba.aMask = 0xff000000;
    DdsSpec cube = rgba;
    cube.caps2 = 0xfe00;
    // +x red, -x green, +y blue, -y yellow, +z magenta, -z cyan
    write("faces.dds", ddsFile(cube, {255, 0, 0, 255, 0, 255, 0, 255, 0, 0, 255, 255, 255, 255, 0, 255, 255, 0, 255, 255, 0, 255, 255, 255}));
    DdsSpec volume = rgba;
    volume.caps2 = 0x200000;
    volume.depth = 2;
    write("slices.dds", ddsFile(volume, {255, 0, 0, 255, 0, 255, 0, 255}));

    const std::string effect = (m_dir / "dds.fx").string();
    std::ofstream(effect)
        << "texture Flat < string ResourceName = \"red_bc1.dds\"; >;\n"
           "sampler2D FlatSampler = sampler_state { Texture = <Flat>; MinFilter = Point; MagFilter = Point; MipFilter = None; };\n"
           "texture Faces < string ResourceName = \"faces.dds\"; string ResourceType = \"Cube\"; >;\n"
           "samplerCUBE FacesSampler = sampler_state { Texture = <Faces>; MinFilter = Point; MagFilter = Point; MipFilter = None; };\n"
           "texture Slices < string ResourceName = \"slices.dds\"; string ResourceType = \"3D\"; >;\n"
           "sampler3D SlicesSampler = sampler_state { Texture = <Slices>; MinFilter = Point; MagFilter = Point; MipFilter = None; };\n"
           "float4 VS(float3 p : POSITION, inout float2 uv : TEXCOORD0) : POSITION { return float4(p, 1); }\n"
           "float4 PS(float2 uv : TEXCOORD0) : COLOR {\n"
           "  if (uv.x < 0.25) return tex2D(FlatSampler, uv);\n"
           "  if (uv.x < 0.5) return texCUBE(FacesSampler, float3(1, 0, 0));\n"
           "  if (uv.x < 0.75) return texCUBE(FacesSampler, float3(0, 0, -1));\n"
           "  return tex3D(SlicesSampler, float3(0.5, 0.5, 0.75));\n"
           "}\n"
           "technique T { pass P < string Script = \"Draw=Buffer;\"; > { ZEnable = false; VertexShader = compile vs_3_0 VS(); "
           "PixelShader = compile ps_3_0 PS(); } }\n";
    ProcessResult r;
    const fxrt::Image out = render({effect, "--size", "16x4", "--root", m_dir.string()}, "dds.png", &r);
    const std::array<std::array<float, 3>, 4> expected = {{{1, 0, 0}, {1, 0, 0}, {0, 1, 1}, {0, 1, 0}}};
    for (int i = 0; i < 4; ++i) {
        const auto p = out.pixel(uint32_t(i * 4 + 2), 2);
        for (int k = 0; k < 3; ++k)
            EXPECT_NEAR(p[k], expected[size_t(i)][size_t(k)], 0.02f) << "quarter " << i << " channel " << k << "\n" << r.err;
    }

    const std::string wrongKind = (m_dir / "wrong_kind.fx").string();
    std::ofstream(wrongKind) << "texture T < string ResourceName = \"faces.dds\"; >;\n"
                                "sampler2D S = sampler_state { Texture = <T>; };\n"
                                "float4 VS(float3 p : POSITION) : POSITION { return float4(p, 1); }\n"
                                "float4 PS() : COLOR { return tex2D(S, float2(0.5, 0.5)); }\n"
                                "technique X { pass P < string Script = \"Draw=Buffer;\"; > { VertexShader = compile vs_3_0 VS(); "
                                "PixelShader = compile ps_3_0 PS(); } }\n";
    ProcessResult bad = runFxrt({"render", wrongKind, "--root", m_dir.string(), "-o", (m_dir / "wrong.png").string()});
    EXPECT_EQ(bad.exitCode, 1) << describe(bad);
    EXPECT_NE(bad.err.find("is a cube map; the effect samples it as a 2D texture"), std::string::npos) << bad.err;
}

}  // namespace
