// Compiler tests on hand-built EffectDescs whose hlsl.text follows the preprocessed-HLSL
// contract (what the parser hands over), so they do not depend on the parser.
#include <gtest/gtest.h>

#include "fxrt/compile/compiler.h"
#include "fxrt/compile/hlsl_scan.h"

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <regex>
#include <thread>

#include <unistd.h>

namespace fxrt {
namespace {

ShaderDesc shader(ShaderStage stage, std::string entry, std::string profile, uint32_t line = 20, std::string file = "basic.fx") {
    ShaderDesc s;
    s.stage = stage;
    s.entryPoint = std::move(entry);
    s.profile = std::move(profile);
    s.resolvedProfile = parseShaderProfile(s.profile);  // as a front end does
    s.location = {file, line, 9};
    return s;
}

ParameterDesc parameter(std::string name, ValueType type, std::string semantic = "") {
    ParameterDesc p;
    p.name = std::move(name);
    p.type = type;
    p.semantic = std::move(semantic);
    return p;
}

// The generated GLSL must be valid GLSL 4.50: checked with the reference compiler's CLI
// (glslang-tools) so no GL context is needed. Returns its log on failure, "" when valid.
std::string glslErrors(const CompiledShader& s) {
    static const char* ext[] = {"vert", "frag", "geom", "tesc", "tese", "comp"};
    std::string base = (std::filesystem::temp_directory_path() /
                        ("fxrt_glsl_check_" + std::to_string(::getpid()) + "_" + std::to_string(std::rand()))).string();
    std::string file = base + "." + ext[static_cast<int>(s.stage)];
    {
        std::ofstream out(file);
        out << s.glsl;
    }
    std::string log = base + ".log";
    int rc = std::system(("glslangValidator " + file + " > " + log + " 2>&1").c_str());
    std::ifstream in(log);
    std::string text((std::istreambuf_iterator<char>(in)), {});
    std::filesystem::remove(file);
    std::filesystem::remove(log);
    return rc == 0 ? std::string() : text + "\n" + s.glsl;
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
    ASSERT_FALSE(r.diagnostics.hasErrors()) << formatGcc(r.diagnostics);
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

    for (const auto& s : e.shaders) EXPECT_EQ(glslErrors(s), "");
    const std::string& vs = e.shaders[pass.shaders[0]].glsl;
    EXPECT_NE(vs.find("gl_Position"), std::string::npos) << vs;
    EXPECT_NE(vs.find("#version 450"), std::string::npos);
    const std::string& ps = e.shaders[pass.shaders[1]].glsl;
    EXPECT_NE(ps.find("layout(binding = 1) uniform samplerCube EnvSampler"), std::string::npos) << ps;
}

// A pass with a VS and a PS entry point over `text`.
EffectDesc vsPsEffect(std::string text, std::string vs = "VS", std::string ps = "PS", std::string vsProfile = "vs_3_0",
                      std::string psProfile = "ps_3_0") {
    EffectDesc e;
    e.path = "fx.fx";
    e.hlsl.files = {"fx.fx"};
    e.hlsl.text = std::move(text);
    TechniqueDesc t;
    t.name = "T";
    t.location = {"fx.fx", 30, 1};
    PassDesc p;
    p.name = "P";
    p.location = {"fx.fx", 31, 5};
    p.shaders = {shader(ShaderStage::Vertex, vs, vsProfile, 32, "fx.fx"), shader(ShaderStage::Pixel, ps, psProfile, 33, "fx.fx")};
    t.passes.push_back(p);
    e.techniques.push_back(t);
    return e;
}

const ShaderVarying* findVarying(const std::vector<ShaderVarying>& v, const std::string& semantic) {
    for (const auto& x : v)
        if (x.semantic == semantic) return &x;
    return nullptr;
}

TEST(Compile, VaryingLocationsFollowSemanticsNotDeclarationOrder) {
    EffectDesc e = vsPsEffect(
        "struct VSOut { float4 pos : POSITION; float3 a : TEXCOORD1; float4 c : COLOR0; float2 b : TEXCOORD0; };\n"
        "VSOut VS(float4 p : POSITION) { VSOut o; o.pos = p; o.a = p.xyz; o.c = p; o.b = p.xy; return o; }\n"
        "float4 PS(float2 b : TEXCOORD0, float4 c : COLOR0, float3 a : TEXCOORD1) : COLOR { return c + float4(a, b.x); }\n");
    CompileResult r = compileEffect(e);
    ASSERT_FALSE(r.diagnostics.hasErrors()) << formatGcc(r.diagnostics);
    const CompiledPass& pass = r.effect->techniques[0].passes[0];
    const CompiledShader& vs = r.effect->shaders[pass.shaders[0]];
    const CompiledShader& ps = r.effect->shaders[pass.shaders[1]];
    // POSITION became gl_Position, not a varying.
    EXPECT_EQ(findVarying(vs.outputs, "POSITION0"), nullptr);
    EXPECT_NE(vs.glsl.find("gl_Position ="), std::string::npos) << vs.glsl;
    for (const char* sem : {"TEXCOORD0", "TEXCOORD1", "COLOR0"}) {
        const ShaderVarying* out = findVarying(vs.outputs, sem);
        const ShaderVarying* in = findVarying(ps.inputs, sem);
        ASSERT_TRUE(out && in) << sem;
        EXPECT_EQ(out->location, in->location) << sem;
        // And the GLSL says so on both sides.
        std::regex outDecl("layout\\(location = " + std::to_string(out->location) + "\\) out \\w+ " + out->name + ";");
        std::regex inDecl("layout\\(location = " + std::to_string(in->location) + "\\) in \\w+ " + in->name + ";");
        EXPECT_TRUE(std::regex_search(vs.glsl, outDecl)) << sem << "\n" << vs.glsl;
        EXPECT_TRUE(std::regex_search(ps.glsl, inDecl)) << sem << "\n" << ps.glsl;
    }
    // Distinct locations for distinct semantics.
    EXPECT_NE(findVarying(vs.outputs, "TEXCOORD0")->location, findVarying(vs.outputs, "TEXCOORD1")->location);
    EXPECT_NE(findVarying(vs.outputs, "COLOR0")->location, findVarying(vs.outputs, "TEXCOORD1")->location);
    // The pixel shader's COLOR output is target 0.
    ASSERT_EQ(ps.outputs.size(), 1u);
    EXPECT_EQ(ps.outputs[0].semantic, "COLOR0");
    EXPECT_EQ(ps.outputs[0].location, 0u);
}

TEST(Compile, VaryingWidthsDifferingBetweenStagesStillLink) {
    // D3D lets the PS read a prefix of what the VS wrote (and pads what it did not write).
    EffectDesc e = vsPsEffect(
        "struct VSOut { float4 pos : POSITION; float4 uv : TEXCOORD0; float2 c : COLOR0; };\n"
        "VSOut VS(float4 p : POSITION) { VSOut o; o.pos = p; o.uv = p; o.c = p.xy; return o; }\n"
        "float4 PS(float2 uv : TEXCOORD0, float4 c : COLOR0) : COLOR { return float4(uv, 0, 0) + c; }\n");
    CompileResult r = compileEffect(e);
    ASSERT_FALSE(r.diagnostics.hasErrors()) << formatGcc(r.diagnostics);
    const CompiledPass& pass = r.effect->techniques[0].passes[0];
    const CompiledShader& ps = r.effect->shaders[pass.shaders[1]];
    const ShaderVarying* uv = findVarying(ps.inputs, "TEXCOORD0");
    const ShaderVarying* c = findVarying(ps.inputs, "COLOR0");
    ASSERT_TRUE(uv && c);
    // Redeclared with the vertex shader's types, the old names read the right components.
    EXPECT_NE(ps.glsl.find(") in vec4 " + uv->name + "_fxrtIn;"), std::string::npos) << ps.glsl;
    EXPECT_NE(ps.glsl.find("#define " + uv->name + " (" + uv->name + "_fxrtIn.xy)"), std::string::npos) << ps.glsl;
    EXPECT_NE(ps.glsl.find(") in vec2 " + c->name + "_fxrtIn;"), std::string::npos) << ps.glsl;
    EXPECT_NE(ps.glsl.find("#define " + c->name + " (vec4(" + c->name + "_fxrtIn, 0, 1))"), std::string::npos) << ps.glsl;
    EXPECT_EQ(glslErrors(ps), "");
}

TEST(Compile, PixelInputNotWrittenByVertexShaderIsAnErrorAtThePass) {
    EffectDesc e = vsPsEffect(
        "struct VSOut { float4 pos : POSITION; float2 uv : TEXCOORD0; };\n"
        "VSOut VS(float4 p : POSITION) { VSOut o; o.pos = p; o.uv = p.xy; return o; }\n"
        "float4 PS(float2 uv : TEXCOORD0, float3 n : NORMAL) : COLOR { return float4(n, uv.x); }\n");
    CompileResult r = compileEffect(e);
    ASSERT_TRUE(r.diagnostics.hasErrors());
    bool found = false;
    for (const auto& d : r.diagnostics.items()) {
        if (d.severity == Severity::Error && d.message.find("'NORMAL0'") != std::string::npos) {
            found = true;
            EXPECT_EQ(d.location, (SourceLocation{"fx.fx", 31, 5})) << formatGcc(d);
            EXPECT_NE(d.message.find("'VS'"), std::string::npos) << d.message;
        }
    }
    EXPECT_TRUE(found) << formatGcc(r.diagnostics);
    EXPECT_FALSE(r.effect->techniques[0].runnable);
}

TEST(Compile, DeclaredButUnreadPixelInputNeedsNoWriter) {
    // D3D9 accepts a PS that declares an input the VS does not write as long as it never reads it
    // (DirectX SDK ShadowMap sample); GL would refuse to link, so it becomes a zero constant.
    EffectDesc e = vsPsEffect(
        "void VS(float4 p : POSITION, out float4 oPos : POSITION, out float2 uv : TEXCOORD0) { oPos = p; uv = p.xy; }\n"
        "float4 PS(float2 uv : TEXCOORD0, float4 unused : TEXCOORD1) : COLOR { return float4(uv, 0, 1); }\n");
    CompileResult r = compileEffect(e);
    ASSERT_FALSE(r.diagnostics.hasErrors()) << formatGcc(r.diagnostics);
    const CompiledShader& ps = r.effect->shaders[r.effect->techniques[0].passes[0].shaders[1]];
    const ShaderVarying* unused = findVarying(ps.inputs, "TEXCOORD1");
    ASSERT_TRUE(unused);
    EXPECT_NE(ps.glsl.find("vec4 " + unused->name + " = vec4(0);"), std::string::npos) << ps.glsl;
    EXPECT_EQ(ps.glsl.find(") in vec4 " + unused->name + ";"), std::string::npos) << ps.glsl;
    EXPECT_EQ(glslErrors(ps), "");
}

TEST(Compile, UniformArgumentsGetAGeneratedEntryPoint) {
    EffectDesc e = vsPsEffect(
        "float4 VS(float4 p : POSITION, uniform float scale, uniform bool flip) : POSITION {\n"
        "    return flip ? -p * scale : p * scale;\n"
        "}\n"
        "float4 PS(uniform float4 color) : COLOR { return color; }\n");
    e.techniques[0].passes[0].shaders[0].uniformArguments = {"2.5", "true"};
    e.techniques[0].passes[0].shaders[1].uniformArguments = {"float4(1, 0, 0, 1)"};
    // A second pass with other arguments gets its own shader.
    PassDesc second = e.techniques[0].passes[0];
    second.name = "P2";
    second.shaders[0].uniformArguments = {"0.5", "false"};
    e.techniques[0].passes.push_back(second);
    CompileResult r = compileEffect(e);
    ASSERT_FALSE(r.diagnostics.hasErrors()) << formatGcc(r.diagnostics);
    const CompiledEffect& c = *r.effect;
    EXPECT_TRUE(c.techniques[0].runnable);
    EXPECT_EQ(c.shaders.size(), 3u);  // two VS variants, one PS
    const std::string& vs = c.shaders[c.techniques[0].passes[0].shaders[0]].glsl;
    EXPECT_NE(vs.find("2.5"), std::string::npos) << vs;
    EXPECT_NE(vs.find("gl_Position"), std::string::npos) << vs;
    const std::string& vs2 = c.shaders[c.techniques[0].passes[1].shaders[0]].glsl;
    EXPECT_NE(vs2.find("0.5"), std::string::npos) << vs2;
    EXPECT_EQ(c.techniques[0].passes[0].vertexInputs.size(), 1u);
}

TEST(Compile, WrongUniformArgumentCountIsAnError) {
    EffectDesc e = vsPsEffect(
        "float4 VS(float4 p : POSITION, uniform float scale) : POSITION { return p * scale; }\n"
        "float4 PS() : COLOR { return 1; }\n");
    CompileResult r = compileEffect(e);
    ASSERT_TRUE(r.diagnostics.hasErrors());
    EXPECT_EQ(r.diagnostics.items()[0].location, (SourceLocation{"fx.fx", 32, 9}));
    EXPECT_NE(r.diagnostics.items()[0].message.find("uniform"), std::string::npos) << formatGcc(r.diagnostics);
}

TEST(Compile, D3D10CBufferAndSeparateTextureSampler) {
    EffectDesc e = vsPsEffect(
        "cbuffer PerFrame { float4x4 ViewProj; float Time; };\n"
        "float4 Tint;\n"
        "Texture2D DiffuseTex;\n"
        "TextureCube EnvTex;\n"
        "SamplerState LinearS;\n"
        "SamplerState PointS;\n"
        "struct VSOut { float4 pos : SV_Position; float2 uv : TEXCOORD0; };\n"
        "VSOut VS(float4 p : POSITION, float2 uv : TEXCOORD0) { VSOut o; o.pos = mul(p, ViewProj); o.uv = uv * Time; return o; }\n"
        "float4 PS(VSOut i) : SV_Target {\n"
        "    return DiffuseTex.Sample(LinearS, i.uv) * Tint + DiffuseTex.Sample(PointS, i.uv) + EnvTex.Sample(LinearS, i.uv.xyx);\n"
        "}\n",
        "VS", "PS", "vs_4_0", "ps_4_0");
    e.techniques[0].syntax = TechniqueSyntax::D3D10;
    e.parameters = {parameter("ViewProj", {BaseType::Float, 4, 4}), parameter("Time", {BaseType::Float, 1, 1}),
                    parameter("Tint", {BaseType::Float, 1, 4})};
    e.parameters[0].constantBuffer = e.parameters[1].constantBuffer = "PerFrame";
    TextureDesc diffuse, env;
    diffuse.name = "DiffuseTex";
    diffuse.kind = TextureKind::Texture2D;
    env.name = "EnvTex";
    env.kind = TextureKind::TextureCube;
    e.textures = {diffuse, env};
    SamplerDesc linear, point;
    linear.name = "LinearS";
    linear.d3d10SamplerState = true;
    point.name = "PointS";
    point.d3d10SamplerState = true;
    e.samplers = {linear, point};

    CompileResult r = compileEffect(e);
    ASSERT_FALSE(r.diagnostics.hasErrors()) << formatGcc(r.diagnostics);
    const CompiledEffect& c = *r.effect;
    ASSERT_EQ(c.blocks.size(), 2u);
    EXPECT_EQ(c.blocks[0].name, "$Global");
    EXPECT_EQ(c.blocks[0].binding, 0u);
    ASSERT_EQ(c.blocks[0].members.size(), 1u);
    EXPECT_EQ(c.blocks[0].members[0].parameter, 2u);
    EXPECT_EQ(c.blocks[1].name, "PerFrame");
    EXPECT_EQ(c.blocks[1].binding, 1u);
    ASSERT_EQ(c.blocks[1].members.size(), 2u);
    EXPECT_EQ(c.blocks[1].members[1].name, "Time");
    EXPECT_EQ(c.blocks[1].members[1].offset, 64u);
    EXPECT_EQ(c.blocks[1].members[1].parameter, 1u);

    // Three texture+sampler pairs, each on its own unit, in first-use order.
    const CompiledPass& pass = c.techniques[0].passes[0];
    ASSERT_EQ(pass.samplers.size(), 3u);
    EXPECT_EQ(pass.samplers[0].texture, 0u);
    EXPECT_EQ(pass.samplers[0].sampler, 0u);
    EXPECT_EQ(pass.samplers[0].textureUnit, 0u);
    EXPECT_EQ(pass.samplers[0].kind, TextureKind::Texture2D);
    EXPECT_EQ(pass.samplers[1].texture, 0u);
    EXPECT_EQ(pass.samplers[1].sampler, 1u);
    EXPECT_EQ(pass.samplers[1].textureUnit, 1u);
    EXPECT_EQ(pass.samplers[2].texture, 1u);
    EXPECT_EQ(pass.samplers[2].sampler, 0u);
    EXPECT_EQ(pass.samplers[2].kind, TextureKind::TextureCube);
    for (const auto& s : c.shaders) EXPECT_EQ(glslErrors(s), "");
    const std::string& ps = c.shaders[pass.shaders[1]].glsl;
    EXPECT_NE(ps.find("layout(binding = 2) uniform samplerCube " + pass.samplers[2].glslName), std::string::npos) << ps;
    EXPECT_NE(ps.find("layout(binding = 1, std140) uniform PerFrame"), std::string::npos) << ps;
}

TEST(Compile, CBufferPackedTheHlslWayIsLaidOutStd140) {
    // HLSL would put b at 4 and d at 36; GLSL blocks cannot say that, so the block is std140
    // in every stage and the reflection tells the host where each value goes.
    EffectDesc e = vsPsEffect(
        "cbuffer Constants { float a; float3 b; float c; float2 d; float4 f; };\n"
        "float4 VS(float4 p : POSITION) : SV_Position { return p * a + float4(b, c); }\n"
        "float4 PS() : SV_Target { return float4(d, 0, 0) + f; }\n",
        "VS", "PS", "vs_4_0", "ps_4_0");
    CompileResult r = compileEffect(e);
    ASSERT_FALSE(r.diagnostics.hasErrors()) << formatGcc(r.diagnostics);
    ASSERT_EQ(r.effect->blocks.size(), 1u);
    const ParameterBlockLayout& b = r.effect->blocks[0];
    EXPECT_EQ(b.name, "Constants");
    ASSERT_EQ(b.members.size(), 5u);
    std::vector<uint32_t> offsets;
    for (const auto& m : b.members) offsets.push_back(m.offset);
    EXPECT_EQ(offsets, (std::vector<uint32_t>{0, 16, 28, 32, 48}));
    EXPECT_EQ(b.size, 64u);
    for (const auto& s : r.effect->shaders) EXPECT_EQ(glslErrors(s), "");
}

// The unit as the parser hands it over: an #include expanded between #line directives.
TEST(Compile, GlslangErrorsMapToFileLineColumnThroughIncludes) {
    EffectDesc e = vsPsEffect(
        "#line 1 \"dir/main.fx\"\n"
        "float4 Tint;\n"
        "#line 1 \"dir/common.fxh\"\n"
        "float4 Helper(float4 v)\n"
        "{\n"
        "    return v * undeclaredScale;\n"  // common.fxh:3, column 16
        "}\n"
        "#line 3 \"dir/main.fx\"\n"
        "float4 VS(float4 p : POSITION) : POSITION { return Helper(p); }\n"
        "float4 PS() : COLOR { return Tint; }\n");
    CompileResult r = compileEffect(e);
    ASSERT_TRUE(r.diagnostics.hasErrors());
    const Diagnostic& first = r.diagnostics.items()[0];
    EXPECT_EQ(first.severity, Severity::Error);
    EXPECT_EQ(first.location, (SourceLocation{"dir/common.fxh", 3, 16})) << formatGcc(r.diagnostics);
    EXPECT_EQ(first.message, "unknown variable 'undeclaredScale'");
    for (const auto& d : r.diagnostics.items()) {
        EXPECT_EQ(d.message.find("No code generated"), std::string::npos) << d.message;
        EXPECT_EQ(d.message.find("compilation errors"), std::string::npos) << d.message;
    }
    EXPECT_FALSE(r.effect->techniques[0].runnable);
}

TEST(Compile, ParseFailureColumnComesFromGlslang) {
    EffectDesc e = vsPsEffect(
        "#line 7 \"x.fx\"\n"
        "float4 VS(float4 p : POSITION) : POSITION { return p + ) 2; }\n"  // ')' at column 56
        "float4 PS() : COLOR { return 1; }\n");
    CompileResult r = compileEffect(e);
    ASSERT_TRUE(r.diagnostics.hasErrors());
    const Diagnostic& first = r.diagnostics.items()[0];
    EXPECT_EQ(first.location.file, "x.fx") << formatGcc(r.diagnostics);
    EXPECT_EQ(first.location.line, 7u) << formatGcc(r.diagnostics);
    EXPECT_EQ(first.location.column, 56u) << formatGcc(r.diagnostics);
    EXPECT_EQ(first.message, "Expected 'expression'");
}

TEST(Compile, UnknownEntryPointSuggestsAFunction) {
    EffectDesc e = vsPsEffect(
        "float4 MainVS(float4 p : POSITION) : POSITION { return p; }\n"
        "float4 MainPS() : COLOR { return 1; }\n",
        "MainVs", "MainPS");
    CompileResult r = compileEffect(e);
    ASSERT_EQ(r.diagnostics.errorCount(), 1u) << formatGcc(r.diagnostics);
    const Diagnostic& d = r.diagnostics.items()[0];
    EXPECT_EQ(d.location, (SourceLocation{"fx.fx", 32, 9}));
    EXPECT_NE(d.message.find("'MainVs'"), std::string::npos) << d.message;
    EXPECT_NE(d.message.find("did you mean 'MainVS'"), std::string::npos) << d.message;
    EXPECT_FALSE(r.effect->techniques[0].runnable);
}

TEST(Compile, BadProfileIsAnError) {
    EffectDesc e = vsPsEffect(
        "float4 VS(float4 p : POSITION) : POSITION { return p; }\n"
        "float4 PS() : COLOR { return 1; }\n",
        "VS", "PS", "vs_2_0", "ps_9_9");
    CompileResult r = compileEffect(e);
    ASSERT_EQ(r.diagnostics.errorCount(), 1u) << formatGcc(r.diagnostics);
    EXPECT_EQ(r.diagnostics.items()[0].location.line, 33u);
    EXPECT_NE(r.diagnostics.items()[0].message.find("'ps_9_9'"), std::string::npos);

    EffectDesc swapped = vsPsEffect(
        "float4 VS(float4 p : POSITION) : POSITION { return p; }\n"
        "float4 PS() : COLOR { return 1; }\n",
        "VS", "PS", "ps_2_0", "ps_2_0");
    CompileResult r2 = compileEffect(swapped);
    ASSERT_EQ(r2.diagnostics.errorCount(), 1u) << formatGcc(r2.diagnostics);
    EXPECT_NE(r2.diagnostics.items()[0].message.find("not a vertex shader profile"), std::string::npos);
}

EffectDesc twoTechniques() {
    EffectDesc e = vsPsEffect(
        "float4 VS(float4 p : POSITION) : POSITION { return p; }\n"
        "float4 PS() : COLOR { return 1; }\n");
    TechniqueDesc fixed;
    fixed.name = "FixedFunction";
    PassDesc p;
    p.name = "P0";
    p.location = {"fx.fx", 40, 5};
    p.unsupported.push_back({{"fx.fx", 41, 9}, "the fixed-function state 'Lighting' has no GL core equivalent"});
    fixed.passes.push_back(p);
    e.techniques.push_back(fixed);
    TechniqueDesc noPs;
    noPs.name = "NoPixelShader";
    noPs.syntax = TechniqueSyntax::D3D10;  // a D3D9 pass gets default texture stages instead
    PassDesc q;
    q.name = "Q";
    q.location = {"fx.fx", 50, 5};
    q.shaders = {shader(ShaderStage::Vertex, "VS", "vs_2_0", 51, "fx.fx")};
    noPs.passes.push_back(q);
    e.techniques.push_back(noPs);
    TechniqueDesc asmT;
    asmT.name = "Asm";
    PassDesc a = e.techniques[0].passes[0];
    a.shaders[1].kind = ShaderSourceKind::Asm;
    asmT.passes.push_back(a);
    e.techniques.push_back(asmT);
    return e;
}

TEST(Compile, NotRunnableTechniquesWarnAndTheRestCompiles) {
    CompileResult r = compileEffect(twoTechniques());
    EXPECT_FALSE(r.diagnostics.hasErrors()) << formatGcc(r.diagnostics);
    ASSERT_EQ(r.diagnostics.warningCount(), 3u) << formatGcc(r.diagnostics);
    const auto& w = r.diagnostics.items();
    EXPECT_EQ(w[0].location, (SourceLocation{"fx.fx", 41, 9}));
    EXPECT_EQ(w[0].message,
              "technique 'FixedFunction' cannot run on OpenGL: the fixed-function state 'Lighting' has no GL core equivalent");
    EXPECT_EQ(w[1].location, (SourceLocation{"fx.fx", 50, 5}));
    EXPECT_NE(w[1].message.find("technique 'NoPixelShader' cannot run on OpenGL: "), std::string::npos) << w[1].message;
    EXPECT_NE(w[2].message.find("technique 'Asm' cannot run on OpenGL: "), std::string::npos) << w[2].message;
    EXPECT_NE(w[2].message.find("assembly"), std::string::npos) << w[2].message;
    const CompiledEffect& c = *r.effect;
    ASSERT_EQ(c.techniques.size(), 4u);
    EXPECT_TRUE(c.techniques[0].runnable);
    EXPECT_FALSE(c.techniques[1].runnable);
    EXPECT_FALSE(c.techniques[2].runnable);
    EXPECT_FALSE(c.techniques[3].runnable);
    // The parser's reasons are final: nothing else is checked for that pass.
    ASSERT_EQ(c.techniques[1].passes[0].notRunnable.size(), 1u);
    EXPECT_EQ(c.techniques[1].passes[0].notRunnable[0].location, (SourceLocation{"fx.fx", 41, 9}));
    EXPECT_EQ(c.techniques[0].passes[0].shaders.size(), 2u);
}

TEST(Compile, StrictTurnsNotRunnableIntoErrors) {
    CompileOptions options;
    options.strict = true;
    CompileResult r = compileEffect(twoTechniques(), options);
    EXPECT_EQ(r.diagnostics.errorCount(), 3u) << formatGcc(r.diagnostics);
    EXPECT_EQ(r.diagnostics.warningCount(), 0u);
    ASSERT_TRUE(r.effect);
    EXPECT_TRUE(r.effect->techniques[0].runnable);
}

TEST(Compile, SharedShadersCompileOnce) {
    EffectDesc e = vsPsEffect(
        "float4 VS(float4 p : POSITION) : POSITION { return p; }\n"
        "float4 PS() : COLOR { return float4(1, 0, 0, 0.25); }\n");
    PassDesc p2 = e.techniques[0].passes[0];
    p2.name = "P2";
    e.techniques[0].passes.push_back(p2);
    TechniqueDesc t2 = e.techniques[0];
    t2.name = "T2";
    e.techniques.push_back(t2);
    CompileResult r = compileEffect(e);
    ASSERT_FALSE(r.diagnostics.hasErrors()) << formatGcc(r.diagnostics);
    EXPECT_EQ(r.stats.shadersCompiled, 2u);
    EXPECT_EQ(r.effect->shaders.size(), 2u);
    for (const auto& t : r.effect->techniques)
        for (const auto& p : t.passes) EXPECT_EQ(p.shaders, (std::vector<uint32_t>{0, 1}));

    // Alpha test state is part of a pixel shader's identity: a third pass with it gets its own.
    PassDesc alpha = e.techniques[0].passes[0];
    alpha.name = "Alpha";
    alpha.renderState.alphaTestEnable = true;
    alpha.renderState.alphaFunc = CompareFunc::GreaterEqual;
    alpha.renderState.alphaRef = 0.5f;
    e.techniques[0].passes.push_back(alpha);
    CompileResult r2 = compileEffect(e);
    ASSERT_FALSE(r2.diagnostics.hasErrors()) << formatGcc(r2.diagnostics);
    EXPECT_EQ(r2.stats.shadersCompiled, 3u);
    const CompiledPass& ap = r2.effect->techniques[0].passes[2];
    EXPECT_EQ(ap.shaders[0], 0u);  // the vertex shader is still shared
    const std::string& glsl = r2.effect->shaders[ap.shaders[1]].glsl;
    EXPECT_NE(glsl.find("if (!(fxrt_Target0.a >= 0.5)) discard;"), std::string::npos) << glsl;
    EXPECT_EQ(r2.effect->shaders[0 + 1].glsl.find("discard"), std::string::npos);
}

struct TempDir {
    std::filesystem::path path;
    TempDir() {
        path = std::filesystem::temp_directory_path() /
               ("fxrt_compile_test_" + std::to_string(::getpid()) + "_" +
                ::testing::UnitTest::GetInstance()->current_test_info()->name());
        std::filesystem::remove_all(path);
        std::filesystem::create_directories(path);
    }
    ~TempDir() { std::filesystem::remove_all(path); }
};

void writeFile(const std::filesystem::path& p, const std::string& s) {
    std::ofstream out(p, std::ios::binary | std::ios::trunc);
    out << s;
}

TEST(Compile, DiskCacheHitsOnSecondCompileAndMissesWhenTheShadersSourceChanges) {
    TempDir dir;
    EffectDesc e = basicEffect();
    CompileOptions options;
    options.cacheDir = (dir.path / "cache").string();

    CompileResult cold = compileEffect(e, options);
    ASSERT_FALSE(cold.diagnostics.hasErrors()) << formatGcc(cold.diagnostics);
    EXPECT_EQ(cold.stats.shadersCompiled, 2u);
    EXPECT_EQ(cold.stats.shadersFromCache, 0u);

    CompileResult warm = compileEffect(e, options);
    ASSERT_FALSE(warm.diagnostics.hasErrors()) << formatGcc(warm.diagnostics);
    EXPECT_EQ(warm.stats.shadersCompiled, 0u);
    EXPECT_EQ(warm.stats.shadersFromCache, 2u);
    // Same result either way.
    ASSERT_EQ(warm.effect->shaders.size(), cold.effect->shaders.size());
    for (size_t i = 0; i < warm.effect->shaders.size(); ++i) {
        EXPECT_EQ(warm.effect->shaders[i].glsl, cold.effect->shaders[i].glsl);
        EXPECT_EQ(warm.effect->shaders[i].spirv, cold.effect->shaders[i].spirv);
    }
    EXPECT_EQ(warm.effect->blocks[0].members.size(), cold.effect->blocks[0].members.size());
    EXPECT_EQ(warm.effect->techniques[0].passes[0].parameterUsed, cold.effect->techniques[0].passes[0].parameterUsed);
    EXPECT_EQ(warm.effect->techniques[0].passes[0].samplers.size(), 2u);

    // A global both stages see (a declaration) changes every shader's source.
    EffectDesc changed = e;
    changed.hlsl.text.replace(changed.hlsl.text.find("float Unused;"), 13, "float Unused2;");
    CompileResult recompiled = compileEffect(changed, options);
    EXPECT_EQ(recompiled.stats.shadersCompiled, 2u);
    EXPECT_EQ(recompiled.stats.shadersFromCache, 0u);
}

// Only the shaders whose reachable source changed go back through glslang.
TEST(Compile, MemoryCacheRecompilesOnlyTheShadersAnEditReaches) {
    EffectDesc e = vsPsEffect(
        "float4 Scale(float4 v) { return v * 0.5; }\n"              // 1: only the PS calls it
        "float4 Unused(float4 v) { return v; }\n"                   // 2: nobody calls it
        "float4 VS(float4 p : POSITION) : POSITION { return p; }\n"  // 3
        "float4 PS() : COLOR { return Scale(1); }\n");               // 4
    ShaderMemoryCache cache;
    CompileOptions options;
    options.memoryCache = &cache;
    CompileResult first = compileEffect(e, options);
    ASSERT_FALSE(first.diagnostics.hasErrors()) << formatGcc(first.diagnostics);
    EXPECT_EQ(first.stats.shadersCompiled, 2u);
    EXPECT_EQ(cache.size(), 2u);

    CompileResult same = compileEffect(e, options);
    EXPECT_EQ(same.stats.shadersCompiled, 0u);
    EXPECT_EQ(same.stats.shadersFromMemory, 2u);
    EXPECT_EQ(same.effect->shaders[1].glsl, first.effect->shaders[1].glsl);

    EffectDesc unusedEdit = e;
    unusedEdit.hlsl.text.replace(unusedEdit.hlsl.text.find("return v; }"), 11, "return v + 1; }");
    CompileResult afterUnused = compileEffect(unusedEdit, options);
    EXPECT_EQ(afterUnused.stats.shadersCompiled, 0u) << "a function no shader calls changed";

    EffectDesc scaleEdit = e;
    scaleEdit.hlsl.text.replace(scaleEdit.hlsl.text.find("0.5"), 3, "0.25");
    CompileResult afterScale = compileEffect(scaleEdit, options);
    ASSERT_FALSE(afterScale.diagnostics.hasErrors()) << formatGcc(afterScale.diagnostics);
    EXPECT_EQ(afterScale.stats.shadersCompiled, 1u) << "only the pixel shader calls Scale";
    EXPECT_EQ(afterScale.stats.shadersFromMemory, 1u);
    EXPECT_NE(afterScale.effect->shaders[1].glsl.find("0.25"), std::string::npos) << afterScale.effect->shaders[1].glsl;
}

// The text glslang gets for one entry point: unreachable bodies blanked, positions kept.
TEST(Compile, UnreachableFunctionsAreBlankedWithLinesAndDirectivesKept) {
    const std::string text =
        "float4 Used(float4 v) { return v; }\n"
        "float4 Dead(float4 v)\n"
        "{\n"
        "#line 40 \"other.fxh\"\n"
        "    /* a comment\n"
        "#not a directive */ return Deeper(v);\n"
        "}\n"
        "float4 Deeper(float4 v) { return v; }\n"
        "static const float4 K = Helper(1);\n"
        "float4 Helper(float4 v) { return v; }\n"
        "float4 Entry() : COLOR { return Used(K); }\n";
    detail::HlslScan scan = detail::scanHlsl(text);
    const std::string kept = detail::keepReachable(text, scan, "Entry");
    EXPECT_EQ(std::count(kept.begin(), kept.end(), '\n'), std::count(text.begin(), text.end(), '\n'));
    // Every kept line is where it was; what a dropped body said does not show.
    auto lineOf = [](const std::string& s, const std::string& what) {
        size_t at = s.find(what);
        return at == std::string::npos ? -1 : int(std::count(s.begin(), s.begin() + at, '\n'));
    };
    EXPECT_EQ(lineOf(kept, "float4 Entry()"), lineOf(text, "float4 Entry()"));
    EXPECT_EQ(lineOf(kept, "#line 40"), lineOf(text, "#line 40"));
    std::string longerDeadBody = text;
    longerDeadBody.replace(longerDeadBody.find("return Deeper(v);"), 17, "return Deeper(v) * 2.0 + 1.0;");
    EXPECT_EQ(detail::keepReachable(longerDeadBody, detail::scanHlsl(longerDeadBody), "Entry"), kept);
    EXPECT_NE(kept.find("float4 Used(float4 v) { return v; }"), std::string::npos) << kept;
    EXPECT_NE(kept.find("float4 Helper(float4 v) { return v; }"), std::string::npos) << "called by a global initialiser";
    EXPECT_NE(kept.find("float4 Entry() : COLOR { return Used(K); }"), std::string::npos) << kept;
    EXPECT_EQ(kept.find("Dead"), std::string::npos) << kept;
    EXPECT_EQ(kept.find("Deeper"), std::string::npos) << "only the dead function calls it";
    EXPECT_NE(kept.find("\n#line 40 \"other.fxh\"\n"), std::string::npos) << "positions after it depend on it";
    EXPECT_EQ(kept.find("#not"), std::string::npos) << "inside a comment: blanked with it";
    // Code after a dropped body on the same line keeps its column.
    const std::string sameLine = "float4 Gone() { return 0; } float4 Kept() : COLOR { return 1; }\n";
    const std::string keptSameLine = detail::keepReachable(sameLine, detail::scanHlsl(sameLine), "Kept");
    EXPECT_EQ(keptSameLine.find("float4 Kept()"), sameLine.find("float4 Kept()")) << keptSameLine;
    EXPECT_EQ(keptSameLine.find("Gone"), std::string::npos) << keptSameLine;
    // Reachable through the dead function only if something calls it.
    const std::string fromDead = detail::keepReachable(text, scan, "Dead");
    EXPECT_NE(fromDead.find("float4 Deeper(float4 v) { return v; }"), std::string::npos) << fromDead;
}

TEST(Compile, ARegisterBindingBeforeABraceIsNoFunction) {
    // `cbuffer G : register(b0) { ... }` reads like `Name(...) {`; it was taken for a function
    // called register, and its unreachable "body" (the buffer's members) was blanked.
    const std::string text =
        "cbuffer Globals : register(b0) { float4 Tint; };\n"
        "float4 Entry() : COLOR { return Tint; }\n";
    const detail::HlslScan scan = detail::scanHlsl(text);
    ASSERT_EQ(scan.functions.size(), 1u);
    EXPECT_EQ(scan.functions[0].name, "Entry");
    EXPECT_EQ(detail::keepReachable(text, scan, "Entry"), text);
}

TEST(Compile, OnlyTheRequestedTechniquesCompile) {
    EffectDesc e = twoTechniques();
    TechniqueDesc second = e.techniques[0];
    second.name = "Second";
    second.passes[0].shaders[1].entryPoint = "PS2";
    e.hlsl.text += "float4 PS2() : COLOR { return 0.5; }\n";
    e.techniques.push_back(second);
    CompileOptions options;
    options.techniques = {"Second"};
    CompileResult r = compileEffect(e, options);
    ASSERT_FALSE(r.diagnostics.hasErrors()) << formatGcc(r.diagnostics);
    EXPECT_EQ(r.stats.shadersCompiled, 2u);
    EXPECT_EQ(r.stats.techniquesSkipped, 4u);
    const CompiledEffect& c = *r.effect;
    ASSERT_EQ(c.techniques.size(), 5u);
    EXPECT_FALSE(c.techniques[0].compiled);
    EXPECT_FALSE(c.techniques[0].runnable);
    ASSERT_FALSE(c.techniques[0].passes[0].notRunnable.empty());
    EXPECT_NE(c.techniques[0].passes[0].notRunnable.back().reason.find("not compiled"), std::string::npos);
    EXPECT_TRUE(c.techniques[4].compiled);
    EXPECT_TRUE(c.techniques[4].runnable);
    // Planning still checks every technique: the not-runnable ones still warn.
    EXPECT_EQ(r.diagnostics.warningCount(), 3u) << formatGcc(r.diagnostics);

    options.techniques = {"Secnd"};
    CompileResult unknown = compileEffect(e, options);
    ASSERT_TRUE(unknown.diagnostics.hasErrors());
    EXPECT_NE(formatGcc(unknown.diagnostics).find("technique 'Secnd' is not in the effect; did you mean 'Second'?"), std::string::npos)
        << formatGcc(unknown.diagnostics);
}

TEST(Compile, CorruptCacheEntriesAreRecompiled) {
    TempDir dir;
    CompileOptions options;
    options.cacheDir = (dir.path / "cache").string();
    EffectDesc e = basicEffect();
    CompileResult cold = compileEffect(e, options);
    ASSERT_EQ(cold.stats.shadersCompiled, 2u);
    // Flip one byte in the middle of every entry, truncate none: the checksum must catch it.
    int corrupted = 0;
    for (const auto& f : std::filesystem::directory_iterator(options.cacheDir)) {
        std::string bytes;
        {
            std::ifstream in(f.path(), std::ios::binary);
            bytes.assign(std::istreambuf_iterator<char>(in), {});
        }
        ASSERT_GT(bytes.size(), 100u);
        bytes[bytes.size() / 2] ^= 0x5a;
        writeFile(f.path(), bytes);
        ++corrupted;
    }
    EXPECT_EQ(corrupted, 2);
    CompileResult again = compileEffect(e, options);
    ASSERT_FALSE(again.diagnostics.hasErrors()) << formatGcc(again.diagnostics);
    EXPECT_EQ(again.stats.shadersCompiled, 2u);
    EXPECT_EQ(again.stats.shadersFromCache, 0u);
    EXPECT_EQ(again.effect->shaders[0].glsl, cold.effect->shaders[0].glsl);
    // The rewritten entries are good again.
    CompileResult third = compileEffect(e, options);
    EXPECT_EQ(third.stats.shadersFromCache, 2u);
}

TEST(Compile, RunsOnBackgroundThreads) {
    EffectDesc e = basicEffect();
    CompileResult a, b;
    std::thread t1([&] { a = compileEffect(e); });
    std::thread t2([&] { b = compileEffect(e); });
    t1.join();
    t2.join();
    ASSERT_FALSE(a.diagnostics.hasErrors()) << formatGcc(a.diagnostics);
    ASSERT_FALSE(b.diagnostics.hasErrors()) << formatGcc(b.diagnostics);
    EXPECT_EQ(a.effect->shaders[1].glsl, b.effect->shaders[1].glsl);
}

TEST(Compile, VersionStringNamesTheTools) {
    std::string v = compilerVersionString();
    EXPECT_NE(v.find("glslang 12."), std::string::npos) << v;
    EXPECT_NE(v.find("SPIRV-Cross"), std::string::npos) << v;
    EXPECT_NE(v.find("fxrt"), std::string::npos) << v;
}

TEST(Compile, GeometryShaderSitsBetweenVertexAndPixel) {
    EffectDesc e = vsPsEffect(
        "struct V { float4 pos : SV_Position; float3 n : NORMAL; };\n"
        "struct G { float4 pos : SV_Position; float3 n : NORMAL; float4 c : COLOR0; };\n"
        "V VS(float4 p : POSITION, float3 n : NORMAL) { V o; o.pos = p; o.n = n; return o; }\n"
        "[maxvertexcount(3)]\n"
        "void GS(triangle V input[3], inout TriangleStream<G> stream) {\n"
        "    for (int i = 0; i < 3; ++i) { G g; g.pos = input[i].pos; g.n = input[i].n; g.c = float4(input[i].n, 1); stream.Append(g); }\n"
        "}\n"
        "float4 PS(float4 c : COLOR0, float3 n : NORMAL) : SV_Target { return c + float4(n, 0); }\n",
        "VS", "PS", "vs_4_0", "ps_4_0");
    e.techniques[0].passes[0].shaders.push_back(shader(ShaderStage::Geometry, "GS", "gs_4_0", 34, "fx.fx"));
    CompileResult r = compileEffect(e);
    ASSERT_FALSE(r.diagnostics.hasErrors()) << formatGcc(r.diagnostics);
    const CompiledPass& pass = r.effect->techniques[0].passes[0];
    ASSERT_EQ(pass.shaders.size(), 3u);
    const CompiledShader& vs = r.effect->shaders[pass.shaders[0]];
    const CompiledShader& gs = r.effect->shaders[pass.shaders[1]];
    const CompiledShader& ps = r.effect->shaders[pass.shaders[2]];
    EXPECT_EQ(gs.stage, ShaderStage::Geometry);
    // VS -> GS by semantic, GS -> PS by semantic.
    ASSERT_TRUE(findVarying(vs.outputs, "NORMAL0") && findVarying(gs.inputs, "NORMAL0"));
    EXPECT_EQ(findVarying(vs.outputs, "NORMAL0")->location, findVarying(gs.inputs, "NORMAL0")->location);
    for (const char* sem : {"NORMAL0", "COLOR0"}) {
        ASSERT_TRUE(findVarying(gs.outputs, sem) && findVarying(ps.inputs, sem)) << sem;
        EXPECT_EQ(findVarying(gs.outputs, sem)->location, findVarying(ps.inputs, sem)->location) << sem;
    }
    EXPECT_NE(gs.glsl.find("gl_Position"), std::string::npos) << gs.glsl;
    for (const auto& s : r.effect->shaders) EXPECT_EQ(glslErrors(s), "");
}

TEST(Compile, TessellationStagesCompile) {
    EffectDesc e = vsPsEffect(
        "struct CP { float3 pos : POSITION; };\n"
        "struct PatchData { float edges[3] : SV_TessFactor; float inside : SV_InsideTessFactor; };\n"
        "struct DSOut { float4 pos : SV_Position; float3 bary : TEXCOORD0; };\n"
        "CP VS(float3 p : POSITION) { CP o; o.pos = p; return o; }\n"
        "PatchData Constants(InputPatch<CP, 3> patch) { PatchData d; d.edges[0] = d.edges[1] = d.edges[2] = 4; d.inside = 4; return d; }\n"
        "[domain(\"tri\")] [partitioning(\"integer\")] [outputtopology(\"triangle_cw\")] [outputcontrolpoints(3)]\n"
        "[patchconstantfunc(\"Constants\")]\n"
        "CP HS(InputPatch<CP, 3> patch, uint i : SV_OutputControlPointID) { return patch[i]; }\n"
        "[domain(\"tri\")]\n"
        "DSOut DS(PatchData d, float3 uvw : SV_DomainLocation, const OutputPatch<CP, 3> patch) {\n"
        "    DSOut o; o.pos = float4(patch[0].pos * uvw.x + patch[1].pos * uvw.y + patch[2].pos * uvw.z, 1); o.bary = uvw; return o;\n"
        "}\n"
        "float4 PS(float3 bary : TEXCOORD0) : SV_Target { return float4(bary, 1); }\n",
        "VS", "PS", "vs_5_0", "ps_5_0");
    auto& shaders = e.techniques[0].passes[0].shaders;
    shaders.push_back(shader(ShaderStage::Hull, "HS", "hs_5_0", 34, "fx.fx"));
    shaders.push_back(shader(ShaderStage::Domain, "DS", "ds_5_0", 35, "fx.fx"));
    CompileResult r = compileEffect(e);
    ASSERT_FALSE(r.diagnostics.hasErrors()) << formatGcc(r.diagnostics);
    const CompiledPass& pass = r.effect->techniques[0].passes[0];
    ASSERT_EQ(pass.shaders.size(), 4u);
    std::vector<ShaderStage> stages;
    for (uint32_t s : pass.shaders) stages.push_back(r.effect->shaders[s].stage);
    EXPECT_EQ(stages, (std::vector<ShaderStage>{ShaderStage::Vertex, ShaderStage::Hull, ShaderStage::Domain, ShaderStage::Pixel}));
    const CompiledShader& vs = r.effect->shaders[pass.shaders[0]];
    const CompiledShader& hs = r.effect->shaders[pass.shaders[1]];
    const CompiledShader& ds = r.effect->shaders[pass.shaders[2]];
    // The VS feeds the hull shader, so its POSITION stays a varying; the DS writes gl_Position.
    ASSERT_TRUE(findVarying(vs.outputs, "POSITION0") && findVarying(hs.inputs, "POSITION0"));
    EXPECT_EQ(findVarying(vs.outputs, "POSITION0")->location, findVarying(hs.inputs, "POSITION0")->location);
    EXPECT_NE(hs.glsl.find("layout(vertices = 3) out;"), std::string::npos) << hs.glsl;
    EXPECT_NE(ds.glsl.find("gl_Position"), std::string::npos) << ds.glsl;
    for (const auto& s : r.effect->shaders) EXPECT_EQ(glslErrors(s), "");
}

}  // namespace
}  // namespace fxrt
