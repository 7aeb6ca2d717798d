// fxrt context: a GLFW window with a GL 4.5 core context (for the sample browser).
//
// The runtime renders with an upper-left origin (glClipControl), so its images are stored
// top row first; shown directly in a window they would be upside down. present() therefore
// copies a gl::HostTarget to the window with exactly one vertical flip, then swaps. Kept in
// its own file so headless users never touch GLFW or need a display.
#pragma once

#include <string>

#include "fxrt/context/graphics_context.h"

struct GLFWwindow;

namespace fxrt {
namespace gl { class Device; class HostTarget; }

class GlfwWindowContext final : public GraphicsContext {
public:
    ~GlfwWindowContext() override;

    ContextKind kind() const override { return ContextKind::Window; }
    bool makeCurrent() override;
    GlProc getProcAddress(const char* name) const override;
    uint32_t width() const override;  // framebuffer size in pixels (changes on resize)
    uint32_t height() const override;
    bool hasDefaultFramebuffer() const override { return true; }
    void swapBuffers() override;
    std::string renderer() const override;
    // A hidden 1x1 window sharing this one's objects; GLFW creates windows only on the main
    // thread, so call it there (the worker then makes it current on its own thread).
    ContextResult createSharedContext() override;
    void releaseCurrent() override;

    GLFWwindow* window() const { return m_window; }
    bool shouldClose() const;
    // Copies `frame` (rendered top row first) to the window flipped once, then swaps.
    void present(gl::Device& device, const gl::HostTarget& frame);

private:
    friend ContextResult createGlfwWindowContext(const std::string& title, uint32_t width, uint32_t height, bool visible);
    GlfwWindowContext() = default;
    GLFWwindow* m_window = nullptr;
};

// Needs a display (use `xvfb-run -a` when there is none); the diagnostic says so on failure.
ContextResult createGlfwWindowContext(const std::string& title, uint32_t width, uint32_t height, bool visible = true);

// Ends GLFW for a process that is about to exit, after its last window is destroyed. Closing
// the display makes Mesa destroy its screens, which joins their rasterizer and shader-cache
// threads, so the process exits with one thread (LeakSanitizer's exit-time check stops every
// thread, and has crashed on threads that were still running). Mesa's driver stays loaded
// (detail::pinLoadedLibraries), so what it keeps for the process is not reported as leaks.
void terminateGlfwAtExit();

}  // namespace fxrt
