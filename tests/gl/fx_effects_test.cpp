// The shipped effects (effects/*.fx) through the real pipeline: loadEffectFile ->
// compileEffect -> gl::Effect::create. Every shipped technique must be runnable (a shipped
// technique GL cannot run is a failure, not a skip), link on GL with no diagnostic, and
// every pass of it must apply.
#include <filesystem>

#include "fxrt/parse/load_effect.h"

#include "gl_test_support.h"

namespace fxrt::test {
namespace {

TEST_F(GlTest, ShippedEffectsLinkAndApply) {
    const std::filesystem::path dir = FXRT_SOURCE_DIR "/effects";
    ASSERT_TRUE(std::filesystem::exists(dir));
    gl::HostTarget host = gl::HostTarget::create(device(), kSize, kSize);
    gl::FrameContext frame;
    frame.target = &host;
    int effects = 0, passes = 0;
    for (const auto& entry : std::filesystem::directory_iterator(dir)) {
        if (entry.path().extension() != ".fx") continue;
        SCOPED_TRACE(entry.path().string());
        LoadResult loaded = loadEffectFile(entry.path().string());
        ASSERT_TRUE(loaded.effect) << formatGcc(loaded.diagnostics);
        CompileResult compiled = compileEffect(*loaded.effect);
        ASSERT_TRUE(compiled.effect) << formatGcc(compiled.diagnostics);
        gl::EffectResult r = gl::Effect::create(device(), *compiled.effect);
        ASSERT_TRUE(r.effect);
        EXPECT_FALSE(r.diagnostics.hasErrors()) << formatGcc(r.diagnostics);
        ++effects;
        for (uint32_t t = 0; t < r.effect->techniqueCount(); ++t) {
            gl::Technique& tech = r.effect->technique(t);
            const bool compiledRunnable = compiled.effect->techniques[t].runnable;
            EXPECT_TRUE(compiledRunnable) << "shipped technique " << tech.name() << " is not runnable: "
                                          << formatGcc(compiled.diagnostics);
            if (!compiledRunnable) continue;
            EXPECT_TRUE(tech.runnable()) << "technique " << tech.name() << " compiled but does not run on GL";
            for (uint32_t p = 0; p < tech.passCount(); ++p, ++passes)
                EXPECT_TRUE(tech.pass(p).apply(frame)) << tech.name() << "/" << tech.pass(p).name() << ": "
                                                       << formatGcc(r.effect->diagnostics());
        }
    }
    EXPECT_GE(effects, 1);
    EXPECT_GE(passes, 1);
}

}  // namespace
}  // namespace fxrt::test
