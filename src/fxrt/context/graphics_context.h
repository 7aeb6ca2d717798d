// fxrt context: the OpenGL 4.5 core contexts fxrt runs on.
//
// A GraphicsContext owns one GL context (and for windows the window): it makes it current,
// resolves GL entry points for the GL layer (gl::Device::create takes getProcAddress) and,
// for windows, presents. Headless contexts (OSMesa, EGL surfaceless/device on Mesa
// llvmpipe) have no window; a host renders into a gl::HostTarget and reads it back.
// Creation failures (platform or extension missing, GL < 4.5) are returned as a
// Diagnostic that names what is missing; nothing here prints or throws.
#pragma once

#include <cstdint>
#include <memory>
#include <string>

#include "fxrt/core/diagnostic.h"

namespace fxrt {

using GlProc = void (*)();

struct ContextResult;

enum class ContextKind : uint8_t { OSMesa, EGL, Window };

class GraphicsContext {
public:
    virtual ~GraphicsContext() = default;
    GraphicsContext(const GraphicsContext&) = delete;
    GraphicsContext& operator=(const GraphicsContext&) = delete;

    virtual ContextKind kind() const = 0;
    virtual bool makeCurrent() = 0;
    // nullptr when the entry point does not exist.
    virtual GlProc getProcAddress(const char* name) const = 0;
    // Size of the default framebuffer (the window's drawable, OSMesa's buffer). An EGL
    // surfaceless context has none (hasDefaultFramebuffer() false): render into a
    // gl::HostTarget instead; width()/height() then report the size it was created with.
    virtual uint32_t width() const = 0;
    virtual uint32_t height() const = 0;
    virtual bool hasDefaultFramebuffer() const = 0;
    // Shows the default framebuffer (windows: swap buffers). Headless: glFinish.
    virtual void swapBuffers() = 0;
    // GL_RENDERER / GL_VERSION of the context ("llvmpipe (LLVM 15.0.6, 256 bits) | 4.5 ...").
    virtual std::string renderer() const = 0;

    // A second context in this one's share group (programs, shaders, textures, buffers and
    // samplers are shared; VAOs and FBOs are not), for a worker thread: NOT made current;
    // the worker calls makeCurrent() on its own thread and releaseCurrent() before it ends.
    // It has no usable default framebuffer (render into a gl::HostTarget). Fails with a
    // Diagnostic naming why (the platform refused; a window context must be asked on the
    // thread that made the window). Destroy it on a thread where it is not current, or after
    // releaseCurrent(); destroying it never touches the context current on that thread.
    virtual ContextResult createSharedContext() = 0;
    // Makes no context current on the calling thread (if this one is current there).
    virtual void releaseCurrent() = 0;

protected:
    GraphicsContext() = default;
};

struct ContextResult {
    std::unique_ptr<GraphicsContext> context;  // nullptr on failure (see diagnostics)
    Diagnostics diagnostics;
};

// A GL 4.5 core context without a display, made current on return. kind must be OSMesa or
// EGL (Window is created by createGlfwWindowContext in context/glfw_window_context.h).
ContextResult createHeadlessContext(ContextKind kind, uint32_t width, uint32_t height);

std::string_view toString(ContextKind kind);

}  // namespace fxrt
