// Context creation: OSMesa must give GL 4.5 core; EGL surfaceless/device must too, or the
// test skips with the reason createHeadlessContext returned.
#include "fxrt/context/egl_context.h"

#include "gl_test_support.h"

namespace fxrt::test {
namespace {

// (With FXRT_TEST_CONTEXT=egl the suite's context is EGL surfaceless: no default framebuffer.)
TEST_F(GlTest, OsMesaContextIsGl45Core) {
    ASSERT_EQ(s_context->kind(), testContextKind());
    if (testContextKind() == ContextKind::OSMesa) {
        EXPECT_TRUE(s_context->hasDefaultFramebuffer());
        EXPECT_EQ(s_context->width(), kSize);
    }
    const std::string renderer = s_context->renderer();
    GLint major = 0, minor = 0;
    glf().GetIntegerv(GL_MAJOR_VERSION, &major);
    glf().GetIntegerv(GL_MINOR_VERSION, &minor);
    EXPECT_GE(major * 10 + minor, 45) << renderer;
    GLint profile = 0;
    glf().GetIntegerv(GL_CONTEXT_PROFILE_MASK, &profile);
    EXPECT_TRUE(profile & GL_CONTEXT_CORE_PROFILE_BIT) << "not a core profile: " << renderer;
}

TEST(GlContext, EglSurfacelessContextRendersIntoAHostTarget) {
    auto r = createHeadlessContext(ContextKind::EGL, 32, 32);
    if (!r.context) GTEST_SKIP() << "EGL unavailable: " << formatGcc(r.diagnostics);
    EXPECT_EQ(r.context->kind(), ContextKind::EGL);
    EXPECT_FALSE(r.context->hasDefaultFramebuffer());
    auto d = gl::Device::create([&](const char* n) { return r.context->getProcAddress(n); });
    ASSERT_TRUE(d.device) << formatGcc(d.diagnostics);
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

#include "fxrt/context/glfw_window_context.h"

namespace fxrt::test {
namespace {

// The window shows the runtime's top row at the top: present() flips once. Needs a
// display: CTest runs it under `xvfb-run -a` (tests/gl/CMakeLists.txt), so it always runs
// there; run by hand without DISPLAY it skips. With a display, no window is a failure.
TEST(GlContext, WindowPresentFlipsOnce) {
    if (!std::getenv("DISPLAY")) GTEST_SKIP() << "no DISPLAY (run under xvfb-run -a to test the window context)";
    auto r = createGlfwWindowContext("fxrt test", 32, 32, false);
    ASSERT_TRUE(r.context) << "DISPLAY=" << std::getenv("DISPLAY") << " but no GLFW window context: "
                           << formatGcc(r.diagnostics);
    auto* window = static_cast<GlfwWindowContext*>(r.context.get());
    auto d = gl::Device::create([&](const char* n) { return window->getProcAddress(n); });
    ASSERT_TRUE(d.device) << formatGcc(d.diagnostics);
    const gl::Functions& gl = d.device->functions();
    // (Declared after the device: destroyed before it, as the runtime requires.)
    gl::HostTarget frame = gl::HostTarget::create(*d.device, 32, 32);
    // Runtime image: row 0 (the top) red, every other row blue.
    std::vector<uint8_t> pixels(32 * 32 * 4);
    for (size_t i = 0; i < 32 * 32; ++i) {
        const bool top = i < 32;
        pixels[i * 4 + 0] = top ? 255 : 0;
        pixels[i * 4 + 2] = top ? 0 : 255;
        pixels[i * 4 + 3] = 255;
    }
    gl.TextureSubImage2D(frame.colorTexture(), 0, 0, 0, 32, 32, GL_RGBA, GL_UNSIGNED_BYTE, pixels.data());
    d.device->presentToDefaultFramebuffer(frame, window->width(), window->height());
    // Framebuffer 0 has GL's bottom-left origin: the top of the window is its last row.
    d.device->state().bindReadFramebuffer(0);
    uint8_t top[4] = {0, 0, 0, 0}, bottom[4] = {0, 0, 0, 0};
    gl.ReadPixels(4, GLint(window->height()) - 1, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, top);
    gl.ReadPixels(4, 0, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, bottom);
    EXPECT_EQ(top[0], 255) << "the runtime's top row is not at the top of the window";
    EXPECT_EQ(bottom[2], 255);
}

}  // namespace
}  // namespace fxrt::test
