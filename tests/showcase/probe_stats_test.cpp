#include <gtest/gtest.h>

#include "probe_stats.h"

namespace fxrt::showcase {
namespace {

// blue: the probe's hole field (255 nothing, 128 blended with an unwritten texel, 0 whole).
void put16(std::vector<uint8_t>& rgba, size_t pixel, uint32_t q, uint8_t blue = 0) {
    rgba[pixel * 4] = uint8_t(q >> 8);
    rgba[pixel * 4 + 1] = uint8_t(q & 255);
    rgba[pixel * 4 + 2] = blue;
    rgba[pixel * 4 + 3] = 255;
}

TEST(ShowcaseProbeStats, DecodesSixteenBitFieldsExactly) {
    uint8_t p[4] = {0x12, 0x34, 0, 255};
    EXPECT_DOUBLE_EQ(decodeError(p), 0x1234 / 10000.0);
    EXPECT_DOUBLE_EQ(decodeLuminance(p), 0x1234 / 65535.0);
}

TEST(ShowcaseProbeStats, BandsHolesAndPercentiles) {
    // 4 x 100 probe: row y has z = 1 - 2 (y + 0.5) / 100; rows 0..4 are |z| >= 0.9
    // (centre), rows 48..51 have |z| <= 0.05 (rim).
    const uint32_t w = 4, h = 100;
    std::vector<uint8_t> rgba(w * h * 4, 0);
    for (uint32_t y = 0; y < h; ++y)
        for (uint32_t x = 0; x < w; ++x) put16(rgba, y * w + x, (y >= 48 && y <= 51) ? 100 : 10);
    put16(rgba, 49 * w + 2, 0, 255);   // one hole in the rim band
    put16(rgba, 20 * w + 1, 10, 128);  // one partly empty lookup between the bands
    ErrorReport r = errorReport(rgba, w, h);
    EXPECT_EQ(r.rim.holes, 1u);
    EXPECT_EQ(r.rim.partial, 0u);
    EXPECT_EQ(r.all.partial, 1u) << "a lookup that blended in an unwritten texel counts, outside the bands too";
    EXPECT_EQ(r.all.emptyTouched(), 2u);
    EXPECT_EQ(r.rim.samples, 16u);
    EXPECT_NEAR(r.rim.max, 0.01, 1e-12);
    EXPECT_NEAR(r.centre.mean, 0.001, 1e-12);
    EXPECT_EQ(r.centre.samples, 2u * 5u * w) << "rows 0..4 and 95..99";
    EXPECT_EQ(r.all.holes, 1u);
    EXPECT_NEAR(r.all.p99, 0.01, 1e-12) << "the 15 rim samples are the top 4%";
}

TEST(ShowcaseProbeStats, SeamReportFindsADarkRowPair) {
    const uint32_t w = 8, h = 2000;
    std::vector<uint8_t> rgba(w * h * 4, 0);
    for (uint32_t y = 0; y < h; ++y)
        for (uint32_t x = 0; x < w; ++x) put16(rgba, y * w + x, (y == 999 || y == 1000) ? 20000 : 65535);
    SeamReport s = seamReport(rgba, w, h);
    EXPECT_NEAR(s.minNearSeam, 20000 / 65535.0, 1e-9);
    EXPECT_LT(s.meanNearSeam, 1.0);
    EXPECT_DOUBLE_EQ(s.stepElsewhere, 0.0);
    EXPECT_DOUBLE_EQ(s.stepAcrossSeam, 0.0) << "rows 999 and 1000 straddle z = 0 and are equally dark";
}

}  // namespace
}  // namespace fxrt::showcase
