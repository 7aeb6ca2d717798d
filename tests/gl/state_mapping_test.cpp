// The render and sampler states really reach GL: applied, then read back with glGet* and
// compared with GL enums written here (the tables are state_mapping_unit_test.cpp's).
#include "fxrt/gl/pipeline_state.h"

#include "gl_test_support.h"

namespace fxrt::test {
namespace {

using namespace fxrt::gl;

// Every sampler state reaches the GL sampler object: three different wrap modes (S, T, R),
// an asymmetric border colour (R != B: a swapped channel order fails), filters with a mip
// filter, LOD bias, anisotropy and MaxMipLevel, read back with glGetSamplerParameter* and
// compared with GL enums written here; then the border colour is seen in pixels too.
TEST_F(GlTest, SamplerStateReachesGl) {
    const char* hlsl = R"(
float4 UvScale = {2, 1, -0.5, 0};
struct VSOut { float4 pos : POSITION; float2 uv : TEXCOORD0; };
VSOut VS(float4 pos : POSITION, float2 uv : TEXCOORD0) { VSOut o; o.pos = pos; o.uv = uv * UvScale.xy + UvScale.zw; return o; }
float4 PS(float2 uv : TEXCOORD0) : COLOR { return tex2D(Samp, uv); }
)";
    EffectBuilder b(hlsl);
    b.parameter("UvScale", floatType(1, 4), "", {2, 1, -0.5, 0});
    const uint32_t rt = b.renderTarget("Tex", 4, 4);
    SamplerDesc& s = b.sampler("Samp", rt);
    s.addressU = AddressMode::Border;
    s.addressV = AddressMode::Mirror;
    s.addressW = AddressMode::Clamp;
    s.borderColor = std::array<float, 4>{1.0f, 0.0f, 0.5f, 1.0f};
    s.minFilter = Filter::Anisotropic;
    s.magFilter = Filter::Point;
    s.mipFilter = Filter::Point;
    s.maxAnisotropy = 4;
    s.mipLodBias = -0.5f;
    s.maxMipLevel = 1;
    b.pass("T", "P").renderState.cullMode = CullMode::None;
    auto effect = build(b.desc());
    ASSERT_TRUE(effect);
    gl::HostTarget host = gl::HostTarget::create(device(), kSize, kSize);
    gl::FrameContext frame;
    frame.target = &host;
    gl::Mesh mesh = gl::Mesh::create(device(), cornerQuadData());
    gl::Pass& pass = effect->technique(0).pass(0);
    ASSERT_TRUE(pass.apply(frame));
    ASSERT_TRUE(pass.draw(mesh));
    const auto img = host.readRgba8();

    // The sampler object the pass bound: the one unit with a sampler.
    const Functions& gl = glf();
    GLuint sampler = 0;
    int bound = 0;
    for (GLenum unit = 0; unit < 16; ++unit) {
        gl.ActiveTexture(GL_TEXTURE0 + unit);
        GLint name = 0;
        gl.GetIntegerv(GL_SAMPLER_BINDING, &name);
        if (name != 0) { sampler = GLuint(name); ++bound; }
    }
    gl.ActiveTexture(GL_TEXTURE0);
    device().state().invalidate();
    ASSERT_EQ(bound, 1) << "the pass samples one sampler";
    auto integer = [&](GLenum e) { GLint v = 0; gl.GetSamplerParameteriv(sampler, e, &v); return v; };
    auto real = [&](GLenum e) { GLfloat v = -99; gl.GetSamplerParameterfv(sampler, e, &v); return v; };
    EXPECT_EQ(integer(GL_TEXTURE_WRAP_S), GL_CLAMP_TO_BORDER) << "AddressU = Border";
    EXPECT_EQ(integer(GL_TEXTURE_WRAP_T), GL_MIRRORED_REPEAT) << "AddressV = Mirror";
    EXPECT_EQ(integer(GL_TEXTURE_WRAP_R), GL_CLAMP_TO_EDGE) << "AddressW = Clamp";
    GLfloat border[4] = {-1, -1, -1, -1};
    gl.GetSamplerParameterfv(sampler, GL_TEXTURE_BORDER_COLOR, border);
    EXPECT_FLOAT_EQ(border[0], 1.0f) << "BorderColor red";
    EXPECT_FLOAT_EQ(border[1], 0.0f) << "BorderColor green";
    EXPECT_FLOAT_EQ(border[2], 0.5f) << "BorderColor blue";
    EXPECT_FLOAT_EQ(border[3], 1.0f) << "BorderColor alpha";
    EXPECT_EQ(integer(GL_TEXTURE_MIN_FILTER), GL_LINEAR_MIPMAP_NEAREST) << "MinFilter Anisotropic, MipFilter Point";
    EXPECT_EQ(integer(GL_TEXTURE_MAG_FILTER), GL_NEAREST) << "MagFilter Point";
    EXPECT_FLOAT_EQ(real(0x84FE /* GL_TEXTURE_MAX_ANISOTROPY */), 4.0f) << "MaxAnisotropy";
    EXPECT_FLOAT_EQ(real(GL_TEXTURE_LOD_BIAS), -0.5f) << "MipLODBias";
    EXPECT_FLOAT_EQ(real(GL_TEXTURE_MIN_LOD), 1.0f) << "MaxMipLevel 1: level 1 is the most detailed used";
    EXPECT_EQ(integer(GL_TEXTURE_COMPARE_MODE), GL_NONE);

    // u in [-0.5, 1.5]: the outer quarters sample the border, (255, 0, 128) and not (128, 0, 255).
    for (uint32_t x : {2u, kSize - 3})
        EXPECT_TRUE(near(pixel(img, kSize, x, kSize / 2), 255, 0, 128, 2))
            << "x " << x << " should be the border colour (255,0,128), got " << str(pixel(img, kSize, x, kSize / 2));
}

// Every pipeline field reaches GL: apply a state with every field non-default, glGet it all.
TEST_F(GlTest, PipelineStateReachesGl) {
    RenderState s;
    s.cullMode = CullMode::CW;
    s.fillMode = FillMode::Wireframe;
    s.zEnable = true;
    s.zWriteEnable = false;
    s.zFunc = CompareFunc::Greater;
    s.depthBias = 0.001f;
    s.slopeScaleDepthBias = 2.0f;
    s.depthClipEnable = false;
    s.scissorTestEnable = true;
    s.alphaBlendEnable = true;
    s.separateAlphaBlendEnable = true;
    s.srcBlend = Blend::SrcAlpha;
    s.destBlend = Blend::InvSrcAlpha;
    s.srcBlendAlpha = Blend::DestColor;
    s.destBlendAlpha = Blend::InvBlendFactor;
    s.blendOp = BlendOp::RevSubtract;
    s.blendOpAlpha = BlendOp::Max;
    s.blendFactor = std::array<float, 4>{0.25f, 0.5f, 0.75f, 1.0f};
    s.colorWriteMask = 0x5;  // red + blue
    s.stencilEnable = true;
    s.twoSidedStencilMode = true;
    s.stencilRef = 3;
    s.stencilMask = 0x0F;
    s.stencilWriteMask = 0xF0;
    s.stencilFront = {CompareFunc::Equal, StencilOp::Replace, StencilOp::IncrSat, StencilOp::Invert};
    s.stencilBack = {CompareFunc::NotEqual, StencilOp::Zero, StencilOp::Decr, StencilOp::Incr};
    const PipelineState p = resolvePipelineState(s);
    device().state().setPipeline(p);
    const Functions& gl = glf();
    auto integer = [&](GLenum e) { GLint v = 0; gl.GetIntegerv(e, &v); return v; };
    auto enabled = [&](GLenum e) { return gl.IsEnabled(e) == GL_TRUE; };
    EXPECT_TRUE(enabled(GL_CULL_FACE));
    EXPECT_EQ(integer(GL_CULL_FACE_MODE), GL_FRONT);
    // GL_CW, written here rather than asked of the product: under glClipControl(GL_UPPER_LEFT)
    // a triangle clockwise in the read-back image (D3D's front) is GL_CW; render_test's
    // D3DCullModesCullTheRightWinding proves it in pixels.
    EXPECT_EQ(integer(GL_FRONT_FACE), GL_CW);
    GLint modes[2] = {0, 0};
    gl.GetIntegerv(GL_POLYGON_MODE, modes);
    EXPECT_EQ(modes[0], GL_LINE);
    EXPECT_TRUE(enabled(GL_DEPTH_TEST));
    GLboolean depthMask = GL_TRUE;
    gl.GetBooleanv(GL_DEPTH_WRITEMASK, &depthMask);
    EXPECT_EQ(depthMask, GL_FALSE);
    EXPECT_EQ(integer(GL_DEPTH_FUNC), GL_GREATER);
    EXPECT_TRUE(enabled(GL_DEPTH_CLAMP)) << "DepthClipEnable = false";
    EXPECT_TRUE(enabled(GL_POLYGON_OFFSET_FILL));
    float factor = 0, units = 0;
    gl.GetFloatv(GL_POLYGON_OFFSET_FACTOR, &factor);
    gl.GetFloatv(GL_POLYGON_OFFSET_UNITS, &units);
    EXPECT_FLOAT_EQ(factor, 2.0f);
    EXPECT_NEAR(units, 0.001f * 16777215.0f, 1.0f);
    EXPECT_TRUE(enabled(GL_SCISSOR_TEST));
    EXPECT_TRUE(enabled(GL_BLEND));
    EXPECT_EQ(integer(GL_BLEND_SRC_RGB), GL_SRC_ALPHA);
    EXPECT_EQ(integer(GL_BLEND_DST_RGB), GL_ONE_MINUS_SRC_ALPHA);
    EXPECT_EQ(integer(GL_BLEND_SRC_ALPHA), GL_DST_COLOR);
    EXPECT_EQ(integer(GL_BLEND_DST_ALPHA), GL_ONE_MINUS_CONSTANT_COLOR);
    EXPECT_EQ(integer(GL_BLEND_EQUATION_RGB), GL_FUNC_REVERSE_SUBTRACT);
    EXPECT_EQ(integer(GL_BLEND_EQUATION_ALPHA), GL_MAX);
    float color[4] = {0, 0, 0, 0};
    gl.GetFloatv(GL_BLEND_COLOR, color);
    EXPECT_FLOAT_EQ(color[1], 0.5f);
    GLboolean mask[4] = {0, 0, 0, 0};
    gl.GetBooleanv(GL_COLOR_WRITEMASK, mask);
    EXPECT_EQ(mask[0], GL_TRUE);
    EXPECT_EQ(mask[1], GL_FALSE);
    EXPECT_EQ(mask[2], GL_TRUE);
    EXPECT_EQ(mask[3], GL_FALSE);
    EXPECT_TRUE(enabled(GL_STENCIL_TEST));
    EXPECT_EQ(integer(GL_STENCIL_FUNC), GL_EQUAL);
    EXPECT_EQ(integer(GL_STENCIL_REF), 3);
    EXPECT_EQ(integer(GL_STENCIL_VALUE_MASK), 0x0F);
    EXPECT_EQ(integer(GL_STENCIL_WRITEMASK), 0xF0);
    EXPECT_EQ(integer(GL_STENCIL_FAIL), GL_REPLACE);
    EXPECT_EQ(integer(GL_STENCIL_PASS_DEPTH_FAIL), GL_INCR);
    EXPECT_EQ(integer(GL_STENCIL_PASS_DEPTH_PASS), GL_INVERT);
    EXPECT_EQ(integer(GL_STENCIL_BACK_FUNC), GL_NOTEQUAL);
    EXPECT_EQ(integer(GL_STENCIL_BACK_FAIL), GL_ZERO);
    EXPECT_EQ(integer(GL_STENCIL_BACK_PASS_DEPTH_FAIL), GL_DECR_WRAP);
    EXPECT_EQ(integer(GL_STENCIL_BACK_PASS_DEPTH_PASS), GL_INCR_WRAP);
    // And back to the defaults: nothing of the previous state survives.
    device().state().setPipeline(resolvePipelineState(RenderState{}));
    EXPECT_EQ(integer(GL_CULL_FACE_MODE), GL_BACK);
    gl.GetIntegerv(GL_POLYGON_MODE, modes);
    EXPECT_EQ(modes[0], GL_FILL);
    EXPECT_FALSE(enabled(GL_BLEND));
    EXPECT_FALSE(enabled(GL_STENCIL_TEST));
    EXPECT_FALSE(enabled(GL_SCISSOR_TEST));
    EXPECT_FALSE(enabled(GL_DEPTH_CLAMP));
    EXPECT_FALSE(enabled(GL_POLYGON_OFFSET_FILL));
    gl.GetBooleanv(GL_COLOR_WRITEMASK, mask);
    EXPECT_EQ(mask[1], GL_TRUE);
    gl.GetBooleanv(GL_DEPTH_WRITEMASK, &depthMask);
    EXPECT_EQ(depthMask, GL_TRUE);
    EXPECT_EQ(integer(GL_DEPTH_FUNC), GL_LEQUAL);
}

}  // namespace
}  // namespace fxrt::test
