#include "fxrt/image/image_compare.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <limits>

namespace fxrt {

CompareResult compareImages(const Image& expected, const Image& actual, const CompareTolerance& tolerance) {
    CompareResult r;
    if (expected.width() != actual.width() || expected.height() != actual.height()) {
        r.summary = fmt::format("size differs: expected {}x{}, actual {}x{}", expected.width(), expected.height(),
                                actual.width(), actual.height());
        return r;
    }
    r.sizeMatches = true;
    if (expected.empty()) {
        r.summary = "both images are empty";
        return r;
    }
    const Image a = expected.toRgba8();
    const Image b = actual.toRgba8();
    const auto& pa = a.bytes();
    const auto& pb = b.bytes();
    r.diff = Image(a.width(), a.height(), ImageFormat::RGBA8);
    auto& pd = r.diff.bytes();

    double squaredError = 0.0;
    for (size_t p = 0; p < a.pixelCount(); ++p) {
        uint32_t pixelMax = 0;
        for (size_t c = 0; c < 4; ++c) {
            const int d = std::abs(int(pa[p * 4 + c]) - int(pb[p * 4 + c]));
            pixelMax = std::max(pixelMax, uint32_t(d));
            squaredError += double(d) * d;
        }
        r.maxChannelDiff = std::max(r.maxChannelDiff, pixelMax);
        uint8_t* out = &pd[p * 4];
        if (pixelMax > tolerance.maxChannelDiff) {
            ++r.pixelsOver;
            out[0] = uint8_t(std::min(255u, 128u + pixelMax));
            out[1] = 0;
            out[2] = 0;
        } else {
            const uint8_t grey = uint8_t((pa[p * 4] * 54u + pa[p * 4 + 1] * 183u + pa[p * 4 + 2] * 19u) / 256u / 3u);
            out[0] = out[1] = out[2] = grey;
        }
        out[3] = 255;
    }
    const double mse = squaredError / double(a.pixelCount() * 4);
    r.psnr = mse == 0.0 ? std::numeric_limits<double>::infinity() : 10.0 * std::log10(255.0 * 255.0 / mse);
    r.shareOver = double(r.pixelsOver) / double(a.pixelCount());

    const bool overOk = r.shareOver <= tolerance.maxPixelsOver;
    const bool psnrOk = tolerance.minPsnr <= 0.0 || r.psnr >= tolerance.minPsnr;
    r.passed = overOk && psnrOk;
    std::string psnrText = std::isinf(r.psnr) ? std::string("inf") : fmt::format("{:.2f}", r.psnr);
    r.summary = fmt::format("max channel diff {}, {} pixels ({:.4f}%) over {}, PSNR {} dB", r.maxChannelDiff,
                            r.pixelsOver, r.shareOver * 100.0, tolerance.maxChannelDiff, psnrText);
    if (!overOk)
        r.summary += fmt::format("; FAIL: more than {:.4f}% of pixels over", tolerance.maxPixelsOver * 100.0);
    if (!psnrOk) r.summary += fmt::format("; FAIL: PSNR below {:.2f} dB", tolerance.minPsnr);
    return r;
}

}  // namespace fxrt
