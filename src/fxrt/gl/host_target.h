// fxrt gl: a framebuffer the host renders into and reads back.
//
// create() makes an owned RGBA8 colour + Depth24Stencil8 FBO (what EGL surfaceless hosts,
// tests and the window context's present() use); wrap() names a host-owned FBO instead.
// Readback returns RGBA8 rows top row first (the runtime's upper-left origin), as a PNG
// stores them.
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "fxrt/gl/gl_object.h"

namespace fxrt::gl {

class Device;

class HostTarget {
public:
    static HostTarget create(Device& device, uint32_t width, uint32_t height);
    // A framebuffer the host owns (0 = the context's default framebuffer).
    static HostTarget wrap(Device& device, uint32_t framebuffer, uint32_t width, uint32_t height);

    HostTarget(HostTarget&&) noexcept = default;
    HostTarget& operator=(HostTarget&&) noexcept = default;

    uint32_t framebuffer() const { return m_external ? m_externalName : m_framebuffer.name(); }
    uint32_t colorTexture() const { return m_color.name(); }  // 0 when wrapped
    uint32_t width() const { return m_width; }
    uint32_t height() const { return m_height; }
    Device& device() const { return *m_device; }

    // width*height*4 bytes, row 0 = top of the image.
    std::vector<uint8_t> readRgba8() const;

    // Clears colour, depth and stencil (a new target's contents are undefined; a host
    // starts each frame with this). Goes through the state cache (write masks, scissor).
    void clear(const std::array<float, 4>& color = {0, 0, 0, 0}, float depth = 1.0f, int32_t stencil = 0) const;

private:
    HostTarget() = default;
    Device* m_device = nullptr;
    Object m_framebuffer, m_color, m_depth;
    bool m_external = false;
    uint32_t m_externalName = 0;
    uint32_t m_width = 0, m_height = 0;
};

// Reads colour attachment 0 of `framebuffer` (or the default framebuffer for 0): RGBA8,
// top row first.
std::vector<uint8_t> readFramebufferRgba8(Device& device, uint32_t framebuffer, uint32_t width, uint32_t height);

}  // namespace fxrt::gl
