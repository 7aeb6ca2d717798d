// Context creation: OSMesa must give GL 4.5 core; EGL surfaceless/device must too, or the
// test skips with the reason createHeadlessContext returned.
#include "fxrt/context/egl_context.h"

#include "gl_test_support.h"

namespace fxrt::test {
namespace {

TEST_F(GlTest, OsMesaContextIsGl45Core) {
    ASSERT_EQ(s_context->kind(), ContextKind::OSMesa);
    EXPECT_TRUE(s_context->hasDefaultFramebuffer());
    EXPECT_EQ(s_context->width(), kSize);
    const std::string renderer = s_context->renderer();
    EXPECT_NE(renderer.find("4.5"), std::string::npos) << renderer;
    GLint profile = 0;
    glf().GetIntegerv(GL_CONTEXT_PROFILE_MASK, &profile);
    EXPECT_TRUE(profile & GL_CONTEXT_CORE_PROFILE_BIT) << "not a core profile: " << renderer;
}

TEST(GlContext, EglSurfacelessContextRendersIntoAHostTarget) {
    auto r = createHeadlessContext(ContextKind::EGL, 32, 32);
    if (!r.context) GTEST_SKIP() << "EGL unavailable: " << formatAll(r.diagnostics);
    EXPECT_EQ(r.context->kind(), ContextKind::EGL);
    EXPECT_FALSE(r.context->hasDefaultFramebuffer());
    auto d = gl::Device::create([&](const char* n) { return r.context->getProcAddress(n); });
    ASSERT_TRUE(d.device) << formatAll(d.diagnostics);
    gl::HostTarget target = gl::HostTarget::create(*d.device, 32, 32);
    const float color[4] = {0.0f, 1.0f, 0.0f, 1.0f};
    d.device->functions().ClearNamedFramebufferfv(target.framebuffer(), GL_COLOR, 0, color);
    const auto pixels = target.readRgba8();
    ASSERT_EQ(pixels.size(), size_t(32 * 32 * 4));
    EXPECT_EQ(pixels[1], 255) << "clear colour did not reach the EGL context's target";
    EXPECT_EQ(pixels[0], 0);
}

TEST(GlContext, WindowKindIsRejectedByTheHeadlessFactory) {
    auto r = createHeadlessContext(ContextKind::Window, 8, 8);
    EXPECT_FALSE(r.context);
    ASSERT_TRUE(r.diagnostics.hasErrors());
    EXPECT_NE(r.diagnostics.items()[0].message.find("createGlfwWindowContext"), std::string::npos);
}

}  // namespace
}  // namespace fxrt::test
