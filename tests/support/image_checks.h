// Test support: facts about rendered images that several suites check.
#pragma once

#include "fxrt/image/image.h"

namespace fxrt::test {

// Every pixel the same: the clear colour or one flat colour, not a picture.
inline bool isUniform(const Image& image) {
    if (image.empty()) return true;
    const auto first = image.pixel(0, 0);
    for (uint32_t y = 0; y < image.height(); ++y)
        for (uint32_t x = 0; x < image.width(); ++x)
            if (image.pixel(x, y) != first) return false;
    return true;
}

}  // namespace fxrt::test
