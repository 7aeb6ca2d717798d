// Each D3D render and sampler state maps to the right GL value (tables written here, not
// the product's own functions) and unset states resolve to the Direct3D defaults. Pure
// functions: no GL context, so these run (label unit) where GL is absent too; that the values
// reach GL is state_mapping_test.cpp's (glGet after apply).
#include <gtest/gtest.h>

#include "fxrt/gl/pipeline_state.h"

namespace fxrt::test {
namespace {

using namespace fxrt::gl;
TEST(GlStateMapping, CompareFunctions) {
    const std::pair<CompareFunc, GLenum> table[] = {
        {CompareFunc::Never, GL_NEVER}, {CompareFunc::Less, GL_LESS}, {CompareFunc::Equal, GL_EQUAL},
        {CompareFunc::LessEqual, GL_LEQUAL}, {CompareFunc::Greater, GL_GREATER}, {CompareFunc::NotEqual, GL_NOTEQUAL},
        {CompareFunc::GreaterEqual, GL_GEQUAL}, {CompareFunc::Always, GL_ALWAYS}};
    for (auto [d3d, expected] : table) EXPECT_EQ(glCompareFunc(d3d), expected) << toString(d3d);
}

TEST(GlStateMapping, BlendFactorsAndOps) {
    const std::pair<Blend, GLenum> blends[] = {
        {Blend::Zero, GL_ZERO}, {Blend::One, GL_ONE}, {Blend::SrcColor, GL_SRC_COLOR},
        {Blend::InvSrcColor, GL_ONE_MINUS_SRC_COLOR}, {Blend::SrcAlpha, GL_SRC_ALPHA},
        {Blend::InvSrcAlpha, GL_ONE_MINUS_SRC_ALPHA}, {Blend::DestAlpha, GL_DST_ALPHA},
        {Blend::InvDestAlpha, GL_ONE_MINUS_DST_ALPHA}, {Blend::DestColor, GL_DST_COLOR},
        {Blend::InvDestColor, GL_ONE_MINUS_DST_COLOR}, {Blend::SrcAlphaSat, GL_SRC_ALPHA_SATURATE},
        {Blend::BlendFactor, GL_CONSTANT_COLOR}, {Blend::InvBlendFactor, GL_ONE_MINUS_CONSTANT_COLOR}};
    for (auto [d3d, expected] : blends) EXPECT_EQ(glBlendFactor(d3d), expected) << toString(d3d);
    ASSERT_EQ(enumNames<Blend>().size(), std::size(blends)) << "a Blend value has no row in this table";
    const std::pair<BlendOp, GLenum> ops[] = {{BlendOp::Add, GL_FUNC_ADD}, {BlendOp::Subtract, GL_FUNC_SUBTRACT},
                                              {BlendOp::RevSubtract, GL_FUNC_REVERSE_SUBTRACT},
                                              {BlendOp::Min, GL_MIN}, {BlendOp::Max, GL_MAX}};
    for (auto [d3d, expected] : ops) EXPECT_EQ(glBlendEquation(d3d), expected) << toString(d3d);
}

TEST(GlStateMapping, StencilOpsFillModesAddressModes) {
    // D3D INCRSAT/DECRSAT clamp (GL_INCR/GL_DECR), INCR/DECR wrap (GL_*_WRAP).
    const std::pair<StencilOp, GLenum> stencil[] = {
        {StencilOp::Keep, GL_KEEP}, {StencilOp::Zero, GL_ZERO}, {StencilOp::Replace, GL_REPLACE},
        {StencilOp::IncrSat, GL_INCR}, {StencilOp::DecrSat, GL_DECR}, {StencilOp::Invert, GL_INVERT},
        {StencilOp::Incr, GL_INCR_WRAP}, {StencilOp::Decr, GL_DECR_WRAP}};
    for (auto [d3d, expected] : stencil) EXPECT_EQ(glStencilOp(d3d), expected) << toString(d3d);
    EXPECT_EQ(glPolygonMode(FillMode::Point), GLenum(GL_POINT));
    EXPECT_EQ(glPolygonMode(FillMode::Wireframe), GLenum(GL_LINE));
    EXPECT_EQ(glPolygonMode(FillMode::Solid), GLenum(GL_FILL));
    const std::pair<AddressMode, GLenum> address[] = {
        {AddressMode::Wrap, GL_REPEAT}, {AddressMode::Mirror, GL_MIRRORED_REPEAT}, {AddressMode::Clamp, GL_CLAMP_TO_EDGE},
        {AddressMode::Border, GL_CLAMP_TO_BORDER}, {AddressMode::MirrorOnce, GL_MIRROR_CLAMP_TO_EDGE}};
    for (auto [d3d, expected] : address) EXPECT_EQ(glAddressMode(d3d), expected) << toString(d3d);
}

TEST(GlStateMapping, FiltersIncludingMipFilterNone) {
    struct Row { Filter min, mip; GLenum expected; };
    const Row rows[] = {
        {Filter::Point, Filter::None, GL_NEAREST}, {Filter::Linear, Filter::None, GL_LINEAR},
        {Filter::Anisotropic, Filter::None, GL_LINEAR}, {Filter::Point, Filter::Point, GL_NEAREST_MIPMAP_NEAREST},
        {Filter::Linear, Filter::Point, GL_LINEAR_MIPMAP_NEAREST}, {Filter::Point, Filter::Linear, GL_NEAREST_MIPMAP_LINEAR},
        {Filter::Linear, Filter::Linear, GL_LINEAR_MIPMAP_LINEAR}};
    for (const Row& r : rows)
        EXPECT_EQ(glMinFilter(r.min, r.mip), r.expected) << "min " << toString(r.min) << " mip " << toString(r.mip);
    EXPECT_EQ(glMagFilter(Filter::Point), GLenum(GL_NEAREST));
    EXPECT_EQ(glMagFilter(Filter::Linear), GLenum(GL_LINEAR));
}

TEST(GlStateMapping, UnsetRenderStatesAreD3D9Defaults) {
    const PipelineState p = resolvePipelineState(RenderState{});
    EXPECT_TRUE(p.cullEnable);
    EXPECT_EQ(p.cullFace, GLenum(GL_BACK)) << "D3D default CullMode = CCW culls the back (counter-clockwise) faces";
    EXPECT_TRUE(p.depthTest);
    EXPECT_TRUE(p.depthWrite);
    EXPECT_EQ(p.depthFunc, GLenum(GL_LEQUAL));
    EXPECT_FALSE(p.anyBlend());
    EXPECT_EQ(p.srcRgb, GLenum(GL_ONE));
    EXPECT_EQ(p.dstRgb, GLenum(GL_ZERO));
    for (uint8_t mask : p.colorMask) EXPECT_EQ(mask, 0xF);
    EXPECT_FALSE(p.stencilTest);
    EXPECT_EQ(p.stencilFront.func, GLenum(GL_ALWAYS));
    EXPECT_EQ(p.stencilFront.mask, 0xFFFFFFFFu);
    EXPECT_EQ(p.polygonMode, GLenum(GL_FILL));
    EXPECT_FALSE(p.scissorTest);
    EXPECT_FALSE(p.depthClamp);
}

TEST(GlStateMapping, CullModesAndSeparateAlpha) {
    RenderState s;
    s.cullMode = CullMode::CW;
    EXPECT_EQ(resolvePipelineState(s).cullFace, GLenum(GL_FRONT));
    s.cullMode = CullMode::None;
    EXPECT_FALSE(resolvePipelineState(s).cullEnable);
    s.alphaBlendEnable = true;
    s.srcBlend = Blend::SrcAlpha;
    s.destBlend = Blend::InvSrcAlpha;
    PipelineState p = resolvePipelineState(s);
    EXPECT_EQ(p.srcAlpha, GLenum(GL_SRC_ALPHA)) << "without SeparateAlphaBlendEnable alpha blends like colour";
    s.separateAlphaBlendEnable = true;
    s.srcBlendAlpha = Blend::One;
    s.destBlendAlpha = Blend::Zero;
    p = resolvePipelineState(s);
    EXPECT_EQ(p.srcAlpha, GLenum(GL_ONE));
    EXPECT_EQ(p.dstAlpha, GLenum(GL_ZERO));
    EXPECT_EQ(p.srcRgb, GLenum(GL_SRC_ALPHA));
}

TEST(GlStateMapping, SamplerDefaultsD3D9AndD3D10) {
    SamplerDesc d3d9;
    SamplerState s = resolveSamplerState(d3d9);
    EXPECT_EQ(s.minFilter, GLenum(GL_NEAREST)) << "D3D9 default MinFilter Point, MipFilter None";
    EXPECT_EQ(s.magFilter, GLenum(GL_NEAREST));
    EXPECT_EQ(s.wrapS, GLenum(GL_REPEAT));
    EXPECT_EQ(s.borderColor, (std::array<float, 4>{0, 0, 0, 0}));
    SamplerDesc d3d10;
    d3d10.d3d10SamplerState = true;
    s = resolveSamplerState(d3d10);
    EXPECT_EQ(s.minFilter, GLenum(GL_LINEAR_MIPMAP_LINEAR)) << "D3D10 default MIN_MAG_MIP_LINEAR";
    EXPECT_EQ(s.wrapT, GLenum(GL_CLAMP_TO_EDGE));
    SamplerDesc full;
    full.minFilter = Filter::Anisotropic;
    full.magFilter = Filter::Linear;
    full.mipFilter = Filter::None;
    full.addressU = AddressMode::Border;
    full.addressV = AddressMode::Mirror;
    full.addressW = AddressMode::Clamp;
    full.borderColor = std::array<float, 4>{0.25f, 0.5f, 0.75f, 1.0f};
    full.maxAnisotropy = 8;
    full.mipLodBias = -0.5f;
    full.maxMipLevel = 2;
    s = resolveSamplerState(full);
    EXPECT_EQ(s.minFilter, GLenum(GL_LINEAR)) << "MipFilter None = no mipmapping";
    EXPECT_EQ(s.wrapS, GLenum(GL_CLAMP_TO_BORDER));
    EXPECT_EQ(s.wrapT, GLenum(GL_MIRRORED_REPEAT));
    EXPECT_EQ(s.wrapR, GLenum(GL_CLAMP_TO_EDGE));
    EXPECT_EQ(s.maxAnisotropy, 8.0f);
    EXPECT_EQ(s.lodBias, -0.5f);
    EXPECT_EQ(s.minLod, 2.0f) << "D3D MaxMipLevel is the most detailed level used";
    EXPECT_EQ(s.borderColor, (std::array<float, 4>{0.25f, 0.5f, 0.75f, 1.0f})) << "BorderColor is kept as RGBA";
    EXPECT_EQ(s.magFilter, GLenum(GL_LINEAR));
}
// D3D9 blends and masks every render target as target 0; a D3D10 blend state (BlendEnable[i],
// RenderTargetWriteMask[i]) and D3D9 ColorWriteEnable1..3 set targets 1..7 on their own.
TEST(GlStateMapping, RenderTargetsOneToSevenFollowTargetZeroUnlessSet) {
    RenderState d3d9;
    d3d9.alphaBlendEnable = true;
    d3d9.colorWriteMask = 0x7;
    d3d9.targetColorWriteMask[1] = 0x1;  // ColorWriteEnable2
    const PipelineState p = resolvePipelineState(d3d9);
    for (size_t i = 0; i < 8; ++i) EXPECT_TRUE(p.blend[i]) << i;
    EXPECT_EQ(p.colorMask[1], 0x7);
    EXPECT_EQ(p.colorMask[2], 0x1);
    EXPECT_EQ(p.colorMask[7], 0x7);

    RenderState d3d10;
    d3d10.alphaBlendEnable = true;
    d3d10.targetBlendEnable.fill(false);
    d3d10.targetBlendEnable[0] = true;  // BlendEnable[1]
    const PipelineState q = resolvePipelineState(d3d10);
    EXPECT_TRUE(q.blend[0]);
    EXPECT_TRUE(q.blend[1]);
    EXPECT_FALSE(q.blend[2]);
    EXPECT_TRUE(q.anyBlend());
}

}  // namespace
}  // namespace fxrt::test
