// The pipeline without GL: each stage's failure stops the build there with its diagnostic
// at the user's file:line, and the one BuildOptions value reaches every stage.
#include "fxrt/pipeline/build_effect.h"

#include <gtest/gtest.h>

#include "pipeline_effects.h"

namespace fxrt {
namespace {

const Diagnostic* firstError(const BuildResult& r) {
    for (const Diagnostic& d : r.diagnostics.items())
        if (d.severity == Severity::Error) return &d;
    return nullptr;
}

BuildOptions inMemory(MemoryFileSystem& files) {
    BuildOptions options;
    options.load.fileSystem = &files;
    return options;
}

TEST(BuildEffect, WithoutADeviceItEndsWithTheCompiledEffect) {
    MemoryFileSystem files;
    files.set("fx/red.fx", test::kRedEffect);
    const BuildResult r = buildEffect("fx/red.fx", inMemory(files));
    EXPECT_TRUE(r.succeeded()) << formatGcc(r.diagnostics);
    ASSERT_NE(r.compiled(), nullptr);
    ASSERT_NE(r.model(), nullptr);
    EXPECT_EQ(r.model(), &r.compiled()->desc) << "the model is not kept twice";
    EXPECT_FALSE(r.effect);
    EXPECT_GT(r.compileStats.shadersCompiled, 0u);
    ASSERT_EQ(r.compiled()->techniques.size(), 1u);
    EXPECT_TRUE(r.compiled()->techniques[0].runnable);
}

// The front ends read the profile once; the compiler takes the typed value.
TEST(BuildEffect, TheFrontEndResolvesEachShadersProfile) {
    MemoryFileSystem files;
    files.set("fx/red.fx", test::kRedEffect);
    const BuildResult r = buildEffect("fx/red.fx", inMemory(files));
    ASSERT_NE(r.model(), nullptr) << formatGcc(r.diagnostics);
    const PassDesc& pass = r.model()->techniques.at(0).passes.at(0);
    EXPECT_EQ(pass.shader(ShaderStage::Vertex)->resolvedProfile, (ShaderProfile{ShaderStage::Vertex, 3, true}));
    EXPECT_EQ(pass.shader(ShaderStage::Pixel)->resolvedProfile, (ShaderProfile{ShaderStage::Pixel, 3, true}));
}

TEST(BuildEffect, ALoadErrorStopsAtLoadAtItsLine) {
    MemoryFileSystem files;
    files.set("fx/bad.fx", "float4 Color = {1, 0, 0, 1};\nfloat4 Broken = ;\n");
    const BuildResult r = buildEffect("fx/bad.fx", inMemory(files));
    ASSERT_EQ(r.failedAt, BuildStage::Load);
    EXPECT_EQ(r.compiled(), nullptr) << "nothing is compiled after a failed load";
    const Diagnostic* error = firstError(r);
    ASSERT_NE(error, nullptr);
    EXPECT_EQ(error->location.file, "fx/bad.fx");
    EXPECT_EQ(error->location.line, 2u) << formatGcc(*error);
    EXPECT_GT(error->location.column, 0u);
}

TEST(BuildEffect, AnHlslErrorStopsAtCompileAtTheUsersLine) {
    MemoryFileSystem files;
    files.set("fx/bad.fx", test::kHlslErrorOnLine3);
    const BuildResult r = buildEffect("fx/bad.fx", inMemory(files));
    ASSERT_EQ(r.failedAt, BuildStage::Compile);
    EXPECT_STREQ(buildStageName(*r.failedAt), "compile");
    ASSERT_NE(r.model(), nullptr) << "the loaded model stays for tools that show what failed";
    const Diagnostic* error = firstError(r);
    ASSERT_NE(error, nullptr);
    EXPECT_EQ(error->location.file, "fx/bad.fx") << formatGcc(*error);
    EXPECT_EQ(error->location.line, 3u) << formatGcc(*error);
}

TEST(BuildEffect, TheSandboxInTheOptionsReachesIncludeResolution) {
    MemoryFileSystem files;
    files.set("outside.fxh", "float4 Secret;\n");
    files.set("proj/fx/e.fx", std::string("#include \"../../outside.fxh\"\n") + test::kRedEffect);
    BuildOptions options = inMemory(files);
    options.load.root = "proj";
    const BuildResult refused = buildEffect("proj/fx/e.fx", options);
    ASSERT_EQ(refused.failedAt, BuildStage::Load);
    const Diagnostic* error = firstError(refused);
    ASSERT_NE(error, nullptr);
    EXPECT_NE(error->message.find("outside the sandbox root"), std::string::npos) << formatGcc(*error);
    EXPECT_EQ(error->location.line, 1u);

    options.load.allowPathsOutside = true;
    const BuildResult allowed = buildEffect("proj/fx/e.fx", options);
    EXPECT_TRUE(allowed.succeeded()) << formatGcc(allowed.diagnostics);
}

TEST(BuildEffect, TheGlStageGetsTheLoadersSandboxAndBudget) {
    BuildOptions options;
    options.load.root = "/projects/shaders";
    options.load.assetDirs = {"/projects/textures"};
    options.load.allowPathsOutside = true;
    options.load.limits.maxRenderTargetBytes = 4096;
    options.gpu.shareLinkedPrograms = false;
    // BuildOptions::gpu has no sandbox of its own (gl::EffectCreation): the loader's holds.
    const gl::EffectOptions effect = effectOptionsFor(options);
    EXPECT_EQ(effect.root, "/projects/shaders");
    EXPECT_EQ(effect.assetDirs, options.load.assetDirs);
    EXPECT_TRUE(effect.allowPathsOutside);
    EXPECT_EQ(effect.maxRenderTargetBytes, 4096u);
    EXPECT_FALSE(effect.shareLinkedPrograms) << "the GL-only choices are kept";
}

TEST(BuildEffect, StrictTurnsTheCompilersWarningsIntoErrors) {
    // A pass setting fixed-function texture stages cannot run on GL: a warning (the technique
    // is marked not runnable), an error when strict.
    MemoryFileSystem files;
    files.set("fx/old.fx", "float4 VS(float3 p : POSITION) : POSITION { return float4(p, 1); }\n"
                           "technique Old { pass P { VertexShader = compile vs_3_0 VS(); ColorOp[0] = SelectArg1; } }\n");
    BuildOptions options = inMemory(files);
    const BuildResult lenient = buildEffect("fx/old.fx", options);
    options.strict = true;
    const BuildResult strict = buildEffect("fx/old.fx", options);
    ASSERT_FALSE(lenient.diagnostics.empty());
    EXPECT_TRUE(lenient.succeeded()) << formatGcc(lenient.diagnostics);
    EXPECT_FALSE(lenient.diagnostics.hasErrors()) << formatGcc(lenient.diagnostics);
    EXPECT_TRUE(strict.diagnostics.hasErrors());
    EXPECT_EQ(strict.failedAt, BuildStage::Compile);
}

}  // namespace
}  // namespace fxrt
