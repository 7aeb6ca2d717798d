#include "fxrt/context/osmesa_context.h"

#include <GL/osmesa.h>

#include <vector>

#include "fxrt/context/context_util.h"

namespace fxrt {
namespace {

class OsMesaContext final : public GraphicsContext {
public:
    OsMesaContext(OSMesaContext context, uint32_t width, uint32_t height)
        : m_context(context), m_width(width), m_height(height), m_buffer(size_t(width) * height * 4) {}
    ~OsMesaContext() override { OSMesaDestroyContext(m_context); }

    ContextKind kind() const override { return ContextKind::OSMesa; }
    bool makeCurrent() override {
        return OSMesaMakeCurrent(m_context, m_buffer.data(), GL_UNSIGNED_BYTE, GLsizei(m_width), GLsizei(m_height)) != 0;
    }
    GlProc getProcAddress(const char* name) const override {
        return reinterpret_cast<GlProc>(OSMesaGetProcAddress(name));
    }
    uint32_t width() const override { return m_width; }
    uint32_t height() const override { return m_height; }
    bool hasDefaultFramebuffer() const override { return true; }
    void swapBuffers() override {
        if (auto finish = reinterpret_cast<void (*)()>(getProcAddress("glFinish"))) finish();
    }
    std::string renderer() const override { return detail::rendererString(*this); }

private:
    OSMesaContext m_context;
    uint32_t m_width, m_height;
    std::vector<unsigned char> m_buffer;
};

}  // namespace

ContextResult createOsMesaContext(uint32_t width, uint32_t height) {
    ContextResult result;
    const int attribs[] = {OSMESA_FORMAT, OSMESA_RGBA, OSMESA_DEPTH_BITS, 24, OSMESA_STENCIL_BITS, 8,
                           OSMESA_PROFILE, OSMESA_CORE_PROFILE, OSMESA_CONTEXT_MAJOR_VERSION, 4,
                           OSMESA_CONTEXT_MINOR_VERSION, 5, 0};
    OSMesaContext ctx = OSMesaCreateContextAttribs(attribs, nullptr);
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
