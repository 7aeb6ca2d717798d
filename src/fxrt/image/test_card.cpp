#include "fxrt/image/test_card.h"

#include <algorithm>
#include <array>
#include <cmath>

namespace fxrt {
namespace {

std::array<float, 3> hue(float h) {  // h in 0..1, full saturation and value
    const float r = std::clamp(std::abs(h * 6.0f - 3.0f) - 1.0f, 0.0f, 1.0f);
    const float g = std::clamp(2.0f - std::abs(h * 6.0f - 2.0f), 0.0f, 1.0f);
    const float b = std::clamp(2.0f - std::abs(h * 6.0f - 4.0f), 0.0f, 1.0f);
    return {r, g, b};
}

}  // namespace

Image makeTestCard(uint32_t width, uint32_t height) {
    Image image(width, height, ImageFormat::RGBA32F);
    const float w = float(std::max(1u, width)), h = float(std::max(1u, height));
    const float aspect = w / h;
    for (uint32_t y = 0; y < height; ++y)
        for (uint32_t x = 0; x < width; ++x) {
            const float u = (float(x) + 0.5f) / w, v = (float(y) + 0.5f) / h;
            std::array<float, 3> c = hue(u);
            const float brightness = 0.15f + 0.85f * (1.0f - v);
            for (float& ch : c) ch *= brightness;
            // Grid lines one pixel wide (at least) every eighth.
            const float gu = u * 8.0f, gv = v * 8.0f;
            const float lineU = std::abs(gu - std::round(gu)) * w / 8.0f, lineV = std::abs(gv - std::round(gv)) * h / 8.0f;
            if (lineU < 0.75f || lineV < 0.75f) c = {0.9f, 0.9f, 0.9f};
            // A white ring around the centre.
            const float dx = (u - 0.5f) * aspect, dy = v - 0.5f;
            const float r = std::sqrt(dx * dx + dy * dy);
            if (std::abs(r - 0.3f) < 0.012f) c = {1.0f, 1.0f, 1.0f};
            // Over-bright discs.
            const float spots[3][2] = {{0.25f, 0.3f}, {0.7f, 0.25f}, {0.55f, 0.72f}};
            for (const auto& s : spots) {
                const float sx = (u - s[0]) * aspect, sy = v - s[1];
                if (sx * sx + sy * sy < 0.035f * 0.035f) c = {4.0f, 3.6f, 3.0f};
            }
            image.setPixel(x, y, {c[0], c[1], c[2], 1.0f});
        }
    return image;
}

}  // namespace fxrt
