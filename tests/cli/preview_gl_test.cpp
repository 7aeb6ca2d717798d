// What a previewing host chooses where the application would have (label gl): `fxrt render`
// with default settings on content written for an application that picks a technique,
// draws its own full-screen quads and sets its own sizes and directions.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "fxrt/image/image_io.h"
#include "render_fixture.h"

namespace fs = std::filesystem;

namespace {

class PreviewHost : public RenderFixture {
protected:
    const char* outputFolder() const override { return "preview-host"; }
    // `fxrt render EFFECT ARGS...` at 16x16 into <effect's stem>.png.
    fxrt::Image render(const std::string& effect, std::vector<std::string> args, ProcessResult& r) {
        args.insert(args.begin(), {effect, "--size", "16x16"});
        return renderImage(std::move(args), fs::path(effect).stem().string() + ".png", &r);
    }
    // A 16x16 --input image of kSceneColour; its path.
    std::string writeSceneImage() const {
        fxrt::Image input(16, 16);
        for (uint32_t y = 0; y < 16; ++y)
            for (uint32_t x = 0; x < 16; ++x) input.setPixel(x, y, {kSceneColour[0], kSceneColour[1], kSceneColour[2], 1});
        fxrt::Diagnostics written;
        const std::string picture = (m_dir / "input.png").string();
        EXPECT_TRUE(fxrt::writePngFile(input, picture, written));
        return picture;
    }
    static constexpr std::array<float, 3> kSceneColour = {0.25f, 0.5f, 0.75f};
};

void expectColour(const fxrt::Image& image, uint32_t x, uint32_t y, std::array<float, 3> rgb, const std::string& what) {
    const auto p = image.pixel(x, y);
    for (int c = 0; c < 3; ++c) EXPECT_NEAR(p[c], rgb[c], 0.02f) << what << " at (" << x << ", " << y << ") channel " << c;
}

// A full-screen quad the host draws is drawn as post-processing hosts draw theirs: not culled
// (this Draw=Buffer pass's vertex shader flips y, which turns the quad's winding round) and
// writing no depth (the sky pass after it sits on the far plane, z = w, and drew nothing behind
// a quad that had written depth 0).
TEST_F(PreviewHost, HostQuadsAreNotCulledAndWriteNoDepth) {
    const std::string passes =
        "float4x4 WVP : WORLDVIEWPROJECTION;\n"
        "float4 QuadVS(float4 p : POSITION) : POSITION { return float4(p.x, -p.y, 0, 1); }\n"
        "float4 QuadPS() : COLOR { return float4(1, 0, 0, 1); }\n"
        "float4 SkyVS(float4 p : POSITION) : POSITION { return mul(p, WVP).xyww; }\n"
        "float4 SkyPS() : COLOR { return float4(0, 1, 0, 1); }\n";
    const std::string effect = writeEffect("sky_after_quad.fx", passes +
        "technique T {\n"
        "  pass Quad < string Script = \"Draw=Buffer;\"; > { VertexShader = compile vs_2_0 QuadVS();\n"
        "    PixelShader = compile ps_2_0 QuadPS(); }\n"
        "  pass Sky { VertexShader = compile vs_2_0 SkyVS(); PixelShader = compile ps_2_0 SkyPS(); }\n"
        "}\n");
    ProcessResult r;
    const fxrt::Image out = render(effect, {}, r);
    expectColour(out, 0, 0, {1, 0, 0}, "the flipped quad, not culled");
    expectColour(out, 8, 8, {0, 1, 0}, "the far-plane sphere over the quad");

    // A pass that asks for culling or depth keeps what it asks for.
    const std::string asked = writeEffect("quad_with_states.fx", passes +
        "technique T {\n"
        "  pass Quad < string Script = \"Draw=Buffer;\"; > { CullMode = CCW; ZWriteEnable = true;\n"
        "    VertexShader = compile vs_2_0 QuadVS(); PixelShader = compile ps_2_0 QuadPS(); }\n"
        "  pass Sky { VertexShader = compile vs_2_0 SkyVS(); PixelShader = compile ps_2_0 SkyPS(); }\n"
        "}\n");
    const fxrt::Image culled = render(asked, {}, r);
    expectColour(culled, 0, 0, {0, 0, 0}, "CullMode = CCW culls the flipped quad");
    expectColour(culled, 8, 8, {0, 1, 0}, "nothing drawn there before the sky");
}

// Without -t, a previewing host passes over the techniques that cannot make a picture of their
// own on its mesh, for the first that can, and says so: one whose positions come from a vertex
// input the mesh lacks (a morph target's index into a data texture: every vertex at one point),
// one whose geometry shader picks cube-map layers (an off-screen capture).
TEST_F(PreviewHost, TheDefaultTechniqueHasTheMeshDataAndDrawsOnScreen) {
    const std::string effect = writeEffect("choose.fx",
        "float4x4 WVP : WORLDVIEWPROJECTION;\n"
        "struct GsOut { float4 pos : SV_Position; uint layer : SV_RenderTargetArrayIndex; };\n"
        "float4 RefVS(float4 p : POSITION, float4 reference : REFERENCE) : SV_Position { return mul(reference, WVP); }\n"
        "float4 VS(float4 p : POSITION) : SV_Position { return mul(p, WVP); }\n"
        "[maxvertexcount(3)] void CubeGS(triangle float4 p[3] : SV_Position, inout TriangleStream<GsOut> s) {\n"
        "  for (int i = 0; i < 3; ++i) { GsOut o; o.pos = p[i]; o.layer = 2; s.Append(o); } }\n"
        "float4 RedPS() : SV_Target { return float4(1, 0, 0, 1); }\n"
        "float4 BluePS() : SV_Target { return float4(0, 0, 1, 1); }\n"
        "float4 GreenPS() : SV_Target { return float4(0, 1, 0, 1); }\n"
        "technique10 Referenced { pass P { SetVertexShader(CompileShader(vs_4_0, RefVS())); SetGeometryShader(NULL);\n"
        "  SetPixelShader(CompileShader(ps_4_0, RedPS())); } }\n"
        "technique10 CubeCapture { pass P { SetVertexShader(CompileShader(vs_4_0, VS()));\n"
        "  SetGeometryShader(CompileShader(gs_4_0, CubeGS())); SetPixelShader(CompileShader(ps_4_0, BluePS())); } }\n"
        "technique10 Scene { pass P { SetVertexShader(CompileShader(vs_4_0, VS())); SetGeometryShader(NULL);\n"
        "  SetPixelShader(CompileShader(ps_4_0, GreenPS())); } }\n");
    ProcessResult r;
    const fxrt::Image out = render(effect, {}, r);
    EXPECT_NE(r.out.find("technique: Scene"), std::string::npos) << describe(r);
    expectColour(out, 8, 8, {0, 1, 0}, "technique Scene");
    EXPECT_NE(r.err.find("drawing technique 'Scene' (-t NAME draws another): 'Referenced' reads REFERENCE0, which the mesh "
                         "lacks; 'CubeCapture' renders into the layers of a cube map or texture array"),
              std::string::npos)
        << r.err;
    // Named, each still draws.
    const fxrt::Image cube = render(effect, {"-t", "CubeCapture"}, r);
    expectColour(cube, 8, 8, {0, 0, 1}, "technique CubeCapture, asked for");
}

// A texel size nothing sets (SMAA's `float2 PixelSize`) is one pixel of the target in texture
// coordinates, as the application sets it; its preview of 1 offset every tap by a whole texture.
TEST_F(PreviewHost, PixelSizeIsOneOverTheTargetSize) {
    const std::string effect = writeEffect("pixel_size.fx",
        "float2 PixelSize;\n"
        "float2 halfPixel;\n"
        "float4 VS(float4 p : POSITION, inout float2 uv : TEXCOORD0) : POSITION { return p; }\n"
        "float4 PS() : COLOR { return float4(PixelSize.x * 8, PixelSize.y * 4, halfPixel.x * 8, 1); }\n"
        "technique T { pass P { VertexShader = compile vs_2_0 VS(); PixelShader = compile ps_2_0 PS(); } }\n");
    ProcessResult r;
    const fxrt::Image out = render(effect, {}, r);
    expectColour(out, 3, 3, {0.5f, 0.25f, 0.25f}, "PixelSize = (1/16, 1/16) times (8, 4); halfPixel.x = 0.5/16 times 8");
}

// A light direction nothing sets previews as the unit vector from (1,1,1), where unset positions
// preview, to the origin: a spot light aimed at the mesh lights its front.
TEST_F(PreviewHost, AnUnsetSpotDirectionAimsAtTheMesh) {
    const std::string effect = writeEffect("spot.fx",
        "float4x4 WVP : WORLDVIEWPROJECTION;\n"
        "float3 SpotPosition;\n"
        "float3 SpotDirection;\n"
        "struct V { float4 pos : POSITION; float3 world : TEXCOORD0; };\n"
        "V VS(float4 p : POSITION) { V v; v.pos = mul(p, WVP); v.world = p.xyz; return v; }\n"
        "float4 PS(float3 world : TEXCOORD0) : COLOR {\n"
        "  float cosAngle = dot(normalize(world - SpotPosition), SpotDirection);\n"
        "  return float4(saturate(cosAngle), 0, 0, 1); }\n"
        "technique T { pass P { VertexShader = compile vs_2_0 VS(); PixelShader = compile ps_2_0 PS(); } }\n");
    ProcessResult r;
    const fxrt::Image out = render(effect, {}, r);
    EXPECT_GT(out.pixel(8, 8)[0], 0.5f) << "the sphere's front, inside the cone\n" << describe(r);
}

// A post-process vertex shader written for a fixed pixel space (XNA's SpaceWar draws its
// backdrop quad at 0..1280 x 0..720, y up) gets the full-screen quad in that space: the host
// measures the shader's map and draws the quad through its inverse, with a note.
TEST_F(PreviewHost, AFixedPixelSpaceVertexShaderGetsItsQuadInThosePixels) {
    const std::string effect = writeEffect("pixel_space.fx",
        "struct V { float4 pos : POSITION; float2 tex : TEXCOORD0; };\n"
        "V VS(float4 p : POSITION) { V v; v.tex = p.xy / float2(1280, 720);\n"
        "  v.pos = float4((p.x - 640) / 640, (p.y - 360) / 360, 0, 1); return v; }\n"
        "float4 PS(float2 tex : TEXCOORD0) : COLOR { return float4(tex, 0, 1); }\n"
        "technique T { pass P { VertexShader = compile vs_2_0 VS(); PixelShader = compile ps_2_0 PS(); } }\n");
    ProcessResult r;
    const fxrt::Image out = render(effect, {}, r);
    // Pixel centres: x = (i + 0.5) / 16 of the width; y up from the bottom row.
    expectColour(out, 0, 15, {0.5f / 16, 0.5f / 16, 0}, "bottom left, pixel (0, 0) of the shader's space");
    expectColour(out, 15, 0, {15.5f / 16, 15.5f / 16, 0}, "top right, pixel (1280, 720)");
    EXPECT_NE(r.err.find("its vertex shader takes positions in a space of its own (the screen is x 0..1280, y 0..720)"),
              std::string::npos)
        << r.err;
}

// A D3D9 pass with only a pixel shader is drawn the fixed-function way, with the host's
// pretransformed quad: its UV comes in every one of D3D9's eight texture coordinate sets,
// as the application's quad would carry the ones its pixel shader reads (the DXSDK's
// DepthOfField reads jittered UVs in TEXCOORD1..5). Before, reading TEXCOORD1 failed the pass.
TEST_F(PreviewHost, APixelShaderAloneReadsTheQuadsUvInEveryTexcoordSet) {
    const std::string effect = writeEffect("texcoord_sets.fx",
        "float4 PS(float2 uv : TEXCOORD0, float2 more[3] : TEXCOORD1, float2 last : TEXCOORD7) : COLOR0 {\n"
        "  float same = all(more[0] == uv) && all(more[2] == uv) && all(last == uv) ? 1 : 0;\n"
        "  return float4(more[1], same, 1);\n"
        "}\n"
        "technique Blur { pass P0 { PixelShader = compile ps_2_0 PS(); } }\n");
    ProcessResult r;
    const fxrt::Image out = render(effect, {}, r);
    // The quad's UV is 0..1 from the top left: texel (x, y) is at ((x + 0.5) / 16, (y + 0.5) / 16).
    for (uint32_t xy : {1u, 8u, 14u})
        expectColour(out, xy, 15 - xy, {(xy + 0.5f) / 16, (15 - xy + 0.5f) / 16, 1}, "TEXCOORD2 is the UV, as are 1, 3 and 7");
}

// A pass that transforms nothing and reads nothing that varies over a quad (no texture
// coordinate, no texture, no use of its pixel position) draws the application's own clip-space
// geometry, the D3D10 tutorials' first triangle: a full-screen quad would be one flat colour.
// The host draws its mesh through it instead (the unit sphere, as clip space: a disc). A pixel
// shader that uses its position (directly or through a struct) is full-screen work: the quad.
TEST_F(PreviewHost, APassThroughOfNothingThatVariesDrawsTheMeshAsClipSpace) {
    const std::string vs = "float4 VS(float4 Pos : POSITION) : SV_POSITION { return Pos; }\n";
    const std::string technique =
        "technique10 Render { pass P0 { SetVertexShader(CompileShader(vs_4_0, VS())); SetGeometryShader(NULL);\n"
        "  SetPixelShader(CompileShader(ps_4_0, PS())); } }\n";
    ProcessResult r;
    const fxrt::Image triangle = render(writeEffect("first_triangle.fx", vs +
        "float4 PS(float4 Pos : SV_POSITION) : SV_Target { return float4(1, 1, 0, 1); }\n" + technique), {}, r);
    expectColour(triangle, 8, 8, {1, 1, 0}, "the mesh through the pass");
    expectColour(triangle, 0, 0, {0, 0, 0}, "outside the unit disc: the clear colour");

    const fxrt::Image byPosition = render(writeEffect("by_position.fx", vs +
        "float4 PS(float4 Pos : SV_POSITION) : SV_Target { return float4(1, Pos.y > 8 ? 1 : 0, 0, 1); }\n" + technique), {}, r);
    expectColour(byPosition, 0, 0, {1, 0, 0}, "a full-screen quad");
    expectColour(byPosition, 15, 15, {1, 1, 0}, "a full-screen quad");

    const fxrt::Image byMember = render(writeEffect("by_member.fx",
        "struct PSIn { float4 Pos : SV_POSITION; float4 Colour : COLOR0; };\n"
        "PSIn VS(float4 Pos : POSITION) { PSIn o; o.Pos = Pos; o.Colour = float4(0, 0, 1, 1); return o; }\n"
        "float4 PS(PSIn input) : SV_Target { return input.Colour + float4(input.Pos.x > 8 ? 1 : 0, 0, 0, 0); }\n" +
        technique), {}, r);
    expectColour(byMember, 0, 0, {0, 0, 1}, "a full-screen quad");
    expectColour(byMember, 15, 0, {1, 0, 1}, "a full-screen quad");
}

// A texture with no file named for the frame drawn before is the scene (--input, else the test
// card) as well as those the README lists: the DXSDK DepthOfField's RenderTargetTexture, and a
// trailing slot index (Engine-Nine's SourceTexture0). A name that says nothing (g_txSource, a
// GPGPU effect's data) stays the missing-texture texture.
TEST_F(PreviewHost, ATextureNamedForTheFrameBeforeIsTheScene) {
    const std::string picture = writeSceneImage();
    auto effectReading = [](const std::string& texture) {
        return "texture " + texture + ";\n"
               "sampler S = sampler_state { Texture = <" + texture + ">; MinFilter = POINT; MagFilter = POINT; };\n"
               "float4 PS(float2 uv : TEXCOORD0) : COLOR0 { return tex2D(S, uv); }\n"
               "technique Blur { pass P0 { PixelShader = compile ps_2_0 PS(); } }\n";
    };
    ProcessResult r;
    for (const char* name : {"RenderTargetTexture", "SourceTexture0", "g_txRenderTarget"}) {
        const fxrt::Image out = render(writeEffect(std::string(name) + ".fx", effectReading(name)), {"--input", picture}, r);
        expectColour(out, 3, 12, kSceneColour, std::string("the --input image in ") + name);
    }
    const fxrt::Image data = render(writeEffect("data.fx", effectReading("g_txSource")), {"--input", picture}, r);
    const auto p = data.pixel(3, 12);
    EXPECT_FALSE(std::abs(p[0] - 0.25f) < 0.02f && std::abs(p[2] - 0.75f) < 0.02f) << "g_txSource is not the scene";
    EXPECT_NE(r.err.find("--input"), std::string::npos) << "the unused --input is a warning\n" << r.err;
}

// A geometry shader that takes `triangleadj` input (the DXSDK's silhouette fins and shadow
// volumes) gets the mesh's triangles with their neighbours (GL_TRIANGLES_ADJACENCY); drawn as
// plain triangles GL refused the draw and nothing showed. Here a triangle is green where the
// vertex across its first edge is a neighbour's (not its own third vertex), as it is inside
// the sphere, red where it had to fall back.
TEST_F(PreviewHost, ATriangleAdjacencyGeometryShaderGetsTheMeshsNeighbours) {
    const std::string effect = writeEffect("adjacency.fx",
        "matrix WorldViewProj : WORLDVIEWPROJECTION;\n"
        "struct V { float4 Pos : POS; };\n"
        "struct P { float4 Pos : SV_Position; float4 Colour : COLOR0; };\n"
        "V VS(float3 Pos : POSITION) { V o; o.Pos = float4(Pos, 1); return o; }\n"
        "[maxvertexcount(3)]\n"
        "void GS(triangleadj V input[6], inout TriangleStream<P> stream) {\n"
        "  P o; o.Colour = all(input[1].Pos == input[4].Pos) ? float4(1, 0, 0, 1) : float4(0, 1, 0, 1);\n"
        "  for (uint i = 0; i < 6; i += 2) { o.Pos = mul(input[i].Pos, WorldViewProj); stream.Append(o); }\n"
        "  stream.RestartStrip();\n"
        "}\n"
        "float4 PS(P input) : SV_Target { return input.Colour; }\n"
        "technique10 Fins { pass P0 { SetVertexShader(CompileShader(vs_4_0, VS()));\n"
        "  SetGeometryShader(CompileShader(gs_4_0, GS())); SetPixelShader(CompileShader(ps_4_0, PS())); } }\n");
    ProcessResult r;
    const fxrt::Image out = render(effect, {}, r);
    expectColour(out, 8, 8, {0, 1, 0}, "the sphere, each triangle with its neighbours");
    expectColour(out, 0, 0, {0, 0, 0}, "the clear colour around it");
}

// XNA/MonoGame SpriteBatch post-process effects sample a sampler with no texture at all
// (`sampler TextureSampler : register(s0);`): SpriteBatch binds the sprite there, which for a
// post-processor is the frame drawn before. A full-screen-quad pass's such sampler reads the
// scene image (--input, else the test card); a mesh pass's stays the missing-texture texture.
TEST_F(PreviewHost, ASpriteBatchSamplerWithoutATextureReadsTheScene) {
    const std::string picture = writeSceneImage();
    ProcessResult r;
    const fxrt::Image quad = render(writeEffect("sprite_sampler.fx",
        "sampler TextureSampler : register(s0);\n"
        "float4 PS(float2 uv : TEXCOORD0) : COLOR0 { return tex2D(TextureSampler, uv); }\n"
        "technique Grey { pass P0 { PixelShader = compile ps_2_0 PS(); } }\n"), {"--input", picture}, r);
    expectColour(quad, 5, 9, kSceneColour, "the --input image through SpriteBatch's sampler");
    const fxrt::Image mesh = render(writeEffect("mesh_sampler.fx",
        "sampler TextureSampler : register(s0);\n"
        "float4x4 WorldViewProj : WORLDVIEWPROJECTION;\n"
        "float4 VS(float4 p : POSITION, inout float2 uv : TEXCOORD0) : POSITION { return mul(p, WorldViewProj); }\n"
        "float4 PS(float2 uv : TEXCOORD0) : COLOR0 { return tex2D(TextureSampler, uv); }\n"
        "technique Lit { pass P0 { VertexShader = compile vs_2_0 VS(); PixelShader = compile ps_2_0 PS(); } }\n"),
        {"--input", picture}, r);
    const auto p = mesh.pixel(8, 8);
    EXPECT_FALSE(std::abs(p[0] - 0.25f) < 0.02f && std::abs(p[2] - 0.75f) < 0.02f) << "a mesh pass's sampler is not the scene";
}

}  // namespace
