// Effects written by other people, class by class (issue: real-world effects load): files
// saved on Windows, project layouts with parent-folder includes, and HLSL that fxc accepts
// and glslang needs rewritten. Each class has a minimal input here.
#include <cmath>
#include <filesystem>
#include <fstream>

#include <unistd.h>

#include "fxrt/core/path_sandbox.h"
#include "fxrt/parse/json_effect.h"
#include "fxrt/parse/preprocessor.h"
#include "parse_test_util.h"

namespace fxrt {
namespace {

namespace fs = std::filesystem;

const fs::path kProject = fs::path(FXRT_SOURCE_DIR) / "tests" / "fixtures" / "compat" / "Project";

std::string warnings(const Diagnostics& d) {
    std::string out;
    for (const auto& item : d.items())
        if (item.severity == Severity::Warning) out += formatGcc(item) + "\n";
    return out;
}

// A BOM, CRLF, `#endif` and a `//` comment ending files without a newline, a backslash path
// to a parent folder spelt in other letter case, and fxc's include search order.
TEST(WindowsAuthoredEffects, LoadAsFxcLoadsThem) {
    LoadOptions options;
    options.root = kProject.string();
    const std::string effect = (kProject / "Shaders" / "windows_authored.fx").string();
    LoadResult r = loadEffectFile(effect, options);
    ASSERT_TRUE(r.effect) << formatGcc(r.diagnostics);
    EXPECT_FALSE(r.diagnostics.hasErrors()) << formatGcc(r.diagnostics);
    ASSERT_EQ(r.effect->techniques.size(), 1u);
    // Sub/Helpers.fxh includes "Local.fxh": its own folder's, not the effect's.
    EXPECT_NE(r.effect->hlsl.text.find("LocalScale = 1.0"), std::string::npos) << r.effect->hlsl.text;
    EXPECT_EQ(r.effect->hlsl.text.find("LocalScale = 2.0"), std::string::npos);
    EXPECT_EQ(r.effect->hlsl.text.find("\xEF\xBB\xBF"), std::string::npos);
    // The case-insensitive match is a warning at the #include that names the real file.
    const std::string w = warnings(r.diagnostics);
    EXPECT_NE(w.find("windows_authored.fx:7:1: warning: include \"..\\common\\common.fxh\" found as"), std::string::npos) << w;
    EXPECT_NE(w.find("Common/Common.fxh\" only by ignoring letter case"), std::string::npos) << w;
}

TEST(WindowsAuthoredEffects, ABomBeforeADirectiveKeepsItADirective) {
    // `#if` right after the BOM on line 1 (MonoGame's templates): Wave must see the hash.
    EffectDesc e = test::parseOk("\xEF\xBB\xBF#if OPENGL\n#define VS vs_3_0\n#else\n#define VS vs_4_0\n#endif\n"
                                 "float4 V(float4 p : POSITION) : POSITION { return p; }\n"
                                 "technique T { pass P { VertexShader = compile VS V(); } }\n");
    ASSERT_EQ(e.techniques.size(), 1u);
    EXPECT_EQ(e.techniques[0].passes[0].shader(ShaderStage::Vertex)->profile, "vs_4_0");
}

TEST(SandboxRoot, ParentIncludesInsideTheRootLoadAndEscapesAreRefused) {
    MemoryFileSystem files;
    files.set("proj/Common.fxh", "float4 Shared;\n");
    files.set("outside.fxh", "float4 Secret;\n");
    LoadOptions options;
    options.root = "proj";
    options.fileSystem = &files;
    LoadResult inside = parseFxEffect("#include \"../Common.fxh\"\n", "proj/fx/test.fx", options);
    EXPECT_FALSE(inside.diagnostics.hasErrors()) << formatGcc(inside.diagnostics);
    LoadResult escape = parseFxEffect("#include \"../../outside.fxh\"\n", "proj/fx/test.fx", options);
    ASSERT_TRUE(escape.diagnostics.hasErrors());
    EXPECT_NE(test::firstError(escape).find("outside the sandbox root"), std::string::npos) << test::firstError(escape);
}

TEST(SandboxRoot, DefaultIsTheCurrentDirectoryWhenTheEffectLiesInsideIt) {
    const fs::path cwd = fs::current_path();
    EXPECT_EQ(PathSandbox::defaultRoot((cwd / "a" / "b" / "e.fx").string()), PathSandbox::resolved(cwd.string()));
    EXPECT_EQ(PathSandbox::defaultRoot("/definitely/not/here/e.fx"), "/definitely/not/here");
}

TEST(SandboxRoot, ASymlinkThatLeavesTheRootIsRefused) {
    const fs::path dir = fs::temp_directory_path() / ("fxrt-compat-" + std::to_string(::getpid()));
    fs::remove_all(dir);
    fs::create_directories(dir / "root" / "fx");
    fs::create_directories(dir / "elsewhere");
    std::ofstream(dir / "elsewhere" / "secret.fxh") << "float4 Secret;\n";
    std::ofstream(dir / "root" / "inside.fxh") << "float4 Inside;\n";
    fs::create_symlink(dir / "elsewhere" / "secret.fxh", dir / "root" / "fx" / "link.fxh");
    fs::create_directory_symlink(dir / "elsewhere", dir / "root" / "fx" / "linkdir");
    std::ofstream(dir / "root" / "fx" / "e.fx") << "#include \"../inside.fxh\"\n#include \"link.fxh\"\n";
    std::ofstream(dir / "root" / "fx" / "d.fx") << "#include \"linkdir/secret.fxh\"\n";
    LoadOptions options;
    options.root = (dir / "root").string();
    for (const char* name : {"e.fx", "d.fx"}) {
        LoadResult r = loadEffectFile((dir / "root" / "fx" / name).string(), options);
        ASSERT_TRUE(r.diagnostics.hasErrors()) << name;
        EXPECT_NE(test::firstError(r).find("outside the sandbox root"), std::string::npos) << test::firstError(r);
    }
    fs::remove_all(dir);
}

TEST(ConstantDefaults, IntrinsicsAndArithmeticAreEvaluatedAtLoad) {
    EffectDesc e = test::parseOk(
        "float3 L = normalize(float3(1, 1, -1));\n"
        "float K = log2(64) + pow(2, 3) * saturate(1.5);\n"
        "float4 C = lerp(float4(0, 0, 0, 0), float4(1, 2, 3, 4), 0.5);\n"
        "float D = dot(float3(1, 2, 3), float3(4, 5, 6)) + max(1, 2) + length(float2(3, 4));\n");
    ASSERT_EQ(e.parameters.size(), 4u);
    const double s = 1.0 / std::sqrt(3.0);
    ASSERT_TRUE(e.parameters[0].defaultValue);
    EXPECT_NEAR(e.parameters[0].defaultValue->numbers[0], s, 1e-9);
    EXPECT_NEAR(e.parameters[0].defaultValue->numbers[2], -s, 1e-9);
    EXPECT_DOUBLE_EQ(e.parameters[1].defaultValue->numbers[0], 6 + 8);
    EXPECT_EQ(e.parameters[2].defaultValue->numbers, (std::vector<double>{0.5, 1, 1.5, 2}));
    EXPECT_DOUBLE_EQ(e.parameters[3].defaultValue->numbers[0], 32 + 2 + 5);
    LoadResult bad = test::parseFx("float X = cross(float2(1, 0), float2(0, 1));\n");
    EXPECT_NE(test::firstError(bad).find("'cross' takes two 3-component vectors"), std::string::npos) << test::firstError(bad);
}

TEST(HlslRewrites, StaticConstArraySizeIsFoldedInPlace) {
    EffectDesc e = test::parseOk("static const int Radius = 4;\n"
                                 "static const float W[Radius + 1] = {1, 2, 3, 4, 5};\n");
    // The size is written as its number where the expression started; the line keeps its columns.
    EXPECT_NE(e.hlsl.text.find("static const float W[5         ] ="), std::string::npos) << e.hlsl.text;
}

TEST(HlslRewrites, AConstGlobalTheApplicationSetsIsAParameter) {
    // XNA 3's `uniform const`, and a `const` without a value: uniforms for fxc, compile-time
    // zeros for glslang unless the keyword goes. A `const` with a value stays a constant.
    EffectDesc e = test::parseOk("uniform const float4x4 World : register(vs, c20);\n"
                                 "const float4 Tint;\n"
                                 "const float Half = 0.5;\n"
                                 "uniform const float Alpha : register(c6) = 1;\n");
    ASSERT_EQ(e.parameters.size(), 3u);
    EXPECT_EQ(e.parameters[0].name, "World");
    EXPECT_EQ(e.parameters[1].name, "Tint");
    EXPECT_EQ(e.parameters[2].name, "Alpha");
    ASSERT_TRUE(e.parameters[2].defaultValue);
    EXPECT_EQ(e.hlsl.text.find("const float4x4 World"), std::string::npos) << e.hlsl.text;
    EXPECT_EQ(e.hlsl.text.find("const float4 Tint"), std::string::npos) << e.hlsl.text;
    EXPECT_NE(e.hlsl.text.find("const float Half = 0.5;"), std::string::npos) << e.hlsl.text;
}

TEST(HlslRewrites, LoopVariableUsedAfterItsLoopIsHoisted) {
    EffectDesc e = test::parseOk("float F(float4 s[4]) {\n"
                                 "  float m = 0;\n"
                                 "  for (int i = 0; i < 4; i++) m += s[i].x;\n"
                                 "  for (i = 1; i < 4; i++) m += s[i].y;\n"
                                 "  for (int j = 0; j < 2; j++) m += j;\n"
                                 "  for (int j = 0; j < 2; j++) m -= j;\n"
                                 "  return m;\n"
                                 "}\n");
    // The declaration is in front of the loop (the rest of that line moves right, spaced).
    EXPECT_NE(e.hlsl.text.find("  int i; for ( i = 0 ; i < 4 ;"), std::string::npos) << e.hlsl.text;
    EXPECT_NE(e.hlsl.text.find("\n  for (i = 1; i < 4; i++) m += s[i].y;\n"), std::string::npos) << e.hlsl.text;
    // `j` is declared again by the next loop, never used outside one: untouched.
    EXPECT_NE(e.hlsl.text.find("  for (int j = 0; j < 2; j++) m += j;"), std::string::npos) << e.hlsl.text;
}

TEST(HlslRewrites, MatrixSwizzlesAreWrittenAsElementIndexing) {
    EffectDesc e = test::parseOk("float4x4 World; float4x4 Bones[2]; float3x3 R;\n"
                                 "float3 F(int i) {\n"
                                 "  float3 p = World._m30_m31_m32;\n"
                                 "  float s = length(Bones[i]._11_21_31) + R._m22;\n"
                                 "  R._m01 = 2;\n"
                                 "  R._m00_m01 = float2(1, 2);\n"
                                 "  return p * s + (R)._m11;\n"
                                 "}\n");
    const std::string& h = e.hlsl.text;
    EXPECT_NE(h.find("float3((World)[3][0], (World)[3][1], (World)[3][2])"), std::string::npos) << h;
    EXPECT_NE(h.find("float3((Bones [ i ])[0][0], (Bones [ i ])[1][0], (Bones [ i ])[2][0])"), std::string::npos) << h;
    EXPECT_NE(h.find("R [2][2]"), std::string::npos) << h;
    EXPECT_NE(h.find("R[0][1]= 2"), std::string::npos) << "one element stays assignable\n" << h;
    EXPECT_NE(h.find("(R)[1][1]"), std::string::npos) << "a parenthesised operand\n" << h;
    EXPECT_NE(h.find("R._m00_m01 = float2(1, 2);"), std::string::npos) << "an assigned multi-element swizzle stays\n" << h;
    EXPECT_NE(h.find("\n  R._m00_m01 = float2(1, 2);\n  return"), std::string::npos) << "lines stay where they were\n" << h;
}

TEST(HlslRewrites, LowerCaseTextureKeywordUsedAsAnObjectIsAD3D10Texture) {
    EffectDesc e = test::parseOk("texture2D tex;\nSamplerState s;\n"
                                 "float4 P(float2 uv : TEXCOORD0) : SV_Target { return tex.SampleLevel(s, uv, 0); }\n");
    EXPECT_NE(e.hlsl.text.find("Texture2D tex;"), std::string::npos) << e.hlsl.text;
}

TEST(States, ColorWriteEnableTakesBoolsAndNone) {
    EffectDesc e = test::parseOk("technique T { pass A { ColorWriteEnable = true; } pass B { ColorWriteEnable = None; } "
                                 "pass C { ColorWriteEnable = false; } }\n");
    ASSERT_EQ(e.techniques[0].passes.size(), 3u);
    EXPECT_EQ(e.techniques[0].passes[0].renderState.colorWriteMask, uint8_t(15));
    EXPECT_EQ(e.techniques[0].passes[1].renderState.colorWriteMask, uint8_t(0));
    EXPECT_EQ(e.techniques[0].passes[2].renderState.colorWriteMask, uint8_t(0));
}

TEST(States, SamplerStateFromAParameterTakesItsDefaultAndSaysSo) {
    LoadResult r = test::parseFx("int g_Filter = 2;\ntexture T;\n"
                                 "sampler S = sampler_state { Texture = <T>; MinFilter = <g_Filter>; };\n");
    ASSERT_TRUE(r.effect) << formatGcc(r.diagnostics);
    ASSERT_EQ(r.effect->samplers.size(), 1u);
    EXPECT_EQ(r.effect->samplers[0].minFilter, Filter::Linear);
    EXPECT_NE(warnings(r.diagnostics).find("fx/test.fx:3:44: warning: sampler state 'MinFilter' of 'S' takes the default "
                                           "value of parameter 'g_Filter' (2)"),
              std::string::npos)
        << warnings(r.diagnostics);
    LoadResult none = test::parseFx("int g_Filter;\ntexture T;\nsampler S = sampler_state { MinFilter = <g_Filter>; };\n");
    EXPECT_NE(test::firstError(none).find("is set from parameter 'g_Filter', which has no numeric default"), std::string::npos)
        << test::firstError(none);
}

TEST(Formats, D3D9AndDxgiNamesMapToTheNearestGlFormat) {
    EffectDesc e = test::parseOk(
        "texture A : RENDERCOLORTARGET < int2 Dimensions = {4, 4}; string Format = \"A16B16G16R16\"; >;\n"
        "texture B : RENDERCOLORTARGET < int2 Dimensions = {4, 4}; string Format = \"D3DFMT_L8\"; >;\n"
        "texture C : RENDERDEPTHSTENCILTARGET < int2 Dimensions = {4, 4}; string Format = \"D24S8_SHADOWMAP\"; >;\n"
        "texture D : RENDERCOLORTARGET < int2 Dimensions = {4, 4}; string Format = \"DXGI_FORMAT_R16G16B16A16_FLOAT\"; >;\n"
        "texture E : RENDERCOLORTARGET < int2 Dimensions = {4, 4}; string Format = \"a2b10g10r10\"; >;\n"
        "texture F : RENDERCOLORTARGET < int2 Dimensions = {4, 4}; string Format = \"R11G11B10_FLOAT\"; >;\n");
    ASSERT_EQ(e.textures.size(), 6u);
    const PixelFormat want[] = {PixelFormat::RGBA16, PixelFormat::R8, PixelFormat::Depth24Stencil8,
                                PixelFormat::RGBA16F, PixelFormat::RGB10A2, PixelFormat::RG11B10F};
    for (size_t i = 0; i < 6; ++i) {
        ASSERT_TRUE(e.textures[i].renderTarget) << i;
        EXPECT_EQ(e.textures[i].renderTarget->format, want[i]) << e.textures[i].name;
    }
    LoadResult bad = test::parseFx("texture A : RENDERCOLORTARGET < int2 Dimensions = {4, 4}; string Format = \"V8U8\"; >;");
    EXPECT_NE(test::firstError(bad).find("unknown render target format \"V8U8\""), std::string::npos) << test::firstError(bad);
    EXPECT_NE(test::firstError(bad).find("A16B16G16R16F, R32F"), std::string::npos) << "lists what is supported";
}

TEST(Formats, BothFrontEndsHoldRenderTargetsToOneBudget) {
    LoadOptions options;
    options.limits.maxRenderTargetBytes = 1000;
    LoadResult fx = test::parseFx("texture T : RENDERCOLORTARGET < int2 Dimensions = {16, 16}; >;", nullptr, options);
    LoadResult json = parseJsonEffect(R"({"textures": [{"name": "T", "renderTarget": {"format": "RGBA8", "size": [16, 16]}}]})",
                                      "fx/test.json", options);
    const std::string rule = "render targets need 1024 bytes with 'T', more than the limit of 1000";
    EXPECT_NE(test::firstError(fx).find(rule), std::string::npos) << test::firstError(fx);
    EXPECT_NE(test::firstError(json).find(rule), std::string::npos) << test::firstError(json);
}

TEST(Scripts, ClearValuesMayNameConstGlobals) {
    EffectDesc e = test::parseOk(
        "const float4 ClearColor = {0.25, 0.5, 0.75, 1};\nconst float ClearDepth = 1.0;\n"
        "float4 V(float4 p : POSITION) : POSITION { return p; }\n"
        "technique T { pass P < string Script = \"RenderColorTarget0=; ClearSetColor=ClearColor; ClearSetDepth=ClearDepth;"
        " Clear=Color; Clear=Depth; Draw=Geometry;\"; > { VertexShader = compile vs_3_0 V(); } }\n");
    ASSERT_EQ(e.techniques.size(), 1u);
    const auto& targets = e.techniques[0].passes[0].targets;
    ASSERT_TRUE(targets && targets->clearColor);
    EXPECT_EQ((*targets->clearColor)[2], 0.75f);
}

// The NVIDIA shader library (FX Composer) writes sampler states the OpenGL/CgFX way.
TEST(States, FxComposerSamplerStatesInOpenGlSpelling) {
    LoadResult r = test::parseFx("texture T;\nsampler2D S = sampler_state { Texture = <T>; MinFilter = LinearMipMapLinear;\n"
                                 "  MagFilter = Nearest; WrapS = Repeat; WrapT = ClampToEdge; WrapR = MirroredRepeat; };\n"
                                 "sampler2D N = sampler_state { Texture = <T>; MinFilter = Nearest; WrapS = ClampToBorder; };\n");
    ASSERT_TRUE(r.effect) << formatGcc(r.diagnostics);
    ASSERT_EQ(r.effect->samplers.size(), 2u);
    const SamplerDesc& s = r.effect->samplers[0];
    EXPECT_EQ(s.minFilter, Filter::Linear);
    EXPECT_EQ(s.mipFilter, Filter::Linear);
    EXPECT_EQ(s.magFilter, Filter::Point);
    EXPECT_EQ(s.addressU, AddressMode::Wrap);
    EXPECT_EQ(s.addressV, AddressMode::Clamp);
    EXPECT_EQ(s.addressW, AddressMode::Mirror);
    EXPECT_EQ(r.effect->samplers[1].minFilter, Filter::Point);
    EXPECT_EQ(r.effect->samplers[1].mipFilter, Filter::None);  // GL_NEAREST: no mip mapping
    EXPECT_EQ(r.effect->samplers[1].addressU, AddressMode::Border);
}

}  // namespace
}  // namespace fxrt
