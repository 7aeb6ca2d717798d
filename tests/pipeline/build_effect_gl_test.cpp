// The pipeline with GL: buildEffect with a device ends with a gl::Effect, and the stage
// functions a split host (the reloader, then the render thread) calls give the same effect.
#include "fxrt/pipeline/build_effect.h"

#include <gtest/gtest.h>

#include "../gl/gl_test_support.h"
#include "pipeline_effects.h"

namespace fxrt {
namespace {

class BuildEffectGl : public test::GlTest {};

TEST_F(BuildEffectGl, WithADeviceItEndsWithARunnableGlEffect) {
    MemoryFileSystem files;
    files.set("fx/red.fx", test::kRedEffect);
    BuildOptions options;
    options.load.fileSystem = &files;
    options.gpu.shareLinkedPrograms = false;  // link here, whatever other tests left on the device
    BuildResult r = buildEffect("fx/red.fx", options, &device());
    ASSERT_TRUE(r.succeeded()) << formatGcc(r.diagnostics);
    ASSERT_TRUE(r.effect);
    EXPECT_EQ(r.compiled(), &r.effect->compiled()) << "the compiled effect is not kept twice";
    EXPECT_EQ(r.programsLinked, 1u);
    ASSERT_EQ(r.effect->techniqueCount(), 1u);
    EXPECT_TRUE(r.effect->technique(0).runnable());
}

TEST_F(BuildEffectGl, TheStagesRunApartBuildTheSameEffect) {
    MemoryFileSystem files;
    files.set("fx/red.fx", test::kRedEffect);
    BuildOptions options;
    options.load.fileSystem = &files;
    BuildResult whole = buildEffect("fx/red.fx", options, &device());
    ASSERT_TRUE(whole.succeeded()) << formatGcc(whole.diagnostics);

    LoadResult loaded = loadStage("fx/red.fx", options);
    ASSERT_TRUE(loaded.effect);
    CompileResult compiled = compileStage(*loaded.effect, options);
    ASSERT_TRUE(compiled.effect);
    gl::EffectResult created = createStage(device(), *compiled.effect, options);
    ASSERT_TRUE(created.effect) << formatGcc(created.diagnostics);
    EXPECT_TRUE(created.diagnostics.empty()) << formatGcc(created.diagnostics);
    EXPECT_EQ(created.effect->programKeys(), whole.effect->programKeys()) << "same GLSL, same bindings";
    EXPECT_EQ(created.programsReused, 1u) << "the second effect shares the first one's program";
}

}  // namespace
}  // namespace fxrt
