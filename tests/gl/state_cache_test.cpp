// The state cache: apply pass A then pass B and read GL back (B's state, nothing of A),
// a repeated apply issues no GL state call, invalidate() forces every state again, and a
// deleted object's name reused by GL is bound again (not skipped as "already bound").
#include "gl_test_support.h"

namespace fxrt::test {
namespace {

const char* kHlsl = R"(
float4x4 WVP : WORLDVIEWPROJECTION;
float4 Tint = {1, 1, 1, 1};
struct VSOut { float4 pos : POSITION; float2 uv : TEXCOORD0; };
VSOut VS(float4 pos : POSITION, float2 uv : TEXCOORD0) { VSOut o; o.pos = mul(pos, WVP); o.uv = uv; return o; }
float4 PSA(float2 uv : TEXCOORD0) : COLOR { return tex2D(SamplerA, uv) * Tint; }
float4 PSB(float2 uv : TEXCOORD0) : COLOR { return Tint; }
)";

EffectDesc twoPassEffect() {
    EffectBuilder b(kHlsl);
    b.parameter("WVP", floatType(4, 4), "WORLDVIEWPROJECTION");
    b.parameter("Tint", floatType(1, 4), "", {1, 1, 1, 1});
    const uint32_t rt = b.renderTarget("TargetA", 16, 16);
    const uint32_t depth = b.renderTarget("DepthA", 16, 16, PixelFormat::Depth24Stencil8);
    const uint32_t tex = b.texture("TexA", TextureKind::Texture2D);
    SamplerDesc& s = b.sampler("SamplerA", tex);
    s.addressU = AddressMode::Border;
    s.minFilter = Filter::Linear;
    PassDesc& a = b.pass("A", "P", "VS", "PSA");
    a.renderState.cullMode = CullMode::CW;
    a.renderState.zFunc = CompareFunc::Greater;
    a.renderState.zWriteEnable = false;
    a.renderState.alphaBlendEnable = true;
    a.renderState.srcBlend = Blend::SrcAlpha;
    a.renderState.destBlend = Blend::One;
    a.renderState.colorWriteMask = 0x3;
    a.renderState.stencilEnable = true;
    a.renderState.stencilFront.func = CompareFunc::Equal;
    a.renderState.fillMode = FillMode::Wireframe;
    a.renderState.scissorTestEnable = true;
    a.targets = PassTargets{};
    a.targets->colorTargets.push_back({rt, -1});
    a.targets->depthTarget = TargetBinding{depth, -1};
    a.targets->clearColor = std::array<float, 4>{0, 0, 0, 0};
    a.targets->clearDepth = 1.0f;
    b.pass("B", "P", "VS", "PSB");
    return b.desc();
}

TEST_F(GlTest, ApplyBAfterASetsBsWholeState) {
    auto effect = build(twoPassEffect());
    ASSERT_TRUE(effect);
    gl::HostTarget host = gl::HostTarget::create(device(), kSize, kSize);
    gl::FrameContext frame;
    frame.target = &host;
    gl::Pass& a = effect->technique(0).pass(0);
    gl::Pass& b = effect->technique(1).pass(0);
    ASSERT_TRUE(a.apply(frame)) << formatGcc(effect->diagnostics());
    ASSERT_TRUE(b.apply(frame)) << formatGcc(effect->diagnostics());

    const gl::Functions& gl = glf();
    auto integer = [&](GLenum e) { GLint v = 0; gl.GetIntegerv(e, &v); return v; };
    auto enabled = [&](GLenum e) { return gl.IsEnabled(e) == GL_TRUE; };
    const gl::PipelineState& expected = b.pipelineState();
    EXPECT_EQ(expected, gl::resolvePipelineState(RenderState{})) << "pass B sets no state: all D3D defaults";
    EXPECT_EQ(GLuint(integer(GL_CURRENT_PROGRAM)), b.program());
    EXPECT_EQ(GLuint(integer(GL_DRAW_FRAMEBUFFER_BINDING)), host.framebuffer()) << "A's render target leaked";
    GLint viewport[4];
    gl.GetIntegerv(GL_VIEWPORT, viewport);
    EXPECT_EQ(viewport[2], GLint(kSize)) << "A's 16x16 viewport leaked";
    EXPECT_EQ(viewport[3], GLint(kSize));
    EXPECT_EQ(enabled(GL_CULL_FACE), expected.cullEnable);
    EXPECT_EQ(integer(GL_CULL_FACE_MODE), GLint(expected.cullFace));
    EXPECT_EQ(integer(GL_DEPTH_FUNC), GLint(expected.depthFunc));
    GLboolean depthMask = GL_FALSE;
    gl.GetBooleanv(GL_DEPTH_WRITEMASK, &depthMask);
    EXPECT_EQ(depthMask, GL_TRUE);
    EXPECT_FALSE(enabled(GL_BLEND));
    EXPECT_FALSE(enabled(GL_STENCIL_TEST));
    EXPECT_FALSE(enabled(GL_SCISSOR_TEST));
    GLint modes[2];
    gl.GetIntegerv(GL_POLYGON_MODE, modes);
    EXPECT_EQ(modes[0], GL_FILL);
    GLboolean mask[4];
    gl.GetBooleanv(GL_COLOR_WRITEMASK, mask);
    EXPECT_TRUE(mask[0] && mask[1] && mask[2] && mask[3]) << "A's ColorWriteEnable leaked";
    // The uniform block of B is bound where the program reads it.
    EXPECT_NE(gl.GetUniformBlockIndex(b.program(), effect->compiled().blocks.at(0).glslName.c_str()), GL_INVALID_INDEX);
    GLint ubo = 0;
    gl.GetIntegeri_v(GL_UNIFORM_BUFFER_BINDING, effect->compiled().blocks.at(0).binding, &ubo);
    EXPECT_NE(ubo, 0);
}

TEST_F(GlTest, RepeatedApplyIssuesNoStateCallsAndInvalidateForcesThem) {
    auto effect = build(twoPassEffect());
    ASSERT_TRUE(effect);
    gl::HostTarget host = gl::HostTarget::create(device(), kSize, kSize);
    gl::FrameContext frame;
    frame.target = &host;
    gl::Pass& b = effect->technique(1).pass(0);
    gl::Mesh quad = gl::Mesh::create(device(), cornerQuad());
    ASSERT_TRUE(b.apply(frame));
    ASSERT_TRUE(b.draw(quad));
    gl::StateCache& cache = device().state();
    const uint64_t issued = cache.callsIssued(), skipped = cache.callsSkipped();
    ASSERT_TRUE(b.apply(frame));
    ASSERT_TRUE(b.draw(quad));
    EXPECT_EQ(cache.callsIssued(), issued) << "a repeated apply + draw must not issue GL state calls";
    EXPECT_GT(cache.callsSkipped(), skipped);
    cache.invalidate();
    ASSERT_TRUE(b.apply(frame));
    EXPECT_GT(cache.callsIssued(), issued + 10) << "after invalidate() every state must be set again";
}

TEST_F(GlTest, ReusedGlNamesAreBoundAgain) {
    gl::HostTarget host = gl::HostTarget::create(device(), kSize, kSize);
    gl::FrameContext frame;
    frame.target = &host;
    gl::Mesh quad = gl::Mesh::create(device(), cornerQuad());
    const uint64_t live = device().liveObjects();
    GLuint firstProgram = 0;
    {
        auto effect = build(twoPassEffect());
        ASSERT_TRUE(effect);
        ASSERT_TRUE(effect->technique(1).pass(0).apply(frame));
        firstProgram = effect->technique(1).pass(0).program();
    }
    EXPECT_EQ(device().liveObjects(), live) << "destroying an effect must delete every GL object it created";
    EffectDesc desc = twoPassEffect();
    auto effect = build(desc);
    ASSERT_TRUE(effect);
    gl::Pass& b = effect->technique(1).pass(0);
    ASSERT_TRUE(effect->set(effect->parameter("Tint"), glm::vec4(0, 1, 0, 1)));
    ASSERT_TRUE(b.apply(frame));
    const gl::Functions& gl = glf();
    GLint current = 0;
    gl.GetIntegerv(GL_CURRENT_PROGRAM, &current);
    EXPECT_EQ(GLuint(current), b.program()) << "program name " << firstProgram << " was reused or not";
    ASSERT_TRUE(b.draw(quad));
    EXPECT_TRUE(near(pixel(host.readRgba8(), kSize, 10, 10), 0, 255, 0)) << "the new effect's uniform buffer was not bound";
}

}  // namespace
}  // namespace fxrt::test
