// fxrt image: an RGBA picture in memory, 8-bit or float, top row first.
//
// Everything fxrt reads, renders, compares or writes as a picture goes through Image:
// textures loaded for effects, frames read back from GL (glReadPixels rows come out top
// row first under fxrt's upper-left clip control, the order PNG stores), goldens and
// diffs. Always four channels, tightly packed; the caller owns the pixels. Reading and
// writing files is in image/image_io.h; errors surface there as Diagnostics.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <vector>

namespace fxrt {

enum class ImageFormat : uint8_t { RGBA8, RGBA32F };

class Image {
public:
    Image() = default;
    // A black, transparent image of the given size.
    Image(uint32_t width, uint32_t height, ImageFormat format = ImageFormat::RGBA8);

    uint32_t width() const { return m_width; }
    uint32_t height() const { return m_height; }
    ImageFormat format() const { return m_format; }
    bool empty() const { return m_width == 0 || m_height == 0; }
    size_t pixelCount() const { return size_t(m_width) * m_height; }

    // RGBA8 storage (empty for RGBA32F images), width*height*4 bytes, row 0 = top.
    std::vector<uint8_t>& bytes() { return m_bytes; }
    const std::vector<uint8_t>& bytes() const { return m_bytes; }
    // RGBA32F storage (empty for RGBA8 images), width*height*4 floats, row 0 = top.
    std::vector<float>& floats() { return m_floats; }
    const std::vector<float>& floats() const { return m_floats; }

    // A pixel as floats: 0..1 for RGBA8, as stored for RGBA32F. Asserts in range.
    std::array<float, 4> pixel(uint32_t x, uint32_t y) const;
    void setPixel(uint32_t x, uint32_t y, const std::array<float, 4>& rgba);

    // Conversions: float -> 8 bit clamps to 0..1 and rounds; 8 bit -> float divides by 255.
    Image toRgba8() const;
    Image toRgba32F() const;

    // Rows reversed (GL's bottom-up readback without upper-left clip control).
    void flipVertically();

    friend bool operator==(const Image&, const Image&) = default;

private:
    uint32_t m_width = 0;
    uint32_t m_height = 0;
    ImageFormat m_format = ImageFormat::RGBA8;
    std::vector<uint8_t> m_bytes;
    std::vector<float> m_floats;
};

}  // namespace fxrt
