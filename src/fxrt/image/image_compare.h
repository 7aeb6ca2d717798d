// fxrt image: comparing a rendered image with a golden one, with tolerances.
//
// Goldens are checked by rendering and comparing, never by hashing: llvmpipe's rounding
// may move a channel by a step or two between Mesa versions, so a case passes when the
// share of pixels whose largest channel difference exceeds maxChannelDiff is at most
// maxPixelsOver, and the PSNR is at least minPsnr. Differences are measured on 8-bit
// values over all four channels (alpha matters: render targets are cleared to alpha 0).
// Pure functions; a size mismatch is a failed comparison with a message, not an error.
#pragma once

#include <cstdint>
#include <string>

#include "fxrt/image/image.h"

namespace fxrt {

struct CompareTolerance {
    uint32_t maxChannelDiff = 0;  // 0..255: a pixel is "over" when any channel differs by more
    double maxPixelsOver = 0.0;   // share 0..1 of pixels allowed over maxChannelDiff
    double minPsnr = 0.0;         // dB; 0 = not checked. Identical images have infinite PSNR
};

struct CompareResult {
    bool passed = false;
    bool sizeMatches = false;
    uint32_t maxChannelDiff = 0;  // the largest difference found in any channel
    uint64_t pixelsOver = 0;      // pixels with a channel difference > tolerance.maxChannelDiff
    double shareOver = 0.0;       // pixelsOver / pixel count
    double psnr = 0.0;            // dB (infinity when identical)
    // Visualisation: pixels within tolerance as a dimmed grey copy of the expected image,
    // pixels over it in red (brighter = larger difference). Empty on a size mismatch.
    Image diff;
    std::string summary;  // one line: what was measured and, on failure, which limit broke
};

CompareResult compareImages(const Image& expected, const Image& actual, const CompareTolerance& tolerance);

}  // namespace fxrt
