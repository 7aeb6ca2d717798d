// Render-target textures (FX Composer RENDERCOLORTARGET / RENDERDEPTHSTENCILTARGET) and the
// pass Script annotation that selects and clears them.
#include "parse_test_util.h"

#include "fxrt/parse/sas_script.h"

namespace fxrt {
namespace {

const char* kTargets =
    "texture FrontMap : RENDERCOLORTARGET < int2 Dimensions = {512, 256}; string Format = \"A16B16G16R16F\"; >;\n"
    "texture HalfMap : RenderColorTarget < float2 ViewportRatio = {0.5, 0.5}; >;\n"
    "texture EnvCube : RENDERCOLORTARGET < int2 Dimensions = {128, 128}; string ResourceType = \"Cube\"; >;\n"
    "texture Layers : RENDERCOLORTARGET < int2 Dimensions = {64, 64}; int ArraySize = 2; string Format = \"RGBA8\"; >;\n"
    "texture DepthMap : RENDERDEPTHSTENCILTARGET < int2 Dimensions = {512, 256}; string Format = \"D24S8\"; >;\n"
    "float4 ClearColor = {0.1, 0.2, 0.3, 0};\nfloat ClearDepth = 0.5;\n"
    "float4 VS(float4 p : POSITION) : POSITION { return p; }\nfloat4 PS() : COLOR { return 1; }\n";

TEST(RenderTargets, DeclarationsBecomeRenderTargetDescs) {
    EffectDesc e = test::parseOk(kTargets);
    ASSERT_EQ(e.textures.size(), 5u);
    const RenderTargetDesc& front = *e.textures[0].renderTarget;
    EXPECT_EQ(front.kind, RenderTargetKind::Color);
    EXPECT_EQ(front.format, PixelFormat::RGBA16F);
    EXPECT_EQ(front.width, 512u);
    EXPECT_EQ(front.height, 256u);
    EXPECT_FALSE(front.sizeFromViewport);
    EXPECT_EQ(e.textures[0].kind, TextureKind::Texture2D);
    const RenderTargetDesc& half = *e.textures[1].renderTarget;
    EXPECT_TRUE(half.sizeFromViewport);
    EXPECT_EQ(half.viewportRatio[0], 0.5f);
    EXPECT_EQ(half.format, PixelFormat::RGBA8);
    EXPECT_EQ(e.textures[2].kind, TextureKind::TextureCube);
    EXPECT_EQ(e.textures[2].renderTarget->layers, 6u);
    EXPECT_EQ(e.textures[3].kind, TextureKind::Texture2DArray);
    EXPECT_EQ(e.textures[3].renderTarget->layers, 2u);
    EXPECT_EQ(e.textures[4].renderTarget->kind, RenderTargetKind::DepthStencil);
    EXPECT_EQ(e.textures[4].renderTarget->format, PixelFormat::Depth24Stencil8);
}

TEST(RenderTargets, FormatsAndLimits) {
    auto format = [](const char* f, bool depth = false) {
        EffectDesc e = test::parseOk(std::string("texture T : ") + (depth ? "RENDERDEPTHSTENCILTARGET" : "RENDERCOLORTARGET") +
                                     " < int2 Dimensions = {4, 4}; string Format = \"" + f + "\"; >;");
        return e.textures.at(0).renderTarget->format;
    };
    EXPECT_EQ(format("A8R8G8B8"), PixelFormat::RGBA8);
    EXPECT_EQ(format("X8R8G8B8"), PixelFormat::RGBA8);
    EXPECT_EQ(format("A32B32G32R32F"), PixelFormat::RGBA32F);
    EXPECT_EQ(format("R32F"), PixelFormat::R32F);
    EXPECT_EQ(format("G16R16F"), PixelFormat::RG16F);
    EXPECT_EQ(format("G32R32F"), PixelFormat::RG32F);
    EXPECT_EQ(format("D3DFMT_A16B16G16R16F"), PixelFormat::RGBA16F);
    EXPECT_EQ(format("D24X8", true), PixelFormat::Depth24Stencil8);
    EXPECT_EQ(format("D32F_LOCKABLE", true), PixelFormat::Depth32F);
    EXPECT_EQ(format("D16", true), PixelFormat::Depth16);

    LoadResult unknown = test::parseFx("texture T : RENDERCOLORTARGET < string Format = \"A8R8G8B9\"; >;");
    EXPECT_NE(test::firstError(unknown).find("unknown render target format \"A8R8G8B9\" (did you mean \"A8R8G8B8\"?)"),
              std::string::npos)
        << test::firstError(unknown);
    LoadResult wrongKind = test::parseFx("texture T : RENDERCOLORTARGET < string Format = \"D24S8\"; >;");
    EXPECT_NE(test::firstError(wrongKind).find("is a depth format"), std::string::npos) << test::firstError(wrongKind);

    LoadOptions options;
    options.limits.maxTextureDimension = 1024;
    EXPECT_EQ(test::firstError(test::parseFx("texture Big : RENDERCOLORTARGET < int2 Dimensions = {2048, 16}; >;", nullptr, options)),
              "fx/test.fx:1:9: error: render target 'Big' is 2048x16; each side must be a whole number 1..1024");
    options = {};
    options.limits.maxRenderTargetBytes = 1000;
    EXPECT_NE(test::firstError(test::parseFx("texture A : RENDERCOLORTARGET < int2 Dimensions = {16, 16}; >;", nullptr, options))
                  .find("more than the limit of 1000"),
              std::string::npos);
}

PassDesc scriptPass(const std::string& script, LoadResult* out = nullptr) {
    LoadResult r = test::parseFx(std::string(kTargets) + "technique T { pass P < string Script = " + script +
                                 "; > { VertexShader = compile vs_2_0 VS(); PixelShader = compile ps_2_0 PS(); } }\n");
    if (out) *out = r;
    if (!r.effect) return {};
    return r.effect->techniques.at(0).passes.at(0);
}

TEST(Script, TargetsAndClears) {
    LoadResult r;
    PassDesc p = scriptPass(
        "\"RenderColorTarget0=FrontMap; RenderDepthStencilTarget=DepthMap; ClearSetColor=ClearColor; "
        "ClearSetDepth=ClearDepth; Clear=Color; Clear=Depth; Draw=Geometry;\"",
        &r);
    ASSERT_TRUE(r.effect) << formatGcc(r.diagnostics);
    ASSERT_TRUE(p.targets);
    ASSERT_EQ(p.targets->colorTargets.size(), 1u);
    EXPECT_EQ(p.targets->colorTargets[0].texture, 0u);
    EXPECT_EQ(p.targets->colorTargets[0].layer, -1);
    ASSERT_TRUE(p.targets->depthTarget);
    EXPECT_EQ(p.targets->depthTarget->texture, 4u);
    EXPECT_EQ(p.targets->clearColor, (std::array<float, 4>{0.1f, 0.2f, 0.3f, 0.0f}));
    EXPECT_EQ(p.targets->clearDepth, 0.5f);
    EXPECT_FALSE(p.targets->clearStencil);
}

TEST(Script, FacesFramebufferAndConcatenatedStrings) {
    PassDesc face = scriptPass("\"RenderColorTarget0=EnvCube[3];\"");
    ASSERT_TRUE(face.targets);
    EXPECT_EQ(face.targets->colorTargets.at(0).texture, 2u);
    EXPECT_EQ(face.targets->colorTargets.at(0).layer, 3);
    PassDesc host = scriptPass("\"RenderColorTarget0=;\" \"Draw=Buffer;\"");
    ASSERT_TRUE(host.targets);
    EXPECT_TRUE(host.targets->colorTargets.empty());
    EXPECT_FALSE(host.targets->depthTarget);
    PassDesc none = scriptPass("\"Draw=Geometry;\"");
    EXPECT_FALSE(none.targets);
}

TEST(Script, Errors) {
    LoadResult r;
    scriptPass("\"RenderColorTarget0=FrontMp;\"", &r);
    EXPECT_NE(test::firstError(r).find("unknown render target 'FrontMp' in Script; did you mean 'FrontMap'?"), std::string::npos)
        << test::firstError(r);
    scriptPass("\"RenderColorTarget0=DepthMap;\"", &r);
    EXPECT_NE(test::firstError(r).find("'DepthMap' is not declared as a colour target"), std::string::npos) << test::firstError(r);
    scriptPass("\"RenderColorTarget0=EnvCube[6];\"", &r);
    EXPECT_NE(test::firstError(r).find("layer 6 of 'EnvCube' does not exist"), std::string::npos) << test::firstError(r);
    scriptPass("\"ClearSetColour=ClearColor;\"", &r);
    EXPECT_NE(test::firstError(r).find("unknown Script command 'ClearSetColour'; did you mean 'ClearSetColor'?"),
              std::string::npos)
        << test::firstError(r);
    scriptPass("\"ClearSetColor=NoSuch; Clear=Color;\"", &r);
    EXPECT_NE(test::firstError(r).find("unknown parameter 'NoSuch' in Script"), std::string::npos) << test::firstError(r);
}

// --- SAS technique Scripts, pass Draw= and STANDARDSGLOBAL --------------------------------

const char* kQuadPasses =
    "float Loops = 3;\nint Index;\n"
    "technique Post < string Script = SCRIPT; > {\n"
    "  pass Bright < string Script = \"RenderColorTarget0=HalfMap; Draw=Buffer;\"; > { VertexShader = compile vs_3_0 VS(); PixelShader = compile ps_3_0 PS(); }\n"
    "  pass Blur < string Script = \"Clear=Color; Draw=Buffer;\"; > { VertexShader = compile vs_3_0 VS(); PixelShader = compile ps_3_0 PS(); }\n"
    "  pass Cleared < string Script = \"RenderColorTarget0=; Clear=Color;\"; > { VertexShader = compile vs_3_0 VS(); PixelShader = compile ps_3_0 PS(); }\n"
    "  pass Plain { VertexShader = compile vs_3_0 VS(); PixelShader = compile ps_3_0 PS(); }\n"
    "}\n";

LoadResult techniqueScript(const std::string& script, const std::string& extra = "") {
    std::string text = std::string(kTargets) + extra + kQuadPasses;
    text.replace(text.find("SCRIPT"), 6, script);
    return test::parseFx(text);
}

TEST(Script, TechniqueScriptsBecomeSteps) {
    LoadResult r = techniqueScript(
        "\"RenderColorTarget0=FrontMap; RenderDepthStencilTarget=DepthMap; ClearSetColor=ClearColor; Clear=Color; "
        "ScriptExternal=color; LoopByCount=Loops; LoopGetIndex=Index; Pass=Bright; Pass=Blur; LoopEnd=; "
        "RenderColorTarget0=; Pass=Plain;\"");
    ASSERT_TRUE(r.effect) << formatGcc(r.diagnostics);
    const TechniqueDesc& t = r.effect->techniques.at(0);
    using Op = ScriptStep::Op;
    const std::vector<Op> ops = {Op::ColorTarget, Op::DepthTarget, Op::Clear, Op::DrawScene, Op::LoopByCount, Op::LoopGetIndex,
                                 Op::RunPass, Op::RunPass, Op::LoopEnd, Op::ColorTarget, Op::RunPass};
    ASSERT_EQ(t.script.size(), ops.size());
    for (size_t i = 0; i < ops.size(); ++i) EXPECT_EQ(t.script[i].op, ops[i]) << "step " << i;
    EXPECT_EQ(t.script[0].target->texture, 0u);
    EXPECT_EQ(t.script[2].clearColor, (std::array<float, 4>{0.1f, 0.2f, 0.3f, 0.0f}));
    EXPECT_EQ(t.script[4].count, 3u);
    EXPECT_EQ(r.effect->parameters[t.script[5].parameter].name, "Index");
    EXPECT_EQ(t.script[6].pass, 0u);
    EXPECT_EQ(t.script[7].pass, 1u);
    EXPECT_FALSE(t.script[9].target) << "RenderColorTarget0= is the host's framebuffer";
    EXPECT_EQ(t.script[10].pass, 3u);
    EXPECT_EQ(describeScriptStep(*r.effect, t, t.script[4]), "LoopByCount=Loops (3)");
    EXPECT_EQ(describeScriptStep(*r.effect, t, t.script[6]), "Pass=Bright");
}

TEST(Script, PassesDrawWhatTheirScriptSays) {
    LoadResult r = techniqueScript("\"Pass=Bright;\"");
    ASSERT_TRUE(r.effect) << formatGcc(r.diagnostics);
    const auto& passes = r.effect->techniques.at(0).passes;
    EXPECT_EQ(passes[0].draw, PassDraw::Buffer);
    EXPECT_EQ(passes[1].draw, PassDraw::Buffer);
    EXPECT_TRUE(passes[1].targets->keepCurrentTargets) << "only a clear: it draws where the technique's targets are";
    EXPECT_EQ(passes[2].draw, PassDraw::Nothing) << "a Script without Draw= clears only";
    EXPECT_FALSE(passes[2].targets->keepCurrentTargets);
    EXPECT_EQ(passes[3].draw, PassDraw::Geometry) << "no Script: Draw=Geometry";
}

TEST(Script, TechniqueScriptErrorsPointAtTheAnnotation) {
    LoadResult r = techniqueScript("\"Pass=Brigth;\"");
    EXPECT_NE(test::firstError(r).find("technique 'Post' has no pass 'Brigth' (Script Pass=); did you mean 'Bright'?"),
              std::string::npos) << test::firstError(r);
    EXPECT_NE(test::firstError(r).find(":12:"), std::string::npos) << "at the technique's Script line: " << test::firstError(r);
    r = techniqueScript("\"LoopByCount=3; Pass=Bright;\"");
    EXPECT_NE(test::firstError(r).find("1 LoopByCount without LoopEnd"), std::string::npos) << test::firstError(r);
    r = techniqueScript("\"LoopEnd=; Pass=Bright;\"");
    EXPECT_NE(test::firstError(r).find("LoopEnd without a LoopByCount"), std::string::npos) << test::firstError(r);
    r = techniqueScript("\"LoopByCount=100000; Pass=Bright; LoopEnd=;\"");
    EXPECT_NE(test::firstError(r).find("out of range"), std::string::npos) << test::firstError(r);
    r = techniqueScript("\"LoopByCount=Loopz; LoopEnd=;\"");
    EXPECT_NE(test::firstError(r).find("did you mean 'Loops'?"), std::string::npos) << test::firstError(r);
    r = techniqueScript("\"Draw=Buffer;\"");
    EXPECT_NE(test::firstError(r).find("Draw= belongs in a pass's Script"), std::string::npos) << test::firstError(r);
}

TEST(Script, StandardsGlobalNamesClassOrderAndTechnique) {
    const std::string global =
        "float Script : STANDARDSGLOBAL < string ScriptClass = \"scene\"; string ScriptOrder = \"postprocess\"; "
        "string Script = \"Technique=?Missing:Post;\"; > = 0.8;\n";
    LoadResult r = techniqueScript("\"Pass=Bright;\"", global);
    ASSERT_TRUE(r.effect) << formatGcc(r.diagnostics);
    ASSERT_TRUE(r.effect->sas);
    EXPECT_EQ(r.effect->sas->scriptClass, ScriptClass::Scene);
    EXPECT_EQ(r.effect->sas->scriptOrder, ScriptOrder::PostProcess);
    EXPECT_EQ(r.effect->sas->technique, 0u) << "the first of ?Missing:Post that exists";
    EXPECT_FALSE(test::parseOk(kTargets).sas) << "no STANDARDSGLOBAL, no SAS block";
}

}  // namespace
}  // namespace fxrt
