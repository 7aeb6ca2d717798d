// Textures and render targets: a file texture from ResourceName, BorderColor really shows
// outside [0,1], a missing file gives a Diagnostic and the magenta/black error texture,
// pass 1 renders a target that pass 2 samples, a single cube face as a target, a pass
// reading a semantic the mesh lacks, and debug mode naming the pass on a GL error.
#include <stb/stb_image_write.h>

#include <filesystem>

#include "gl_test_support.h"

namespace fxrt::test {
namespace {

const char* kHlsl = R"(
float4 UvScale = {1, 1, 0, 0};
struct VSOut { float4 pos : POSITION; float2 uv : TEXCOORD0; };
VSOut VS(float4 pos : POSITION, float2 uv : TEXCOORD0) { VSOut o; o.pos = pos; o.uv = uv * UvScale.xy + UvScale.zw; return o; }
float4 PS(float2 uv : TEXCOORD0) : COLOR { return tex2D(Samp, uv); }
struct CVSOut { float4 pos : POSITION; float4 color : COLOR0; };
CVSOut CVS(float4 pos : POSITION, float4 color : COLOR0) { CVSOut o; o.pos = pos; o.color = color; return o; }
float4 CPS(float4 color : COLOR0) : COLOR { return color; }
)";

std::string writePng(const std::string& name, int w, int h, const std::vector<uint8_t>& rgba) {
    const std::string dir = FXRT_BINARY_DIR "/tests/gl/assets";
    std::filesystem::create_directories(dir);
    const std::string path = dir + "/" + name;
    EXPECT_NE(stbi_write_png(path.c_str(), w, h, 4, rgba.data(), w * 4), 0) << path;
    return path;
}

// Fullscreen quad (clockwise on screen), TEXCOORD0 v = 0 at the top.
gl::Mesh quad(gl::Device& device) { return gl::Mesh::create(device, GlTest::cornerQuadData()); }

TEST_F(GlTest, FileTextureAndBorderColor) {
    // 2x2 red texture; the quad samples uv in [-0.5, 1.5]: the middle half is red, the rest
    // the green border.
    const std::string file = writePng("red2x2.png", 2, 2, std::vector<uint8_t>{255, 0, 0, 255, 255, 0, 0, 255, 255, 0, 0, 255, 255, 0, 0, 255});
    EffectBuilder b(kHlsl, FXRT_BINARY_DIR "/tests/gl/assets/border.fx");
    b.parameter("UvScale", floatType(1, 4), "", {2, 2, -0.5, -0.5});
    const uint32_t tex = b.texture("Tex", TextureKind::Texture2D, "red2x2.png");
    SamplerDesc& s = b.sampler("Samp", tex);
    s.addressU = AddressMode::Border;
    s.addressV = AddressMode::Border;
    s.borderColor = std::array<float, 4>{0, 1, 0, 1};
    b.pass("T", "P");
    auto effect = build(b.desc());
    ASSERT_TRUE(effect);
    EXPECT_FALSE(effect->usesErrorTexture("Tex"));
    gl::HostTarget host = gl::HostTarget::create(device(), kSize, kSize);
    gl::FrameContext frame;
    frame.target = &host;
    gl::Mesh mesh = quad(device());
    gl::Pass& pass = effect->technique(0).pass(0);
    ASSERT_TRUE(pass.apply(frame));
    ASSERT_TRUE(pass.draw(mesh));
    const auto img = host.readRgba8();
    EXPECT_TRUE(near(pixel(img, kSize, kSize / 2, kSize / 2), 255, 0, 0)) << "inside [0,1]: " << str(pixel(img, kSize, 32, 32));
    for (auto [x, y] : {std::pair{2u, 2u}, {kSize - 3, 2u}, {2u, kSize - 3}, {kSize / 2, 3u}})
        EXPECT_TRUE(near(pixel(img, kSize, x, y), 0, 255, 0)) << "outside [0,1] at " << x << "," << y
                                                              << " should be the border colour, got " << str(pixel(img, kSize, x, y));
}

// Texture slots resolve once to handles (by the texture's name or its sampler's); a host
// rebinding every frame sets through the handle. Unknown names give an invalid handle.
TEST_F(GlTest, TextureHandlesResolveByTextureOrSamplerName) {
    EffectBuilder b(kHlsl, FXRT_BINARY_DIR "/tests/gl/assets/handles.fx");
    b.parameter("UvScale", floatType(1, 4), "", {1, 1, 0, 0});
    const uint32_t tex = b.texture("Tex", TextureKind::Texture2D);
    b.sampler("Samp", tex);
    b.pass("T", "P");
    auto effect = build(b.desc());
    ASSERT_TRUE(effect);
    const gl::TextureHandle byTexture = effect->texture("Tex"), bySampler = effect->texture("Samp");
    ASSERT_TRUE(byTexture);
    EXPECT_EQ(byTexture.index, tex);
    EXPECT_EQ(bySampler.index, tex) << "a sampler's name means its texture";
    EXPECT_EQ(effect->texture(uint32_t(tex)).index, tex);
    EXPECT_FALSE(effect->texture("NoSuchTexture"));
    EXPECT_FALSE(effect->texture(uint32_t(99)));
    EXPECT_FALSE(effect->setTexture(gl::TextureHandle{}, 0u));

    gl::Object mine = device().createTexture(GL_TEXTURE_2D);
    ASSERT_TRUE(effect->setTexture(bySampler, mine.name()));
    EXPECT_EQ(effect->textureObject("Tex"), mine.name());
    EXPECT_FALSE(effect->usesErrorTexture("Tex"));
    ASSERT_TRUE(effect->setTexture(byTexture, 0u));
    EXPECT_TRUE(effect->usesErrorTexture("Tex")) << "0 restores the effect's own (none: the error texture)";
}

TEST_F(GlTest, MissingTextureIsADiagnosticAndTheErrorTexture) {
    EffectBuilder b(kHlsl, FXRT_BINARY_DIR "/tests/gl/assets/missing.fx");
    b.parameter("UvScale", floatType(1, 4), "", {1, 1, 0, 0});
    const uint32_t tex = b.texture("Tex", TextureKind::Texture2D, "no_such_file.png");
    b.sampler("Samp", tex);
    b.pass("T", "P");
    Diagnostics diags;
    auto effect = build(b.desc(), {}, &diags);
    ASSERT_TRUE(effect);
    ASSERT_FALSE(diags.empty()) << "a missing texture file must be reported";
    EXPECT_NE(diags.items()[0].message.find("no_such_file.png"), std::string::npos) << formatGcc(diags);
    EXPECT_EQ(diags.items()[0].location.line, 100u) << "the diagnostic points at the texture declaration";
    EXPECT_TRUE(effect->usesErrorTexture("Tex"));
    gl::HostTarget host = gl::HostTarget::create(device(), kSize, kSize);
    gl::FrameContext frame;
    frame.target = &host;
    gl::Mesh mesh = quad(device());
    gl::Pass& pass = effect->technique(0).pass(0);
    ASSERT_TRUE(pass.apply(frame));
    ASSERT_TRUE(pass.draw(mesh));
    const auto img = host.readRgba8();
    // 8x8 checker of 4x4-texel squares over 64 px: 32 px squares, magenta top-left.
    EXPECT_TRUE(near(pixel(img, kSize, 8, 8), 255, 0, 255)) << str(pixel(img, kSize, 8, 8));
    EXPECT_TRUE(near(pixel(img, kSize, 40, 8), 0, 0, 0)) << str(pixel(img, kSize, 40, 8));
    EXPECT_TRUE(near(pixel(img, kSize, 8, 40), 0, 0, 0)) << str(pixel(img, kSize, 8, 40));
    EXPECT_TRUE(near(pixel(img, kSize, 40, 40), 255, 0, 255)) << str(pixel(img, kSize, 40, 40));
}

TEST_F(GlTest, TexturePathOutsideTheSandboxIsRefused) {
    EffectBuilder b(kHlsl, FXRT_BINARY_DIR "/tests/gl/assets/sandbox.fx");
    const uint32_t tex = b.texture("Tex", TextureKind::Texture2D, "../../../../../etc/passwd");
    b.sampler("Samp", tex);
    b.parameter("UvScale", floatType(1, 4), "", {1, 1, 0, 0});
    b.pass("T", "P");
    Diagnostics diags;
    auto effect = build(b.desc(), {}, &diags);
    ASSERT_TRUE(effect);
    ASSERT_TRUE(diags.hasErrors());
    EXPECT_NE(diags.items()[0].message.find("outside"), std::string::npos) << formatGcc(diags);
    EXPECT_TRUE(effect->usesErrorTexture("Tex"));
}

TEST_F(GlTest, RenderTargetWrittenByPassOneIsSampledByPassTwo) {
    EffectBuilder b(kHlsl);
    b.parameter("UvScale", floatType(1, 4), "", {1, 1, 0, 0});
    const uint32_t rt = b.renderTarget("Target", 32, 32);
    SamplerDesc& s = b.sampler("Samp", rt);
    s.addressU = AddressMode::Clamp;
    s.addressV = AddressMode::Clamp;
    PassDesc& p1 = b.pass("T", "Fill", "CVS", "CPS");
    p1.renderState.cullMode = CullMode::None;
    p1.targets = PassTargets{};
    p1.targets->colorTargets.push_back({rt, -1});
    p1.targets->clearColor = std::array<float, 4>{0, 0, 0, 1};
    b.pass("T", "Show");
    auto effect = build(b.desc());
    ASSERT_TRUE(effect);
    gl::HostTarget host = gl::HostTarget::create(device(), kSize, kSize);
    gl::FrameContext frame;
    frame.target = &host;
    gl::Mesh mesh = quad(device());
    gl::Technique& t = effect->technique(0);
    ASSERT_TRUE(t.findPass("Fill")->apply(frame));
    ASSERT_TRUE(t.findPass("Fill")->draw(mesh));
    ASSERT_TRUE(t.findPass("Show")->apply(frame));
    ASSERT_TRUE(t.findPass("Show")->draw(mesh));
    // The host sees the target's corner colours where they were drawn (sampling uses D3D
    // texture coordinates: v = 0 is the target's top row).
    const auto img = host.readRgba8();
    EXPECT_TRUE(near(pixel(img, kSize, 0, 0), 255, 0, 0, 24)) << str(pixel(img, kSize, 0, 0));
    EXPECT_TRUE(near(pixel(img, kSize, kSize - 1, 0), 0, 255, 0, 24)) << str(pixel(img, kSize, kSize - 1, 0));
    EXPECT_TRUE(near(pixel(img, kSize, 0, kSize - 1), 0, 0, 255, 24)) << str(pixel(img, kSize, 0, kSize - 1));
    EXPECT_TRUE(near(pixel(img, kSize, kSize - 1, kSize - 1), 255, 255, 0, 24)) << str(pixel(img, kSize, kSize - 1, kSize - 1));
}

TEST_F(GlTest, CubeFaceTargetReceivesOnlyItsFace) {
    EffectBuilder b(kHlsl);
    b.sampler("Samp", b.texture("Unused", TextureKind::Texture2D));
    const uint32_t cube = b.renderTarget("Env", 16, 16, PixelFormat::RGBA8, TextureKind::TextureCube);
    PassDesc& p = b.pass("T", "Face3", "CVS", "CPS");
    p.renderState.cullMode = CullMode::None;
    p.targets = PassTargets{};
    p.targets->colorTargets.push_back({cube, 3});
    p.targets->clearColor = std::array<float, 4>{0, 0, 0, 1};
    auto effect = build(b.desc());
    ASSERT_TRUE(effect);
    gl::FrameContext frame;
    gl::Mesh mesh = quad(device());
    ASSERT_TRUE(effect->technique(0).pass(0).apply(frame)) << formatGcc(effect->diagnostics());
    ASSERT_TRUE(effect->technique(0).pass(0).draw(mesh));
    uint32_t w = 0, h = 0;
    const auto face3 = effect->readRenderTarget("Env", 3, &w, &h);
    ASSERT_EQ(w, 16u);
    EXPECT_TRUE(near(pixel(face3, 16, 0, 0), 255, 0, 0, 24)) << str(pixel(face3, 16, 0, 0));
    const auto face2 = effect->readRenderTarget("Env", 2, &w, &h);
    EXPECT_TRUE(near(pixel(face2, 16, 8, 8), 0, 0, 0)) << "face 2 was written: " << str(pixel(face2, 16, 8, 8));
}

// D3D9 draws with an element missing from the declaration; fxrt stands in for the
// application's data (a colour reads D3D's default white), with a warning naming the input,
// the pass, what the mesh has and what the input reads.
TEST_F(GlTest, MissingVertexSemanticIsNamed) {
    EffectBuilder b(kHlsl);
    b.sampler("Samp", b.texture("Unused", TextureKind::Texture2D));
    b.pass("T", "P", "CVS", "CPS");
    auto effect = build(b.desc());
    ASSERT_TRUE(effect);
    MeshData positionsOnly;
    positionsOnly.streams.push_back({"POSITION0", 3, {0, 0, 0, 1, 0, 0, 0, 1, 0}});
    gl::Mesh mesh = gl::Mesh::create(device(), positionsOnly);
    gl::FrameContext frame;
    ASSERT_TRUE(effect->technique(0).pass(0).apply(frame));
    EXPECT_TRUE(effect->technique(0).pass(0).draw(mesh));
    const std::string text = formatGcc(effect->diagnostics());
    EXPECT_FALSE(effect->diagnostics().hasErrors()) << text;
    EXPECT_NE(text.find("warning: technique 'T' pass 'P' reads vertex input COLOR0 which the mesh does not have (it has "
                        "POSITION0); it reads (1, 1, 1, 1), D3D's default vertex colour there"),
              std::string::npos)
        << text;
}

TEST_F(GlTest, DebugModeNamesThePassOnGlErrors) {
    EffectBuilder b(kHlsl);
    b.sampler("Samp", b.texture("Unused", TextureKind::Texture2D));
    b.pass("T", "Broken", "CVS", "CPS");
    auto effect = build(b.desc());
    ASSERT_TRUE(effect);
    device().setDebug(true);
    // Foreign GL code leaves an error behind; the next apply reports it with the pass name.
    glf().Enable(GLenum(0x1234));
    gl::FrameContext frame;
    EXPECT_FALSE(effect->technique(0).pass(0).apply(frame));
    device().setDebug(false);
    const std::string text = formatGcc(effect->diagnostics());
    EXPECT_NE(text.find("pass 'Broken'"), std::string::npos) << text;
    EXPECT_NE(text.find("GL_INVALID_ENUM"), std::string::npos) << text;
}

}  // namespace
}  // namespace fxrt::test
