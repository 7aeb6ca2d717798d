#include "fxrt/context/graphics_context.h"

#include "fxrt/context/egl_context.h"
#include "fxrt/context/osmesa_context.h"

namespace fxrt {

ContextResult createHeadlessContext(ContextKind kind, uint32_t width, uint32_t height) {
    if (width == 0 || height == 0) {
        ContextResult r;
        r.diagnostics.error({}, "headless context: width and height must be > 0");
        return r;
    }
    switch (kind) {
        case ContextKind::OSMesa: return createOsMesaContext(width, height);
        case ContextKind::EGL: return createEglContext(width, height);
        case ContextKind::Window: break;
    }
    ContextResult r;
    r.diagnostics.error({}, "createHeadlessContext: a window context is made by createGlfwWindowContext");
    return r;
}

std::string_view toString(ContextKind kind) {
    switch (kind) {
        case ContextKind::OSMesa: return "OSMesa";
        case ContextKind::EGL: return "EGL";
        case ContextKind::Window: return "Window";
    }
    return "?";
}

}  // namespace fxrt
