#include "fxrt/image/image.h"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <cstddef>
#include <cstring>

namespace fxrt {

Image::Image(uint32_t width, uint32_t height, ImageFormat format)
    : m_width(width), m_height(height), m_format(format) {
    const size_t n = size_t(width) * height * 4;
    if (format == ImageFormat::RGBA8)
        m_bytes.assign(n, 0);
    else
        m_floats.assign(n, 0.0f);
}

std::array<float, 4> Image::pixel(uint32_t x, uint32_t y) const {
    assert(x < m_width && y < m_height);
    const size_t i = (size_t(y) * m_width + x) * 4;
    std::array<float, 4> out{};
    for (size_t c = 0; c < 4; ++c)
        out[c] = m_format == ImageFormat::RGBA8 ? m_bytes[i + c] / 255.0f : m_floats[i + c];
    return out;
}

static uint8_t toByte(float v) {
    // NaN becomes 0 rather than undefined behaviour in the cast.
    if (!(v > 0.0f)) return 0;
    if (v >= 1.0f) return 255;
    return static_cast<uint8_t>(std::lround(v * 255.0f));
}

void Image::setPixel(uint32_t x, uint32_t y, const std::array<float, 4>& rgba) {
    assert(x < m_width && y < m_height);
    const size_t i = (size_t(y) * m_width + x) * 4;
    for (size_t c = 0; c < 4; ++c) {
        if (m_format == ImageFormat::RGBA8)
            m_bytes[i + c] = toByte(rgba[c]);
        else
            m_floats[i + c] = rgba[c];
    }
}

Image Image::toRgba8() const {
    if (m_format == ImageFormat::RGBA8) return *this;
    Image out(m_width, m_height, ImageFormat::RGBA8);
    for (size_t i = 0; i < m_floats.size(); ++i) out.m_bytes[i] = toByte(m_floats[i]);
    return out;
}

Image Image::toRgba32F() const {
    if (m_format == ImageFormat::RGBA32F) return *this;
    Image out(m_width, m_height, ImageFormat::RGBA32F);
    for (size_t i = 0; i < m_bytes.size(); ++i) out.m_floats[i] = m_bytes[i] / 255.0f;
    return out;
}

void Image::flipVertically() {
    for (uint32_t y = 0; y < m_height / 2; ++y) {
        const uint32_t other = m_height - 1 - y;
        if (m_format == ImageFormat::RGBA8) {
            auto a = m_bytes.begin() + ptrdiff_t(size_t(y) * m_width * 4);
            auto b = m_bytes.begin() + ptrdiff_t(size_t(other) * m_width * 4);
            std::swap_ranges(a, a + ptrdiff_t(m_width) * 4, b);
        } else {
            auto a = m_floats.begin() + ptrdiff_t(size_t(y) * m_width * 4);
            auto b = m_floats.begin() + ptrdiff_t(size_t(other) * m_width * 4);
            std::swap_ranges(a, a + ptrdiff_t(m_width) * 4, b);
        }
    }
}

}  // namespace fxrt
