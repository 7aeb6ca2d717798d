// The standard build (load + compile) the browser's reloader runs, on real effect files:
// dependencies include the includes it read, errors keep their file and line.
#include "fxrt/reload/effect_builder.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>

#include "save_patterns.h"

namespace fxrt {
namespace {

using test::TempDir;

std::string effectsDir() { return std::string(FXRT_SOURCE_DIR) + "/effects"; }

bool dependsOn(const BuildOutput& out, const std::string& file) {
    return std::any_of(out.dependencies.begin(), out.dependencies.end(), [&](const FileDependency& d) {
        return FileWatcher::normalize(d.path) == FileWatcher::normalize(file);
    });
}

TEST(EffectBuilder, BuildsAShippedEffectAndListsItsInclude) {
    TempDir dir;
    std::filesystem::create_directories(dir.file("include"));
    std::filesystem::copy_file(effectsDir() + "/basic_lit.fx", dir.file("basic_lit.fx"));
    std::filesystem::copy_file(effectsDir() + "/include/fxrt_common.fxh", dir.file("include/fxrt_common.fxh"));
    BuildOutput out = buildForReload(dir.file("basic_lit.fx"));
    ASSERT_TRUE(out.effect) << (out.diagnostics.empty() ? "" : formatGcc(out.diagnostics.items()[0]));
    EXPECT_FALSE(out.diagnostics.hasErrors());
    EXPECT_TRUE(dependsOn(out, dir.file("basic_lit.fx")));
    EXPECT_TRUE(dependsOn(out, dir.file("include/fxrt_common.fxh"))) << "the include must be watched";
    EXPECT_GT(out.compileMilliseconds, 0.0);
}

TEST(EffectBuilder, MissingIncludeIsAnErrorAndStillADependency) {
    TempDir dir;
    ASSERT_TRUE(test::writeFile(dir.file("a.fx"), "#include \"later.fxh\"\nfloat4 C = {1,0,0,1};\n"));
    BuildOutput out = buildForReload(dir.file("a.fx"));
    EXPECT_FALSE(out.effect);
    ASSERT_TRUE(out.diagnostics.hasErrors());
    EXPECT_EQ(out.diagnostics.items()[0].location.line, 1u);
    EXPECT_TRUE(dependsOn(out, dir.file("later.fxh"))) << "creating the missing include must trigger a reload";
}

// The reloader runs the same stages as every other host: same options, same shaders.
TEST(EffectBuilder, BuildsWhatThePipelineBuilds) {
    TempDir dir;
    std::filesystem::create_directories(dir.file("include"));
    std::filesystem::copy_file(effectsDir() + "/basic_lit.fx", dir.file("basic_lit.fx"));
    std::filesystem::copy_file(effectsDir() + "/include/fxrt_common.fxh", dir.file("include/fxrt_common.fxh"));
    BuildOptions options;
    options.load.defines = {"FXRT_TEST_DEFINE=1"};
    BuildOutput reloaded = buildForReload(dir.file("basic_lit.fx"), options);
    BuildResult built = buildEffect(dir.file("basic_lit.fx"), options);
    ASSERT_TRUE(reloaded.effect) << formatGcc(reloaded.diagnostics);
    ASSERT_TRUE(built.succeeded()) << formatGcc(built.diagnostics);
    ASSERT_EQ(reloaded.effect->shaders.size(), built.compiled()->shaders.size());
    for (size_t i = 0; i < built.compiled()->shaders.size(); ++i)
        EXPECT_EQ(reloaded.effect->shaders[i].glsl, built.compiled()->shaders[i].glsl) << "shader " << i;
    EXPECT_EQ(reloaded.diagnostics.items().size(), built.diagnostics.items().size());
}

// An in-place save caught between its truncate and its write is an empty file: it must not
// replace the effect being drawn.
TEST(EffectBuilder, AnEffectWithoutTechniquesIsAFailedBuild) {
    TempDir dir;
    for (const char* text : {"", "\n   \n", "float4 C = {1,0,0,1};\n"}) {
        ASSERT_TRUE(test::writeFile(dir.file("empty.fx"), text));
        BuildOutput out = buildForReload(dir.file("empty.fx"));
        EXPECT_FALSE(out.effect) << "'" << text << "'";
        ASSERT_TRUE(out.diagnostics.hasErrors());
        EXPECT_NE(out.diagnostics.items().back().message.find("no techniques"), std::string::npos);
        EXPECT_TRUE(dependsOn(out, dir.file("empty.fx"))) << "the rest of the save must still be seen";
    }
}

TEST(EffectBuilder, HlslErrorKeepsItsLine) {
    TempDir dir;
    ASSERT_TRUE(test::writeFile(dir.file("bad.fx"),
                                "float4 PS() : COLOR0\n{\n    return undeclaredThing;\n}\n"
                                "float4 VS(float3 p : POSITION) : POSITION { return float4(p, 1); }\n"
                                "technique T { pass P { VertexShader = compile vs_3_0 VS(); "
                                "PixelShader = compile ps_3_0 PS(); } }\n"));
    BuildOutput out = buildForReload(dir.file("bad.fx"));
    EXPECT_FALSE(out.effect);
    ASSERT_TRUE(out.diagnostics.hasErrors());
    bool atLine3 = false;
    for (const Diagnostic& d : out.diagnostics.items())
        if (d.severity == Severity::Error && d.location.line == 3) atLine3 = true;
    EXPECT_TRUE(atLine3) << formatGcc(out.diagnostics.items()[0]);
}

}  // namespace
}  // namespace fxrt
