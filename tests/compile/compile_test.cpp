// Compiler tests on hand-built EffectDescs whose hlsl.text follows the preprocessed-HLSL
// contract (what the parser hands over), so they do not depend on the parser.
#include <gtest/gtest.h>

#include "fxrt/compile/compiler.h"

namespace fxrt {
namespace {

ShaderDesc shader(ShaderStage stage, std::string entry, std::string profile, uint32_t line = 20) {
    ShaderDesc s;
    s.stage = stage;
    s.entryPoint = std::move(entry);
    s.profile = std::move(profile);
    s.location = {"basic.fx", line, 9};
    return s;
}

ParameterDesc parameter(std::string name, ValueType type, std::string semantic = "") {
    ParameterDesc p;
    p.name = std::move(name);
    p.type = type;
    p.semantic = std::move(semantic);
    return p;
}

std::string dump(const Diagnostics& d) {
    std::string s;
    for (const auto& item : d.items()) s += formatGcc(item) + "\n";
    return s;
}

// A D3D9 effect: WVP + tint + an unused parameter, one 2D and one cube sampler.
EffectDesc basicEffect() {
    EffectDesc e;
    e.path = "basic.fx";
    e.hlsl.files = {"basic.fx"};
    e.hlsl.text =
        "float4x4 WorldViewProj : WORLDVIEWPROJECTION;\n"            // 1
        "float4 Tint;\n"                                              // 2
        "float Unused;\n"                                             // 3
        "float3 LightDir;\n"                                          // 4
        "\n"                                                          // 5
        "struct VSOut { float4 pos : POSITION; float3 n : NORMAL; float2 uv : TEXCOORD0; };\n"  // 6
        "VSOut VS(float4 p : POSITION, float3 n : NORMAL, float2 uv : TEXCOORD0) {\n"           // 7
        "    VSOut o; o.pos = mul(p, WorldViewProj); o.n = n; o.uv = uv; return o;\n"            // 8
        "}\n"                                                         // 9
        "float4 PS(float2 uv : TEXCOORD0, float3 n : NORMAL) : COLOR0 {\n"                       // 10
        "    return tex2D(DiffuseSampler, uv) * Tint + texCUBE(EnvSampler, n) * dot(n, LightDir);\n"  // 11
        "}\n";                                                        // 12
    e.parameters = {parameter("WorldViewProj", {BaseType::Float, 4, 4}, "WORLDVIEWPROJECTION"),
                    parameter("Tint", {BaseType::Float, 1, 4}), parameter("Unused", {BaseType::Float, 1, 1}),
                    parameter("LightDir", {BaseType::Float, 1, 3})};
    TextureDesc diffuse;
    diffuse.name = "DiffuseTex";
    diffuse.kind = TextureKind::Texture2D;
    e.textures.push_back(diffuse);
    SamplerDesc s0;
    s0.name = "DiffuseSampler";
    s0.texture = 0;
    SamplerDesc s1;
    s1.name = "EnvSampler";  // kind unspecified, no texture: texCUBE use decides
    e.samplers = {s0, s1};
    TechniqueDesc t;
    t.name = "Main";
    PassDesc p;
    p.name = "P0";
    p.location = {"basic.fx", 19, 5};
    p.shaders = {shader(ShaderStage::Vertex, "VS", "vs_2_0"), shader(ShaderStage::Pixel, "PS", "ps_2_0", 21)};
    t.passes.push_back(p);
    e.techniques.push_back(t);
    return e;
}

TEST(Compile, BasicD3D9EffectReflection) {
    CompileResult r = compileEffect(basicEffect());
    ASSERT_FALSE(r.diagnostics.hasErrors()) << dump(r.diagnostics);
    ASSERT_TRUE(r.effect);
    const CompiledEffect& e = *r.effect;
    ASSERT_EQ(e.techniques.size(), 1u);
    ASSERT_TRUE(e.techniques[0].runnable);
    const CompiledPass& pass = e.techniques[0].passes[0];
    ASSERT_EQ(pass.shaders.size(), 2u);
    EXPECT_EQ(e.shaders[pass.shaders[0]].stage, ShaderStage::Vertex);
    EXPECT_EQ(e.shaders[pass.shaders[1]].stage, ShaderStage::Pixel);

    // One $Global block with every parameter, HLSL-declared order, std140 offsets.
    ASSERT_EQ(e.blocks.size(), 1u);
    const ParameterBlockLayout& g = e.blocks[0];
    EXPECT_EQ(g.name, "$Global");
    EXPECT_EQ(g.binding, 0u);
    ASSERT_EQ(g.members.size(), 4u);
    EXPECT_EQ(g.members[0].name, "WorldViewProj");
    EXPECT_EQ(g.members[0].offset, 0u);
    EXPECT_EQ(g.members[0].matrixStride, 16u);
    EXPECT_TRUE(g.members[0].rowMajor);
    EXPECT_EQ(g.members[0].parameter, 0u);
    EXPECT_EQ(g.members[1].name, "Tint");
    EXPECT_EQ(g.members[1].offset, 64u);
    EXPECT_EQ(g.members[2].name, "Unused");
    EXPECT_EQ(g.members[2].offset, 80u);
    EXPECT_EQ(g.members[3].name, "LightDir");
    EXPECT_EQ(g.members[3].offset, 96u);
    EXPECT_EQ(g.size, 108u);

    // Samplers: one unit per effect sampler, kinds from texture / texCUBE use.
    ASSERT_EQ(pass.samplers.size(), 2u);
    EXPECT_EQ(pass.samplers[0].sampler, 0u);
    EXPECT_EQ(pass.samplers[0].texture, 0u);
    EXPECT_EQ(pass.samplers[0].textureUnit, 0u);
    EXPECT_EQ(pass.samplers[0].kind, TextureKind::Texture2D);
    EXPECT_EQ(pass.samplers[1].sampler, 1u);
    EXPECT_EQ(pass.samplers[1].textureUnit, 1u);
    EXPECT_EQ(pass.samplers[1].kind, TextureKind::TextureCube);

    // Vertex inputs by normalised semantic.
    ASSERT_EQ(pass.vertexInputs.size(), 3u);
    EXPECT_EQ(pass.vertexInputs[0].semantic, "POSITION0");
    EXPECT_EQ(pass.vertexInputs[0].location, 0u);
    EXPECT_EQ(pass.vertexInputs[1].semantic, "NORMAL0");
    EXPECT_EQ(pass.vertexInputs[1].location, 1u);
    EXPECT_EQ(pass.vertexInputs[2].semantic, "TEXCOORD0");
    EXPECT_EQ(pass.vertexInputs[2].type.columns, 2);

    // Unused stays in the block but is marked inactive for the pass.
    ASSERT_EQ(pass.parameterUsed.size(), 4u);
    EXPECT_TRUE(pass.parameterUsed[0]);
    EXPECT_TRUE(pass.parameterUsed[1]);
    EXPECT_FALSE(pass.parameterUsed[2]);
    EXPECT_TRUE(pass.parameterUsed[3]);

    const std::string& vs = e.shaders[pass.shaders[0]].glsl;
    EXPECT_NE(vs.find("gl_Position"), std::string::npos) << vs;
    EXPECT_NE(vs.find("#version 450"), std::string::npos);
    const std::string& ps = e.shaders[pass.shaders[1]].glsl;
    EXPECT_NE(ps.find("layout(binding = 1) uniform samplerCube EnvSampler"), std::string::npos) << ps;
}

}  // namespace
}  // namespace fxrt
