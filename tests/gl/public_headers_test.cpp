// The effect API (gl/effect.h: effects, techniques, passes, parameters) does not bring the GL
// headers (glcorearb.h, 6,000 lines of macros) to a host that includes it; gl/device.h and
// gl/pipeline_state.h, which speak GL types, still do.
#include "fxrt/gl/effect.h"

#include <gtest/gtest.h>

namespace {

#if defined(__gl_glcorearb_h_) || defined(GL_VERSION_1_0)
constexpr bool kEffectHeaderIncludesGl = true;
#else
constexpr bool kEffectHeaderIncludesGl = false;
#endif

TEST(PublicHeaders, TheEffectApiIncludesNoGlHeader) {
    EXPECT_FALSE(kEffectHeaderIncludesGl) << "gl/effect.h (or a header it includes) includes GL/glcorearb.h";
}

}  // namespace
