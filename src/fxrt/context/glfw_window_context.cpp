#include "fxrt/context/glfw_window_context.h"

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>

#include "fxrt/context/context_util.h"
#include "fxrt/gl/device.h"
#include "fxrt/gl/host_target.h"

namespace fxrt {

GlfwWindowContext::~GlfwWindowContext() {
    if (m_window) glfwDestroyWindow(m_window);
    // glfwTerminate is left to the process (terminateGlfwAtExit): other windows may still exist.
}

bool GlfwWindowContext::makeCurrent() {
    glfwMakeContextCurrent(m_window);
    return glfwGetCurrentContext() == m_window;
}

GlProc GlfwWindowContext::getProcAddress(const char* name) const {
    return reinterpret_cast<GlProc>(glfwGetProcAddress(name));
}

uint32_t GlfwWindowContext::width() const {
    int w = 0, h = 0;
    glfwGetFramebufferSize(m_window, &w, &h);
    return uint32_t(w);
}

uint32_t GlfwWindowContext::height() const {
    int w = 0, h = 0;
    glfwGetFramebufferSize(m_window, &w, &h);
    return uint32_t(h);
}

void GlfwWindowContext::swapBuffers() { glfwSwapBuffers(m_window); }

std::string GlfwWindowContext::renderer() const { return detail::rendererString(*this); }

ContextResult GlfwWindowContext::createSharedContext() {
    ContextResult result;
    glfwDefaultWindowHints();
    glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 4);
    glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 5);
    glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
    glfwWindowHint(GLFW_OPENGL_FORWARD_COMPAT, GLFW_TRUE);
    glfwWindowHint(GLFW_VISIBLE, GLFW_FALSE);
    GLFWwindow* window = glfwCreateWindow(1, 1, "fxrt shared", nullptr, m_window);
    glfwDefaultWindowHints();
    if (!window) {
        const char* why = nullptr;
        glfwGetError(&why);
        result.diagnostics.error({}, std::string("GLFW: cannot create a hidden window sharing the render context's objects: ") +
                                         (why ? why : "unknown"));
        return result;
    }
    std::unique_ptr<GlfwWindowContext> context(new GlfwWindowContext());
    context->m_window = window;
    result.context = std::move(context);
    return result;
}

void GlfwWindowContext::releaseCurrent() {
    if (glfwGetCurrentContext() == m_window) glfwMakeContextCurrent(nullptr);
}

bool GlfwWindowContext::shouldClose() const { return glfwWindowShouldClose(m_window) != 0; }

void GlfwWindowContext::present(gl::Device& device, const gl::HostTarget& frame) {
    device.presentToDefaultFramebuffer(frame, width(), height());
    swapBuffers();
}

ContextResult createGlfwWindowContext(const std::string& title, uint32_t width, uint32_t height, bool visible) {
    ContextResult result;
    if (!glfwInit()) {
        const char* why = nullptr;
        glfwGetError(&why);
        result.diagnostics.error({}, std::string("GLFW: glfwInit failed (no display? run under `xvfb-run -a`): ") +
                                         (why ? why : "unknown"));
        return result;
    }
    glfwDefaultWindowHints();
    glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 4);
    glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 5);
    glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
    glfwWindowHint(GLFW_OPENGL_FORWARD_COMPAT, GLFW_TRUE);
    glfwWindowHint(GLFW_VISIBLE, visible ? GLFW_TRUE : GLFW_FALSE);
    GLFWwindow* window = glfwCreateWindow(int(width), int(height), title.c_str(), nullptr, nullptr);
    if (!window) {
        const char* why = nullptr;
        glfwGetError(&why);
        result.diagnostics.error({}, std::string("GLFW: cannot create a GL 4.5 core window: ") + (why ? why : "unknown"));
        return result;
    }
    std::unique_ptr<GlfwWindowContext> context(new GlfwWindowContext());
    context->m_window = window;
    context->makeCurrent();
    result.context = std::move(context);
    return result;
}

void terminateGlfwAtExit() {
    detail::pinLoadedLibraries();
    glfwTerminate();
}

}  // namespace fxrt
