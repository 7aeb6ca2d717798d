// D3D10/11 effect syntax: technique10/11, Set*Shader(CompileShader(...)), state blocks
// folded into the pass, SamplerState, cbuffers, Texture2D.
#include "parse_test_util.h"

namespace fxrt {
namespace {

const char* kCode =
    "cbuffer cbPerFrame : register(b0) {\n"
    "  matrix WorldViewProj : WORLDVIEWPROJECTION;\n"
    "  float3 LightDir = float3(-0.577, 0.577, -0.577);\n"
    "};\n"
    "Texture2D<float4> Diffuse < string ResourceName = \"d.png\"; >;\n"
    "TextureCube Env;\n"
    "SamplerState Linear { Filter = MIN_MAG_MIP_LINEAR; AddressU = Wrap; AddressV = CLAMP; };\n"
    "SamplerComparisonState Shadow { Filter = COMPARISON_MIN_MAG_LINEAR_MIP_POINT; ComparisonFunc = LESS_EQUAL; "
    "BorderColor = float4(1,1,1,1); AddressU = BORDER; MaxLOD = 3; MinLOD = 1; };\n"
    "float4 VS(float4 p : POSITION) : SV_Position { return mul(p, WorldViewProj); }\n"
    "float4 PS(float4 p : SV_Position) : SV_Target { return Diffuse.Sample(Linear, p.xy); }\n"
    "[maxvertexcount(3)] void GS(triangle float4 v[3] : SV_Position, inout TriangleStream<float4> s) { }\n";

EffectDesc parse10(const std::string& rest) { return test::parseOk(std::string(kCode) + rest); }

TEST(D3D10, CBuffersTexturesAndSamplerStates) {
    EffectDesc e = parse10("");
    ASSERT_EQ(e.parameters.size(), 2u);
    EXPECT_EQ(e.parameters[0].name, "WorldViewProj");
    EXPECT_EQ(e.parameters[0].constantBuffer, "cbPerFrame");
    EXPECT_EQ(e.parameters[0].semantic, "WORLDVIEWPROJECTION");
    EXPECT_EQ(e.parameters[1].defaultValue->numbers, (std::vector<double>{-0.577, 0.577, -0.577}));
    ASSERT_EQ(e.textures.size(), 2u);
    EXPECT_EQ(e.textures[0].kind, TextureKind::Texture2D);
    EXPECT_EQ(e.textures[0].resourceFile, "d.png");
    EXPECT_EQ(e.textures[1].kind, TextureKind::TextureCube);
    ASSERT_EQ(e.samplers.size(), 2u);
    const SamplerDesc& s = e.samplers[0];
    EXPECT_TRUE(s.d3d10SamplerState);
    EXPECT_EQ(s.minFilter, Filter::Linear);
    EXPECT_EQ(s.magFilter, Filter::Linear);
    EXPECT_EQ(s.mipFilter, Filter::Linear);
    EXPECT_EQ(s.addressU, AddressMode::Wrap);
    EXPECT_EQ(s.addressV, AddressMode::Clamp);
    const SamplerDesc& c = e.samplers[1];
    EXPECT_EQ(c.minFilter, Filter::Linear);
    EXPECT_EQ(c.magFilter, Filter::Linear);
    EXPECT_EQ(c.mipFilter, Filter::Point);
    EXPECT_EQ(c.comparisonFunc, CompareFunc::LessEqual);
    EXPECT_EQ(c.addressU, AddressMode::Border);
    EXPECT_EQ(c.maxLod, 3.0f);
    EXPECT_EQ(c.minLod, 1.0f);
}

TEST(D3D10, FilterSpellings) {
    auto filters = [](const std::string& f) {
        EffectDesc e = test::parseOk("SamplerState S { Filter = " + f + "; };");
        const SamplerDesc& s = e.samplers.at(0);
        return std::array<Filter, 3>{*s.minFilter, *s.magFilter, *s.mipFilter};
    };
    using F = Filter;
    EXPECT_EQ(filters("MIN_MAG_MIP_POINT"), (std::array<F, 3>{F::Point, F::Point, F::Point}));
    EXPECT_EQ(filters("MIN_POINT_MAG_MIP_LINEAR"), (std::array<F, 3>{F::Point, F::Linear, F::Linear}));
    EXPECT_EQ(filters("MIN_LINEAR_MAG_POINT_MIP_LINEAR"), (std::array<F, 3>{F::Linear, F::Point, F::Linear}));
    EXPECT_EQ(filters("min_mag_linear_mip_point"), (std::array<F, 3>{F::Linear, F::Linear, F::Point}));
    EXPECT_EQ(filters("ANISOTROPIC"), (std::array<F, 3>{F::Anisotropic, F::Anisotropic, F::Linear}));
    EXPECT_EQ(filters("0x14"), (std::array<F, 3>{F::Linear, F::Linear, F::Point}));
    LoadResult bad = test::parseFx("SamplerState S { Filter = MIN_MAG_MIP_LINEAR_X; };");
    EXPECT_NE(test::firstError(bad).find("invalid value 'MIN_MAG_MIP_LINEAR_X' for state 'Filter'"), std::string::npos)
        << test::firstError(bad);
}

TEST(D3D10, ShadersAndTechniqueSyntax) {
    EffectDesc e = parse10(
        "technique10 T10 { pass P0 { SetVertexShader(CompileShader(vs_4_0, VS())); SetGeometryShader(NULL);\n"
        "  SetPixelShader(CompileShader(ps_4_0, PS())); } }\n"
        "technique11 T11 { pass P0 { SetVertexShader(CompileShader(vs_5_0, VS())); SetGeometryShader(CompileShader(gs_5_0, GS()));\n"
        "  SetHullShader(NULL); SetDomainShader(NULL); SetPixelShader(NULL); } }\n"
        "GeometryShader gsSO = ConstructGSWithSO(CompileShader(gs_4_0, GS()), \"SV_Position.xyzw\");\n"
        "technique10 SO { pass P0 { SetVertexShader(CompileShader(vs_4_0, VS())); SetGeometryShader(gsSO); SetPixelShader(NULL); } }\n");
    ASSERT_EQ(e.techniques.size(), 3u);
    EXPECT_EQ(e.techniques[0].syntax, TechniqueSyntax::D3D10);
    EXPECT_EQ(e.techniques[1].syntax, TechniqueSyntax::D3D11);
    const PassDesc& p = e.techniques[0].passes[0];
    ASSERT_TRUE(p.shader(ShaderStage::Vertex));
    EXPECT_EQ(p.shader(ShaderStage::Vertex)->profile, "vs_4_0");
    EXPECT_EQ(p.shader(ShaderStage::Geometry)->kind, ShaderSourceKind::Null);
    EXPECT_EQ(p.shader(ShaderStage::Pixel)->entryPoint, "PS");
    EXPECT_TRUE(p.unsupported.empty());
    const PassDesc& p11 = e.techniques[1].passes[0];
    EXPECT_EQ(p11.shader(ShaderStage::Geometry)->profile, "gs_5_0");
    EXPECT_EQ(p11.shader(ShaderStage::Hull)->kind, ShaderSourceKind::Null);
    EXPECT_TRUE(p11.unsupported.empty());  // a null pixel shader is a depth-only pass in D3D10
    ASSERT_EQ(e.techniques[2].passes[0].unsupported.size(), 1u);
    EXPECT_NE(e.techniques[2].passes[0].unsupported[0].reason.find("ConstructGSWithSO"), std::string::npos);
}

TEST(D3D10, StateBlocksFoldIntoThePass) {
    EffectDesc e = parse10(
        "BlendState SrcAlphaBlend { BlendEnable[0] = TRUE; SrcBlend = SRC_ALPHA; DestBlend = INV_SRC_ALPHA; BlendOp = ADD;\n"
        "  SrcBlendAlpha = ONE; DestBlendAlpha = ZERO; BlendOpAlpha = REV_SUBTRACT; RenderTargetWriteMask[0] = 0x07; };\n"
        "DepthStencilState Stencil { DepthEnable = TRUE; DepthWriteMask = ZERO; DepthFunc = LESS_EQUAL; StencilEnable = TRUE;\n"
        "  StencilReadMask = 0xFF; StencilWriteMask = 0x0F; FrontFaceStencilFunc = Not_Equal; FrontFaceStencilPass = Keep;\n"
        "  FrontFaceStencilFail = INCR_SAT; FrontFaceStencilDepthFail = DECR; BackFaceStencilFunc = Always; BackFaceStencilFail = Zero; };\n"
        "RasterizerState Wire { FillMode = WIREFRAME; CullMode = FRONT; DepthBias = 2; SlopeScaledDepthBias = 1.5; "
        "DepthClipEnable = FALSE; ScissorEnable = TRUE; MultisampleEnable = FALSE; };\n"
        "RasterizerState CcwFront { CullMode = BACK; FrontCounterClockwise = TRUE; };\n"
        "RasterizerState NoCull { CullMode = NONE; };\n"
        "RasterizerState Defaults { };\n"
        "technique10 T { pass P0 { SetVertexShader(CompileShader(vs_4_0, VS())); SetPixelShader(CompileShader(ps_4_0, PS()));\n"
        "  SetBlendState(SrcAlphaBlend, float4(0.1, 0.2, 0.3, 0.4), 0xFFFFFFFF); SetDepthStencilState(Stencil, 3);\n"
        "  SetRasterizerState(Wire); }\n"
        "  pass P1 { SetVertexShader(CompileShader(vs_4_0, VS())); SetRasterizerState(CcwFront); }\n"
        "  pass P2 { SetVertexShader(CompileShader(vs_4_0, VS())); SetRasterizerState(NoCull); SetBlendState(NULL, float4(0,0,0,0), 0xFFFFFFFF); }\n"
        "  pass P3 { SetVertexShader(CompileShader(vs_4_0, VS())); SetRasterizerState(Defaults); } }\n");
    const auto& passes = e.techniques.at(0).passes;
    const RenderState& s = passes[0].renderState;
    EXPECT_EQ(s.alphaBlendEnable, true);
    EXPECT_EQ(s.separateAlphaBlendEnable, true);
    EXPECT_EQ(s.srcBlend, Blend::SrcAlpha);
    EXPECT_EQ(s.destBlend, Blend::InvSrcAlpha);
    EXPECT_EQ(s.blendOpAlpha, BlendOp::RevSubtract);
    EXPECT_EQ(s.colorWriteMask, 7);
    EXPECT_EQ(s.blendFactor, (std::array<float, 4>{0.1f, 0.2f, 0.3f, 0.4f}));
    EXPECT_EQ(s.zEnable, true);
    EXPECT_EQ(s.zWriteEnable, false);
    EXPECT_EQ(s.zFunc, CompareFunc::LessEqual);
    EXPECT_EQ(s.stencilEnable, true);
    EXPECT_EQ(s.stencilRef, 3u);
    EXPECT_EQ(s.stencilMask, 0xFFu);
    EXPECT_EQ(s.stencilWriteMask, 0x0Fu);
    EXPECT_EQ(s.stencilFront.func, CompareFunc::NotEqual);
    EXPECT_EQ(s.stencilFront.fail, StencilOp::IncrSat);
    EXPECT_EQ(s.stencilFront.depthFail, StencilOp::Decr);
    EXPECT_EQ(s.stencilBack.fail, StencilOp::Zero);
    EXPECT_EQ(s.stencilBack.pass, StencilOp::Keep);  // D3D10 default filled in
    EXPECT_EQ(s.twoSidedStencilMode, true);
    EXPECT_EQ(s.fillMode, FillMode::Wireframe);
    // D3D10 front = clockwise (FrontCounterClockwise FALSE): culling the front culls CW faces.
    EXPECT_EQ(s.cullMode, CullMode::CW);
    EXPECT_EQ(s.depthBias, 2.0f);
    EXPECT_EQ(s.slopeScaleDepthBias, 1.5f);
    EXPECT_EQ(s.depthClipEnable, false);
    EXPECT_EQ(s.scissorTestEnable, true);
    EXPECT_EQ(s.multisampleEnable, false);
    EXPECT_EQ(passes[1].renderState.cullMode, CullMode::CW);  // back culled, front is CCW: back = CW faces
    EXPECT_EQ(passes[2].renderState.cullMode, CullMode::None);
    EXPECT_EQ(passes[2].renderState.alphaBlendEnable, false);  // NULL = D3D10 default blend state
    EXPECT_EQ(passes[3].renderState.cullMode, CullMode::CCW);  // D3D10 default: cull back = D3D9 CCW
    EXPECT_EQ(passes[3].renderState.fillMode, FillMode::Solid);
    for (const auto& p : passes) EXPECT_TRUE(p.unsupported.empty()) << p.name;
    EXPECT_TRUE(e.parameters.size() == 2u);  // state blocks are no parameters
}

TEST(D3D10, StateBlockErrors) {
    LoadResult r = test::parseFx("BlendState B { BlendEnabel[0] = TRUE; SrcBlend = SRC_ALHPA; };\n");
    ASSERT_EQ(r.diagnostics.errorCount(), 2u) << formatGcc(r.diagnostics);
    EXPECT_EQ(formatGcc(r.diagnostics.items()[0]),
              "fx/test.fx:1:16: error: unknown BlendState state 'BlendEnabel'; did you mean 'BlendEnable'?");
    EXPECT_NE(r.diagnostics.items()[1].message.find("invalid value 'SRC_ALHPA' for state 'SrcBlend'"), std::string::npos);
    LoadResult call = test::parseFx(std::string(kCode) + "BlendState NoBlend { };\n"
                                    "technique10 T { pass P { SetBlendState(NoBlnd, float4(0,0,0,0), 0xFFFFFFFF); } }\n");
    EXPECT_NE(test::firstError(call).find("unknown BlendState 'NoBlnd'; did you mean 'NoBlend'?"), std::string::npos)
        << test::firstError(call);
    // Targets 1..7 have their own enable and write mask; a D3D10 block sets all of them.
    LoadResult perTarget = test::parseFx(std::string(kCode) +
                                         "BlendState B2 { BlendEnable[1] = TRUE; RenderTargetWriteMask[2] = 0x3; };\n"
                                         "technique10 T { pass P { SetVertexShader(CompileShader(vs_4_0, VS())); SetBlendState(B2, float4(0,0,0,0), 0xFFFFFFFF); } }\n");
    ASSERT_TRUE(perTarget.effect) << formatGcc(perTarget.diagnostics);
    const PassDesc& pass = perTarget.effect->techniques[0].passes[0];
    EXPECT_TRUE(pass.unsupported.empty());
    EXPECT_EQ(pass.renderState.alphaBlendEnable, false);
    EXPECT_EQ(pass.renderState.targetBlendEnable[0], true);
    EXPECT_EQ(pass.renderState.targetBlendEnable[1], false);
    EXPECT_EQ(pass.renderState.targetColorWriteMask[1], 0x3);
    EXPECT_EQ(pass.renderState.targetColorWriteMask[0], 0xF);
    // Per-target factors (D3D11 independent blending) are not mapped; a target past 7 is an error.
    LoadResult factors = test::parseFx(std::string(kCode) + "BlendState B3 { SrcBlend[1] = SRC_ALPHA; };\n"
                                       "technique10 T { pass P { SetVertexShader(CompileShader(vs_4_0, VS())); SetBlendState(B3, float4(0,0,0,0), 0xFFFFFFFF); } }\n");
    ASSERT_TRUE(factors.effect) << formatGcc(factors.diagnostics);
    ASSERT_EQ(factors.effect->techniques[0].passes[0].unsupported.size(), 1u);
    EXPECT_NE(factors.effect->techniques[0].passes[0].unsupported[0].reason.find("SrcBlend[1]"), std::string::npos);
    LoadResult eighth = test::parseFx(std::string(kCode) + "BlendState B4 { BlendEnable[8] = TRUE; };\n");
    EXPECT_NE(test::firstError(eighth).find("expected a render target index 0..7"), std::string::npos) << test::firstError(eighth);
}

}  // namespace
}  // namespace fxrt
