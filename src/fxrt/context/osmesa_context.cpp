#include "fxrt/context/osmesa_context.h"

#include <GL/osmesa.h>
#include <dlfcn.h>

#include <vector>

#include "fxrt/context/context_util.h"

namespace fxrt {
namespace {

// libOSMesa is opened at run time (RTLD_LOCAL) instead of linked: programs that link
// fxrt_context (the window browser) do not load a second copy of Mesa unless they ask for
// an OSMesa context, and a missing library becomes a Diagnostic instead of a loader error.
struct OsMesaApi {
    decltype(&OSMesaCreateContextAttribs) createContextAttribs = nullptr;
    decltype(&OSMesaMakeCurrent) makeCurrent = nullptr;
    decltype(&OSMesaDestroyContext) destroyContext = nullptr;
    decltype(&OSMesaGetProcAddress) getProcAddress = nullptr;
    decltype(&OSMesaGetCurrentContext) getCurrentContext = nullptr;
    std::string error;
};

const OsMesaApi& osMesa() {
    static const OsMesaApi api = [] {
        OsMesaApi a;
        void* lib = nullptr;
        for (const char* name : {"libOSMesa.so.8", "libOSMesa.so.6", "libOSMesa.so"})
            if ((lib = dlopen(name, RTLD_NOW | RTLD_LOCAL))) break;
        if (!lib) {
            const char* why = dlerror();
            a.error = std::string("OSMesa: cannot load libOSMesa (install libosmesa6): ") + (why ? why : "");
            return a;
        }
        a.createContextAttribs = reinterpret_cast<decltype(a.createContextAttribs)>(dlsym(lib, "OSMesaCreateContextAttribs"));
        a.makeCurrent = reinterpret_cast<decltype(a.makeCurrent)>(dlsym(lib, "OSMesaMakeCurrent"));
        a.destroyContext = reinterpret_cast<decltype(a.destroyContext)>(dlsym(lib, "OSMesaDestroyContext"));
        a.getProcAddress = reinterpret_cast<decltype(a.getProcAddress)>(dlsym(lib, "OSMesaGetProcAddress"));
        a.getCurrentContext = reinterpret_cast<decltype(a.getCurrentContext)>(dlsym(lib, "OSMesaGetCurrentContext"));
        if (!a.createContextAttribs || !a.makeCurrent || !a.destroyContext || !a.getProcAddress)
            a.error = "OSMesa: libOSMesa lacks OSMesaCreateContextAttribs (Mesa >= 12 needed)";
        return a;
    }();
    return api;
}

class OsMesaContext final : public GraphicsContext {
public:
    OsMesaContext(OSMesaContext context, uint32_t width, uint32_t height)
        : m_context(context), m_width(width), m_height(height), m_buffer(size_t(width) * height * 4) {}
    ~OsMesaContext() override { osMesa().destroyContext(m_context); }

    ContextKind kind() const override { return ContextKind::OSMesa; }
    bool makeCurrent() override {
        return osMesa().makeCurrent(m_context, m_buffer.data(), GL_UNSIGNED_BYTE, GLsizei(m_width), GLsizei(m_height)) != 0;
    }
    GlProc getProcAddress(const char* name) const override {
        return reinterpret_cast<GlProc>(osMesa().getProcAddress(name));
    }
    uint32_t width() const override { return m_width; }
    uint32_t height() const override { return m_height; }
    bool hasDefaultFramebuffer() const override { return true; }
    void swapBuffers() override {
        if (auto finish = reinterpret_cast<void (*)()>(getProcAddress("glFinish"))) finish();
    }
    std::string renderer() const override { return detail::rendererString(*this); }
    ContextResult createSharedContext() override;
    void releaseCurrent() override {
        // OSMesaMakeCurrent(NULL, ...) unbinds whatever is current; only do it for this one.
        if (osMesa().getCurrentContext && osMesa().getCurrentContext() == m_context)
            osMesa().makeCurrent(nullptr, nullptr, GL_UNSIGNED_BYTE, 0, 0);
    }

private:
    OSMesaContext m_context;
    uint32_t m_width, m_height;
    std::vector<unsigned char> m_buffer;
};

const int kContextAttribs[] = {OSMESA_FORMAT, OSMESA_RGBA, OSMESA_DEPTH_BITS, 24, OSMESA_STENCIL_BITS, 8,
                               OSMESA_PROFILE, OSMESA_CORE_PROFILE, OSMESA_CONTEXT_MAJOR_VERSION, 4,
                               OSMESA_CONTEXT_MINOR_VERSION, 5, 0};

ContextResult OsMesaContext::createSharedContext() {
    ContextResult result;
    if (!osMesa().getCurrentContext) {
        result.diagnostics.error({}, "OSMesa: libOSMesa lacks OSMesaGetCurrentContext; no shared context");
        return result;
    }
    OSMesaContext ctx = osMesa().createContextAttribs(kContextAttribs, m_context);
    if (!ctx) {
        result.diagnostics.error({}, "OSMesa: OSMesaCreateContextAttribs refused a context sharing objects with the render context");
        return result;
    }
    // Framebuffer 0 of 4x4 pixels: a worker renders into its own targets.
    result.context = std::make_unique<OsMesaContext>(ctx, 4, 4);
    return result;
}

}  // namespace

ContextResult createOsMesaContext(uint32_t width, uint32_t height) {
    ContextResult result;
    if (!osMesa().error.empty()) {
        result.diagnostics.error({}, osMesa().error);
        return result;
    }
    OSMesaContext ctx = osMesa().createContextAttribs(kContextAttribs, nullptr);
    if (!ctx) {
        result.diagnostics.error({}, "OSMesa: OSMesaCreateContextAttribs failed for a GL 4.5 core context "
                                     "(is libosmesa6 Mesa >= 20 with llvmpipe installed?)");
        return result;
    }
    auto context = std::make_unique<OsMesaContext>(ctx, width, height);
    if (!context->makeCurrent()) {
        result.diagnostics.error({}, "OSMesa: OSMesaMakeCurrent failed");
        return result;
    }
    if (detail::currentGlVersion(*context) < 45) {
        result.diagnostics.error({}, "OSMesa: context is not GL 4.5 (" + context->renderer() + ")");
        return result;
    }
    result.context = std::move(context);
    return result;
}

}  // namespace fxrt
