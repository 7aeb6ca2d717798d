#include "fxrt/gl/host_target.h"

#include "fxrt/gl/device.h"

namespace fxrt::gl {

HostTarget HostTarget::create(Device& device, uint32_t width, uint32_t height) {
    const Functions& gl = device.functions();
    HostTarget t;
    t.m_device = &device;
    t.m_width = width;
    t.m_height = height;
    t.m_color = device.createTexture(GL_TEXTURE_2D);
    gl.TextureStorage2D(t.m_color.name(), 1, GL_RGBA8, GLsizei(width), GLsizei(height));
    t.m_depth = device.createTexture(GL_TEXTURE_2D);
    gl.TextureStorage2D(t.m_depth.name(), 1, GL_DEPTH24_STENCIL8, GLsizei(width), GLsizei(height));
    t.m_framebuffer = device.createFramebuffer();
    gl.NamedFramebufferTexture(t.m_framebuffer.name(), GL_COLOR_ATTACHMENT0, t.m_color.name(), 0);
    gl.NamedFramebufferTexture(t.m_framebuffer.name(), GL_DEPTH_STENCIL_ATTACHMENT, t.m_depth.name(), 0);
    return t;
}

HostTarget HostTarget::wrap(Device& device, uint32_t framebuffer, uint32_t width, uint32_t height) {
    HostTarget t;
    t.m_device = &device;
    t.m_external = true;
    t.m_externalName = framebuffer;
    t.m_width = width;
    t.m_height = height;
    return t;
}

std::vector<uint8_t> HostTarget::readRgba8() const {
    return readFramebufferRgba8(*m_device, framebuffer(), m_width, m_height);
}

void HostTarget::clear(const std::array<float, 4>& color, float depth, int32_t stencil) const {
    m_device->state().prepareForClear();
    const Functions& gl = m_device->functions();
    gl.ClearNamedFramebufferfv(framebuffer(), GL_COLOR, 0, color.data());
    gl.ClearNamedFramebufferfi(framebuffer(), GL_DEPTH_STENCIL, 0, depth, stencil);
}

std::vector<uint8_t> readFramebufferRgba8(Device& device, uint32_t framebuffer, uint32_t width, uint32_t height) {
    std::vector<uint8_t> pixels(size_t(width) * height * 4);
    device.state().bindReadFramebuffer(framebuffer);
    const Functions& gl = device.functions();
    if (framebuffer != 0) gl.NamedFramebufferReadBuffer(framebuffer, GL_COLOR_ATTACHMENT0);
    // With the upper-left origin GL's row 0 is the top of the image: rows come out top first.
    gl.ReadPixels(0, 0, GLsizei(width), GLsizei(height), GL_RGBA, GL_UNSIGNED_BYTE, pixels.data());
    return pixels;
}

}  // namespace fxrt::gl
