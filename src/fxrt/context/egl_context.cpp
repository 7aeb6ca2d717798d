#include "fxrt/context/egl_context.h"

#include <EGL/egl.h>
#include <EGL/eglext.h>


#include <cstdio>
#include <cstring>

#include "fxrt/context/context_util.h"

namespace fxrt {
namespace {

const EGLint kContextAttribs[] = {EGL_CONTEXT_MAJOR_VERSION, 4, EGL_CONTEXT_MINOR_VERSION, 5,
                                  EGL_CONTEXT_OPENGL_PROFILE_MASK, EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT, EGL_NONE};

class EglContext final : public GraphicsContext {
public:
    EglContext(EGLDisplay display, EGLConfig config, EGLContext context, uint32_t width, uint32_t height,
               std::string platform, bool ownsDisplay)
        : m_display(display), m_config(config), m_context(context), m_width(width), m_height(height),
          m_platform(std::move(platform)), m_ownsDisplay(ownsDisplay) {}
    ~EglContext() override {
        releaseCurrent();  // never the context another object made current on this thread
        eglDestroyContext(m_display, m_context);
        // A shared context leaves the display to the context it shares with. The thread's EGL
        // state (Mesa's and glvnd's) goes back with its last context, not while this thread
        // still has another one current.
        if (m_ownsDisplay) eglTerminate(m_display);
        if (eglGetCurrentContext() == EGL_NO_CONTEXT) eglReleaseThread();
    }
    ContextResult createSharedContext() override {
        ContextResult result;
        EGLContext ctx = eglCreateContext(m_display, m_config, m_context, kContextAttribs);
        if (ctx == EGL_NO_CONTEXT) {
            char code[16];
            std::snprintf(code, sizeof code, "0x%X", unsigned(eglGetError()));
            result.diagnostics.error({}, std::string("EGL: eglCreateContext refused a context sharing objects with the "
                                                     "render context (EGL error ") + code + ")");
            return result;
        }
        result.context = std::make_unique<EglContext>(m_display, m_config, ctx, 4, 4, m_platform, false);
        return result;
    }
    void releaseCurrent() override {
        if (eglGetCurrentContext() == m_context) eglMakeCurrent(m_display, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
    }

    ContextKind kind() const override { return ContextKind::EGL; }
    bool makeCurrent() override {
        return eglMakeCurrent(m_display, EGL_NO_SURFACE, EGL_NO_SURFACE, m_context) == EGL_TRUE;
    }
    GlProc getProcAddress(const char* name) const override {
        return reinterpret_cast<GlProc>(eglGetProcAddress(name));
    }
    uint32_t width() const override { return m_width; }
    uint32_t height() const override { return m_height; }
    bool hasDefaultFramebuffer() const override { return false; }
    void swapBuffers() override {
        if (auto finish = reinterpret_cast<void (*)()>(getProcAddress("glFinish"))) finish();
    }
    std::string renderer() const override { return detail::rendererString(*this) + " | EGL " + m_platform; }

private:
    EGLDisplay m_display;
    EGLConfig m_config;
    EGLContext m_context;
    uint32_t m_width, m_height;
    std::string m_platform;
    bool m_ownsDisplay;
};

bool hasExtension(const char* list, const char* name) {
    if (!list) return false;
    size_t n = std::strlen(name);
    for (const char* p = list; (p = std::strstr(p, name)); p += n)
        if ((p == list || p[-1] == ' ') && (p[n] == ' ' || p[n] == '\0')) return true;
    return false;
}

}  // namespace

ContextResult createEglContext(uint32_t width, uint32_t height) {
    ContextResult result;
    const char* clientExtensions = eglQueryString(EGL_NO_DISPLAY, EGL_EXTENSIONS);
    auto getPlatformDisplay = reinterpret_cast<PFNEGLGETPLATFORMDISPLAYEXTPROC>(eglGetProcAddress("eglGetPlatformDisplayEXT"));
    if (!clientExtensions || !getPlatformDisplay) {
        result.diagnostics.error({}, "EGL: no client extensions / eglGetPlatformDisplayEXT (EGL_EXT_platform_base missing)");
        return result;
    }
    EGLDisplay display = EGL_NO_DISPLAY;
    std::string platform;
    if (hasExtension(clientExtensions, "EGL_MESA_platform_surfaceless")) {
        display = getPlatformDisplay(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr);
        platform = "surfaceless";
    }
    if (display == EGL_NO_DISPLAY && hasExtension(clientExtensions, "EGL_EXT_platform_device")) {
        auto queryDevices = reinterpret_cast<PFNEGLQUERYDEVICESEXTPROC>(eglGetProcAddress("eglQueryDevicesEXT"));
        EGLDeviceEXT devices[8];
        EGLint count = 0;
        if (queryDevices && queryDevices(8, devices, &count) && count > 0) {
            display = getPlatformDisplay(EGL_PLATFORM_DEVICE_EXT, devices[0], nullptr);
            platform = "device";
        }
    }
    if (display == EGL_NO_DISPLAY) {
        result.diagnostics.error({}, std::string("EGL: neither EGL_MESA_platform_surfaceless nor EGL_EXT_platform_device "
                                                 "gave a display (client extensions: ") + clientExtensions + ")");
        return result;
    }
    EGLint major = 0, minor = 0;
    if (!eglInitialize(display, &major, &minor)) {
        result.diagnostics.error({}, "EGL: eglInitialize failed on the " + platform + " platform");
        return result;
    }
    // Mesa's EGL unloads its driver at the last eglTerminate; pinned, a later context does not
    // load it again (context_util.h says why leak checks need it too).
    detail::pinLoadedLibraries();
    const char* displayExtensions = eglQueryString(display, EGL_EXTENSIONS);
    if (!hasExtension(displayExtensions, "EGL_KHR_surfaceless_context")) {
        eglTerminate(display);
        result.diagnostics.error({}, "EGL: EGL_KHR_surfaceless_context missing on the " + platform + " display");
        return result;
    }
    if (!eglBindAPI(EGL_OPENGL_API)) {
        eglTerminate(display);
        result.diagnostics.error({}, "EGL: eglBindAPI(EGL_OPENGL_API) failed (desktop GL not available)");
        return result;
    }
    EGLConfig config = nullptr;
    const EGLint configAttribs[] = {EGL_SURFACE_TYPE, 0, EGL_RENDERABLE_TYPE, EGL_OPENGL_BIT, EGL_NONE};
    EGLint numConfigs = 0;
    if (!eglChooseConfig(display, configAttribs, &config, 1, &numConfigs) || numConfigs == 0) {
        if (!hasExtension(displayExtensions, "EGL_KHR_no_config_context")) {
            eglTerminate(display);
            result.diagnostics.error({}, "EGL: no OpenGL config and no EGL_KHR_no_config_context");
            return result;
        }
        config = nullptr;  // EGL_NO_CONFIG_KHR
    }
    EGLContext ctx = eglCreateContext(display, config, EGL_NO_CONTEXT, kContextAttribs);
    if (ctx == EGL_NO_CONTEXT) {
        eglTerminate(display);
        result.diagnostics.error({}, "EGL: eglCreateContext failed for GL 4.5 core on the " + platform + " platform");
        return result;
    }
    auto context = std::make_unique<EglContext>(display, config, ctx, width, height, platform, true);
    if (!context->makeCurrent()) {
        result.diagnostics.error({}, "EGL: eglMakeCurrent(EGL_NO_SURFACE) failed");
        return result;
    }
    if (detail::currentGlVersion(*context) < 45) {
        result.diagnostics.error({}, "EGL: context is not GL 4.5 (" + context->renderer() + ")");
        return result;
    }
    result.context = std::move(context);
    return result;
}

}  // namespace fxrt
