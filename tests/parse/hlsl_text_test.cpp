// The HLSL text the compiler gets: effect-only syntax replaced by spaces, everything else at
// its original line and column, #line directives at every jump.
#include "hlsl_text_util.h"
#include "parse_test_util.h"

namespace fxrt {
namespace {

std::string lineAt(const std::map<std::pair<std::string, uint32_t>, std::string>& lines, const std::string& file,
                   uint32_t line) {
    auto it = lines.find({file, line});
    return it == lines.end() ? "<no such line>" : it->second;
}

const char* kEffect =
    "#include \"common.fxh\"\n"                                                      // 1
    "float4x4 WVP : WORLDVIEWPROJECTION < string UIName = \"wvp\"; >;\n"             // 2
    "float4 Tint = {1, 0, 0, 1};\n"                                                  // 3
    "static const float kScale = 2.0;\n"                                             // 4
    "string Title = \"demo\";\n"                                                     // 5
    "texture DiffuseTex < string ResourceName = \"d.png\"; >;\n"                     // 6
    "sampler2D DiffuseSampler = sampler_state { Texture = <DiffuseTex>; MinFilter = Linear; };\n"  // 7
    "SamplerState Lin { Filter = MIN_MAG_MIP_LINEAR; };\n"                           // 8
    "BlendState NoBlend { BlendEnable[0] = FALSE; };\n"                              // 9
    "Texture2D Tex2 : register(t1);\n"                                               // 10
    "cbuffer Frame { float Time : TIME = 0.5; };\n"                                  // 11
    "struct VSOut { float4 pos : POSITION; float2 uv : TEXCOORD0; };\n"              // 12
    "VSOut VS(float4 p : POSITION) { VSOut o; o.pos = mul(p, WVP) * kScale; o.uv = p.xy; return o; }\n"  // 13
    "float4 PS(VSOut i) : COLOR { return tex2D(DiffuseSampler, i.uv) * Tint * Shared(); }\n"            // 14
    "VertexShader vsMain = compile vs_2_0 VS();\n"                                   // 15
    "technique Main < string Script = \"Pass=p0;\"; > {\n"                           // 16
    "  pass p0 { VertexShader = (vsMain); PixelShader = compile ps_2_0 PS(); ZEnable = true; }\n"  // 17
    "}\n"                                                                            // 18
    "float4 After() : COLOR { return 0; }\n";                                        // 19

test::Pipeline run() {
    static MemoryFileSystem fs;
    fs.set("fx/common.fxh", "float4 Shared() { return 1; }\n");
    LoadOptions options;
    options.fileSystem = &fs;
    return test::runPipeline(kEffect, "fx/test.fx", options);
}

TEST(HlslText, EffectOnlySyntaxIsGone) {
    test::Pipeline p = run();
    ASSERT_FALSE(p.diagnostics.hasErrors()) << formatGcc(p.diagnostics);
    const std::string& h = p.hlsl;
    for (const char* gone : {"technique", "pass", "sampler_state", "UIName", "DiffuseTex", "Title", "\"demo\"",
                             "BlendState", "NoBlend", "BlendEnable", "vsMain", "compile", "MIN_MAG_MIP_LINEAR",
                             "{1, 0, 0, 1}", "0.5", "ResourceName", "<", "Script"})
        EXPECT_EQ(h.find(gone), std::string::npos) << "'" << gone << "' left in HLSL:\n" << h;
    for (const char* kept : {"float4x4 WVP : WORLDVIEWPROJECTION", "float4 Tint", "static const float kScale = 2.0;",
                             "SamplerState Lin", "Texture2D Tex2 : register(t1);", "cbuffer Frame { float Time : TIME",
                             "struct VSOut", "float4 PS(VSOut i) : COLOR", "float4 Shared() { return 1; }",
                             "float4 After() : COLOR { return 0; }"})
        EXPECT_NE(h.find(kept), std::string::npos) << "'" << kept << "' missing from HLSL:\n" << h;
    // The D3D10 sampler keeps its declaration, loses its body.
    auto lines = test::linesByPosition(h);
    EXPECT_EQ(lineAt(lines, "fx/test.fx", 8), "SamplerState Lin" + std::string(33, ' ') + ";") << h;
}

TEST(HlslText, TokensKeepLineAndColumnUnderLineDirectives) {
    test::Pipeline p = run();
    ASSERT_FALSE(p.diagnostics.hasErrors()) << formatGcc(p.diagnostics);
    EXPECT_EQ(test::checkTokenPlacement(p.source, p.hlsl), "");
    auto lines = test::linesByPosition(p.hlsl);
    // `PS` is written at line 14 column 8 of the effect.
    EXPECT_EQ(lineAt(lines, "fx/test.fx", 14).substr(7, 2), "PS");
    EXPECT_EQ(lineAt(lines, "fx/common.fxh", 1), "float4 Shared() { return 1; }");
    EXPECT_EQ(p.effect.hlsl.files, std::vector<std::string>{});  // runPipeline does not fill it
    EXPECT_EQ(p.source.files, (std::vector<std::string>{"fx/test.fx", "fx/common.fxh"}));
    // The include comes first, so the text opens with a #line into it and jumps back.
    EXPECT_EQ(p.hlsl.rfind("#line 1 \"fx/common.fxh\"\n", 0), 0u) << p.hlsl;
    EXPECT_NE(p.hlsl.find("#line 2 \"fx/test.fx\"\n"), std::string::npos) << p.hlsl;
    // Removed lines stay as (blank) lines: the technique's line 17 is there, empty.
    EXPECT_EQ(lines.count(std::make_pair(std::string("fx/test.fx"), uint32_t(17))), 1u);
    EXPECT_EQ(lineAt(lines, "fx/test.fx", 17).find_first_not_of(' '), std::string::npos);
}

TEST(HlslText, LoadEffectFillsHlslSourceFiles) {
    MemoryFileSystem fs;
    fs.set("fx/common.fxh", "float4 Shared() { return 1; }\n");
    fs.set("fx/test.fx", kEffect);
    LoadOptions options;
    options.fileSystem = &fs;
    LoadResult r = loadEffectFile("fx/test.fx", options);
    ASSERT_TRUE(r.effect) << formatGcc(r.diagnostics);
    EXPECT_EQ(r.effect->hlsl.files, (std::vector<std::string>{"fx/test.fx", "fx/common.fxh"}));
    EXPECT_NE(r.effect->hlsl.text.find("float4 Shared()"), std::string::npos);
    EXPECT_EQ(r.effect->path, "fx/test.fx");
}

TEST(HlslText, MacroExpansionsGetLineDirectivesAndCallSitePositions) {
    MemoryFileSystem fs;
    LoadOptions options;
    options.fileSystem = &fs;
    test::Pipeline p = test::runPipeline(
        "#define REAL4 float4\n#define DECL(n) REAL4 n##Color : COLOR\nfloat4 F(\n  DECL(in)) : COLOR\n{ return inColor; }\n",
        "fx/m.fx", options);
    ASSERT_FALSE(p.diagnostics.hasErrors()) << formatGcc(p.diagnostics);
    auto lines = test::linesByPosition(p.hlsl);
    EXPECT_EQ(lineAt(lines, "fx/m.fx", 3), "float4 F(");
    // The expansion starts at the call's column on the call's line.
    EXPECT_EQ(lineAt(lines, "fx/m.fx", 4).substr(0, 16), "  float4 inColor") << p.hlsl;
    EXPECT_EQ(lineAt(lines, "fx/m.fx", 5), "{ return inColor; }");
}

TEST(HlslText, PragmasKeepTheirOwnLine) {
    MemoryFileSystem fs;
    LoadOptions options;
    options.fileSystem = &fs;
    test::Pipeline p = test::runPipeline("float a;\n#pragma pack_matrix(row_major)\nfloat4x4 M;\n", "fx/p.fx", options);
    auto lines = test::linesByPosition(p.hlsl);
    EXPECT_EQ(lineAt(lines, "fx/p.fx", 2), "#pragma pack_matrix(row_major)");
    EXPECT_EQ(lineAt(lines, "fx/p.fx", 3), "float4x4 M;");
}

}  // namespace
}  // namespace fxrt
