// D3D9 pass render states and sampler_state blocks decode to the model's typed fields.
#include <functional>

#include "parse_test_util.h"

namespace fxrt {
namespace {

const char* kShaders =
    "float4 VS(float4 p : POSITION) : POSITION { return p; }\n"
    "float4 PS() : COLOR { return 1; }\n";

LoadResult withStates(const std::string& states, const std::string& globals = "") {
    return test::parseFx(std::string(kShaders) + globals +
                         "technique T { pass P {\n VertexShader = compile vs_2_0 VS();\n PixelShader = compile ps_2_0 PS();\n" +
                         states + "\n} }\n");
}

PassDesc passWith(const std::string& states, const std::string& globals = "") {
    LoadResult r = withStates(states, globals);
    EXPECT_TRUE(r.effect) << states << "\n" << formatGcc(r.diagnostics);
    if (!r.effect || r.effect->techniques.empty() || r.effect->techniques[0].passes.empty()) return {};
    return r.effect->techniques[0].passes[0];
}

struct StateCase {
    const char* text;
    std::function<bool(const RenderState&)> check;
};

TEST(RenderStates, EveryD3D9StateReachesItsField) {
    const StateCase cases[] = {
        {"CullMode = None;", [](auto& s) { return s.cullMode == CullMode::None; }},
        {"CullMode = CW;", [](auto& s) { return s.cullMode == CullMode::CW; }},
        {"CullMode = ccw;", [](auto& s) { return s.cullMode == CullMode::CCW; }},
        {"FillMode = Wireframe;", [](auto& s) { return s.fillMode == FillMode::Wireframe; }},
        {"FillMode = D3DFILL_POINT;", [](auto& s) { return s.fillMode == FillMode::Point; }},
        {"ZEnable = false;", [](auto& s) { return s.zEnable == false; }},
        {"Zenable = TRUE;", [](auto& s) { return s.zEnable == true; }},
        {"ZWriteEnable = 0;", [](auto& s) { return s.zWriteEnable == false; }},
        {"ZFunc = LessEqual;", [](auto& s) { return s.zFunc == CompareFunc::LessEqual; }},
        {"ZFunc = D3DCMP_GREATER;", [](auto& s) { return s.zFunc == CompareFunc::Greater; }},
        {"ZFunc = 8;", [](auto& s) { return s.zFunc == CompareFunc::Always; }},
        {"DepthBias = 0.0005;", [](auto& s) { return s.depthBias && *s.depthBias == 0.0005f; }},
        {"SlopeScaleDepthBias = -1.5;", [](auto& s) { return s.slopeScaleDepthBias == -1.5f; }},
        {"AlphaBlendEnable = true;", [](auto& s) { return s.alphaBlendEnable == true; }},
        {"SeparateAlphaBlendEnable = true;", [](auto& s) { return s.separateAlphaBlendEnable == true; }},
        {"SrcBlend = SrcAlpha;", [](auto& s) { return s.srcBlend == Blend::SrcAlpha; }},
        {"DestBlend = InvSrcAlpha;", [](auto& s) { return s.destBlend == Blend::InvSrcAlpha; }},
        {"DestBlend = D3DBLEND_INVDESTCOLOR;", [](auto& s) { return s.destBlend == Blend::InvDestColor; }},
        {"SrcBlend = 14;", [](auto& s) { return s.srcBlend == Blend::BlendFactor; }},
        {"BlendOp = RevSubtract;", [](auto& s) { return s.blendOp == BlendOp::RevSubtract; }},
        {"SrcBlendAlpha = One;", [](auto& s) { return s.srcBlendAlpha == Blend::One; }},
        {"DestBlendAlpha = Zero;", [](auto& s) { return s.destBlendAlpha == Blend::Zero; }},
        {"BlendOpAlpha = Max;", [](auto& s) { return s.blendOpAlpha == BlendOp::Max; }},
        {"BlendFactor = float4(0.25, 0.5, 0.75, 1);",
         [](auto& s) { return s.blendFactor == std::array<float, 4>{0.25f, 0.5f, 0.75f, 1.0f}; }},
        {"BlendFactor = 0x80FF0000;",
         [](auto& s) { return s.blendFactor == std::array<float, 4>{1.0f, 0.0f, 0.0f, 128 / 255.0f}; }},
        {"ColorWriteEnable = RED | GREEN;", [](auto& s) { return s.colorWriteMask == 3; }},
        {"ColorWriteEnable = D3DCOLORWRITEENABLE_ALPHA;", [](auto& s) { return s.colorWriteMask == 8; }},
        {"ColorWriteEnable = 0x0F;", [](auto& s) { return s.colorWriteMask == 15; }},
        {"ColorWriteEnable = 0;", [](auto& s) { return s.colorWriteMask == 0; }},
        {"AlphaTestEnable = true;", [](auto& s) { return s.alphaTestEnable == true; }},
        {"AlphaFunc = GreaterEqual;", [](auto& s) { return s.alphaFunc == CompareFunc::GreaterEqual; }},
        {"AlphaRef = 128;", [](auto& s) { return s.alphaRef && std::abs(*s.alphaRef - 128 / 255.0f) < 1e-6f; }},
        {"AlphaRef = 0x000000FF;", [](auto& s) { return s.alphaRef == 1.0f; }},
        {"StencilEnable = true;", [](auto& s) { return s.stencilEnable == true; }},
        {"StencilFunc = Always;", [](auto& s) { return s.stencilFront.func == CompareFunc::Always; }},
        {"StencilRef = 1;", [](auto& s) { return s.stencilRef == 1u; }},
        {"StencilMask = 0xFFFFFFFF;", [](auto& s) { return s.stencilMask == 0xFFFFFFFFu; }},
        {"StencilWriteMask = 0xFF;", [](auto& s) { return s.stencilWriteMask == 0xFFu; }},
        {"StencilFail = Keep;", [](auto& s) { return s.stencilFront.fail == StencilOp::Keep; }},
        {"StencilZFail = Decr;", [](auto& s) { return s.stencilFront.depthFail == StencilOp::Decr; }},
        {"StencilPass = IncrSat;", [](auto& s) { return s.stencilFront.pass == StencilOp::IncrSat; }},
        {"StencilPass = D3DSTENCILOP_REPLACE;", [](auto& s) { return s.stencilFront.pass == StencilOp::Replace; }},
        {"TwoSidedStencilMode = true;", [](auto& s) { return s.twoSidedStencilMode == true; }},
        {"Ccw_StencilFunc = Always;", [](auto& s) { return s.stencilBack.func == CompareFunc::Always; }},
        {"CCW_STENCILFAIL = Zero;", [](auto& s) { return s.stencilBack.fail == StencilOp::Zero; }},
        {"Ccw_StencilZFail = Incr;", [](auto& s) { return s.stencilBack.depthFail == StencilOp::Incr; }},
        {"Ccw_StencilPass = Invert;", [](auto& s) { return s.stencilBack.pass == StencilOp::Invert; }},
        {"ScissorTestEnable = true;", [](auto& s) { return s.scissorTestEnable == true; }},
        {"SRGBWriteEnable = true;", [](auto& s) { return s.srgbWriteEnable == true; }},
        {"MultiSampleAntialias = false;", [](auto& s) { return s.multisampleEnable == false; }},
        {"AntialiasedLineEnable = true;", [](auto& s) { return s.antialiasedLineEnable == true; }},
    };
    for (const auto& c : cases) {
        PassDesc pass = passWith(c.text);
        EXPECT_TRUE(c.check(pass.renderState)) << "state not decoded as expected: " << c.text;
        EXPECT_TRUE(pass.unsupported.empty()) << c.text;
    }
}

TEST(RenderStates, UnsetStatesStayUnset) {
    PassDesc pass = passWith("ZEnable = true;");
    EXPECT_TRUE(pass.renderState.zEnable);
    EXPECT_FALSE(pass.renderState.cullMode);
    EXPECT_FALSE(pass.renderState.alphaBlendEnable);
    EXPECT_FALSE(pass.renderState.stencilFront.func);
}

// Fixed-function states beside shaders, as real effects write them: switched off, or a
// vertex-processing state with a vertex shader, or a texture-stage state with a pixel shader,
// D3D ignores them and so does fxrt; the rest leave the pass unsupported, at their position.
TEST(RenderStates, FixedFunctionStatesBesideShadersAreIgnoredTheRestUnsupported) {
    LoadResult r = withStates("Lighting = true;\nTexture[0] = <Tex>;\nColorOp[0] = SelectArg1;\nFogEnable = false;\n"
                              "VertexShaderConstant[0] = <M>;\nMinFilter[0] = Linear;\nSampler[0] = (S);\n"
                              "FogEnable = true;",
                              "texture Tex; float4x4 M;\n");
    ASSERT_TRUE(r.effect) << formatGcc(r.diagnostics);
    EXPECT_TRUE(r.diagnostics.empty()) << formatGcc(r.diagnostics);
    const PassDesc& pass = r.effect->techniques[0].passes[0];
    ASSERT_EQ(pass.unsupported.size(), 4u);
    EXPECT_NE(pass.unsupported[0].reason.find("sampler state 'MinFilter[0]'"), std::string::npos) << pass.unsupported[0].reason;
    EXPECT_NE(pass.unsupported[1].reason.find("'VertexShaderConstant[0]'"), std::string::npos) << pass.unsupported[1].reason;
    EXPECT_NE(pass.unsupported[2].reason.find("'Sampler[0]'"), std::string::npos) << pass.unsupported[2].reason;
    EXPECT_NE(pass.unsupported[3].reason.find("'FogEnable'"), std::string::npos) << pass.unsupported[3].reason;
    EXPECT_EQ(pass.unsupported[1].location.line, 11u);
    EXPECT_EQ(pass.unsupported[1].location.column, 1u);
    // Without a pixel shader the texture stages are what D3D would run: unsupported.
    LoadResult noPs = test::parseFx(std::string(kShaders) +
                                    "technique T { pass P { VertexShader = compile vs_2_0 VS(); ColorOp[0] = Modulate; } }\n");
    ASSERT_TRUE(noPs.effect);
    bool colorOp = false;
    for (const auto& u : noPs.effect->techniques[0].passes[0].unsupported) colorOp = colorOp || u.reason.find("'ColorOp[0]'") != std::string::npos;
    EXPECT_TRUE(colorOp);
}

TEST(RenderStates, MisspeltStateSuggestsTheRightOne) {
    LoadResult r = withStates("ZEnabel = true;");
    EXPECT_FALSE(r.effect);
    EXPECT_EQ(test::firstError(r), "fx/test.fx:6:1: error: unknown pass state 'ZEnabel'; did you mean 'ZEnable'?");
}

TEST(RenderStates, BadValueListsTheValidOnes) {
    LoadResult r = withStates("ZFunc = LessEqaul;");
    EXPECT_FALSE(r.effect);
    EXPECT_EQ(test::firstError(r),
              "fx/test.fx:6:9: error: invalid value 'LessEqaul' for state 'ZFunc'; expected one of Never, Less, Equal, "
              "LessEqual, Greater, NotEqual, GreaterEqual, Always (did you mean 'LessEqual'?)");
    LoadResult number = withStates("CullMode = 7;");
    EXPECT_NE(test::firstError(number).find("invalid value '7' for state 'CullMode'; expected one of None, CW, CCW"),
              std::string::npos)
        << test::firstError(number);
    LoadResult mask = withStates("ColorWriteEnable = RED | PURPLE;");
    EXPECT_NE(test::firstError(mask).find("RED, GREEN, BLUE, ALPHA"), std::string::npos) << test::firstError(mask);
}

// A state set from a parameter takes the parameter's default (the state is built once), with
// a warning; a parameter without a default leaves the pass unsupported.
TEST(RenderStates, StateFromAParameterTakesItsDefaultOrIsUnsupported) {
    PassDesc pass = passWith("CullMode = <gCull>;\nAlphaRef = (gRef);", "int gCull = 1;\nint gRef;\n");
    ASSERT_EQ(pass.unsupported.size(), 1u);
    EXPECT_NE(pass.unsupported[0].reason.find("parameter 'gRef', which has no numeric default"), std::string::npos)
        << pass.unsupported[0].reason;
    ASSERT_TRUE(pass.renderState.cullMode);
    EXPECT_EQ(*pass.renderState.cullMode, CullMode::None);  // D3DCULL_NONE = 1
    LoadResult r = test::parseFx("int gCull = 1;\ntechnique T { pass P { CullMode = <gCull>; } }\n");
    bool warned = false;
    for (const auto& d : r.diagnostics.items())
        warned = warned || formatGcc(d).find("fx/test.fx:2:24: warning: state 'CullMode' of pass 'P' takes the default "
                                             "value of parameter 'gCull' (1)") != std::string::npos;
    EXPECT_TRUE(warned) << formatGcc(r.diagnostics);
}

TEST(RenderStates, StaticConstantsCanBeStateValues) {
    PassDesc pass = passWith("AlphaRef = kRef;", "static const int kRef = 0x40;\n");
    ASSERT_TRUE(pass.renderState.alphaRef);
    EXPECT_FLOAT_EQ(*pass.renderState.alphaRef, 64 / 255.0f);
}

TEST(Shaders, CompileNullAsmAndShaderArrays) {
    LoadResult r = test::parseFx(std::string(kShaders) +
                                 "float4 VSn(float4 p : POSITION, uniform int n, uniform bool b) : POSITION { return p * n; }\n"
                                 "VertexShader vsArray[2] = { compile vs_2_0 VSn(1, true), compile vs_2_0 VSn(2, false) };\n"
                                 "VertexShader vsOne = compile vs_2_0 VS();\n"
                                 "int CurNum = 1;\n"
                                 "technique A { pass P0 { VertexShader = compile vs_3_0 VSn(3, CurNum > 2); PixelShader = NULL; } }\n"
                                 "technique B { pass P0 { VertexShader = (vsArray[1]); PixelShader = compile ps_2_0 PS(); } }\n"
                                 "technique C { pass P0 { VertexShader = (vsArray[CurNum]); PixelShader = compile ps_2_0 PS(); } }\n"
                                 "technique D { pass P0 { VertexShader = vsOne; PixelShader = asm { ps_2_0 mov oC0, c0 }; } }\n"
                                 "technique E { pass P0 { Lighting = true; } }\n");
    ASSERT_TRUE(r.effect) << formatGcc(r.diagnostics);
    const auto& t = r.effect->techniques;
    ASSERT_EQ(t.size(), 5u);
    const ShaderDesc* vs = t[0].passes[0].shader(ShaderStage::Vertex);
    ASSERT_TRUE(vs);
    EXPECT_EQ(vs->profile, "vs_3_0");
    EXPECT_EQ(vs->entryPoint, "VSn");
    EXPECT_EQ(vs->uniformArguments, (std::vector<std::string>{"3", "CurNum > 2"}));
    ASSERT_TRUE(t[0].passes[0].shader(ShaderStage::Pixel));
    EXPECT_EQ(t[0].passes[0].shader(ShaderStage::Pixel)->kind, ShaderSourceKind::Null);
    EXPECT_TRUE(t[0].passes[0].unsupported.empty());  // no pixel shader on D3D9: the compiler's default texture stages

    const ShaderDesc* chosen = t[1].passes[0].shader(ShaderStage::Vertex);
    ASSERT_TRUE(chosen);
    EXPECT_EQ(chosen->uniformArguments, (std::vector<std::string>{"2", "false"}));
    EXPECT_TRUE(t[1].passes[0].unsupported.empty());

    // An index from a parameter takes its default (CurNum = 1), with a warning.
    EXPECT_TRUE(t[2].passes[0].unsupported.empty());
    ASSERT_TRUE(t[2].passes[0].shader(ShaderStage::Vertex));
    EXPECT_EQ(t[2].passes[0].shader(ShaderStage::Vertex)->uniformArguments, (std::vector<std::string>{"2", "false"}));
    EXPECT_NE(formatGcc(r.diagnostics).find("the shader chosen from 'vsArray' takes the default value of parameter "
                                            "'CurNum' (1)"),
              std::string::npos)
        << formatGcc(r.diagnostics);

    EXPECT_EQ(t[3].passes[0].shader(ShaderStage::Vertex)->entryPoint, "VS");
    EXPECT_EQ(t[3].passes[0].shader(ShaderStage::Pixel)->kind, ShaderSourceKind::Asm);
    ASSERT_EQ(t[3].passes[0].unsupported.size(), 1u);
    EXPECT_NE(t[3].passes[0].unsupported[0].reason.find("asm"), std::string::npos);

    ASSERT_EQ(t[4].passes[0].unsupported.size(), 2u);
    EXPECT_EQ(t[4].passes[0].unsupported[1].reason, "pass has no shaders (fixed-function pipeline)");
}

TEST(Shaders, UnknownShaderVariableSuggests) {
    LoadResult r = test::parseFx(std::string(kShaders) + "VertexShader vsMain = compile vs_2_0 VS();\n"
                                 "technique A { pass P0 { VertexShader = (vsMian); } }\n");
    EXPECT_EQ(test::firstError(r), "fx/test.fx:4:41: error: unknown shader variable 'vsMian'; did you mean 'vsMain'?");
}

// ---- sampler_state -------------------------------------------------------------------

SamplerDesc samplerWith(const std::string& body, const std::string& type = "sampler2D") {
    EffectDesc e = test::parseOk("texture Tex; textureCUBE Cube;\n" + type + " S = sampler_state {\n" + body + "\n};\n");
    EXPECT_EQ(e.samplers.size(), 1u);
    return e.samplers.empty() ? SamplerDesc{} : e.samplers[0];
}

TEST(SamplerStates, FiltersAddressingAndBorder) {
    SamplerDesc s = samplerWith(
        "Texture = <Tex>; MinFilter = Linear; MagFilter = D3DTEXF_POINT; MipFilter = 2;\n"
        "AddressU = Border; AddressV = d3dtaddress_mirror; AddressW = 3;\n"
        "BorderColor = float4(0, 0.5, 1, 1); MaxAnisotropy = 8; MipLODBias = -0.5; MaxMipLevel = 2; SRGBTexture = true;");
    EXPECT_EQ(s.texture, 0u);
    EXPECT_EQ(s.kind, TextureKind::Texture2D);
    EXPECT_EQ(s.minFilter, Filter::Linear);
    EXPECT_EQ(s.magFilter, Filter::Point);
    EXPECT_EQ(s.mipFilter, Filter::Linear);
    EXPECT_EQ(s.addressU, AddressMode::Border);
    EXPECT_EQ(s.addressV, AddressMode::Mirror);
    EXPECT_EQ(s.addressW, AddressMode::Clamp);
    EXPECT_EQ(s.borderColor, (std::array<float, 4>{0, 0.5f, 1, 1}));
    EXPECT_EQ(s.maxAnisotropy, 8u);
    EXPECT_EQ(s.mipLodBias, -0.5f);
    EXPECT_EQ(s.maxMipLevel, 2u);
    EXPECT_EQ(s.srgbTexture, true);
    EXPECT_FALSE(s.d3d10SamplerState);
}

TEST(SamplerStates, BorderColorForms) {
    EXPECT_EQ(samplerWith("BorderColor = {1, 0, 0, 1};").borderColor, (std::array<float, 4>{1, 0, 0, 1}));
    EXPECT_EQ(samplerWith("BorderColor = 0xFF0000FF;").borderColor, (std::array<float, 4>{0, 0, 1, 1}));
    EXPECT_EQ(samplerWith("BorderColor = 0x00000000;").borderColor, (std::array<float, 4>{0, 0, 0, 0}));
}

TEST(SamplerStates, TextureReferenceFormsAndKindInference) {
    EXPECT_EQ(samplerWith("Texture = (Cube);", "sampler").kind, TextureKind::TextureCube);
    EXPECT_EQ(samplerWith("Texture = Tex;", "sampler").texture, 0u);
    EffectDesc e = test::parseOk("texture T; samplerCUBE S = sampler_state { Texture = <T>; };");
    EXPECT_EQ(e.textures[0].kind, TextureKind::TextureCube);  // learnt from the sampler
}

TEST(SamplerStates, UnknownTextureSuggests) {
    LoadResult r = test::parseFx("texture DiffuseMap;\nsampler2D S = sampler_state {\n  Texture = <DifuseMap>;\n};\n");
    EXPECT_FALSE(r.effect);
    EXPECT_EQ(test::firstError(r),
              "fx/test.fx:3:14: error: unknown texture 'DifuseMap' in sampler 'S'; did you mean 'DiffuseMap'?");
}

TEST(SamplerStates, UnknownStateAndBadValue) {
    LoadResult r = test::parseFx("sampler2D S = sampler_state {\n  MinFiltr = Linear;\n  AddressU = Wrapp;\n};\n");
    ASSERT_EQ(r.diagnostics.errorCount(), 2u) << formatGcc(r.diagnostics);
    EXPECT_EQ(formatGcc(r.diagnostics.items()[0]),
              "fx/test.fx:2:3: error: unknown sampler state 'MinFiltr'; did you mean 'MinFilter'?");
    EXPECT_EQ(formatGcc(r.diagnostics.items()[1]),
              "fx/test.fx:3:14: error: invalid value 'Wrapp' for state 'AddressU'; expected one of Wrap, Mirror, Clamp, "
              "Border, MirrorOnce (did you mean 'Wrap'?)");
}

}  // namespace
}  // namespace fxrt
