#include <gtest/gtest.h>

#include <cmath>

#include "fxrt/image/image_compare.h"

using namespace fxrt;

namespace {

Image solid(uint32_t w, uint32_t h, uint8_t r, uint8_t g, uint8_t b, uint8_t a) {
    Image image(w, h);
    for (size_t i = 0; i < image.pixelCount(); ++i) {
        image.bytes()[i * 4 + 0] = r;
        image.bytes()[i * 4 + 1] = g;
        image.bytes()[i * 4 + 2] = b;
        image.bytes()[i * 4 + 3] = a;
    }
    return image;
}

}  // namespace

TEST(ImageCompare, IdenticalImagesPassWithInfinitePsnr) {
    const Image a = solid(8, 8, 10, 20, 30, 255);
    CompareResult r = compareImages(a, a, {0, 0.0, 40.0});
    EXPECT_TRUE(r.passed) << r.summary;
    EXPECT_TRUE(std::isinf(r.psnr));
    EXPECT_EQ(r.maxChannelDiff, 0u);
    EXPECT_EQ(r.pixelsOver, 0u);
}

TEST(ImageCompare, DifferenceWithinChannelToleranceIsNotCountedOver) {
    const Image a = solid(10, 10, 100, 100, 100, 255);
    const Image b = solid(10, 10, 102, 99, 100, 255);
    CompareResult r = compareImages(a, b, {2, 0.0, 0.0});
    EXPECT_TRUE(r.passed) << r.summary;
    EXPECT_EQ(r.maxChannelDiff, 2u);
    EXPECT_EQ(r.pixelsOver, 0u);
    EXPECT_FALSE(compareImages(a, b, {1, 0.0, 0.0}).passed) << "diff 2 must be over a tolerance of 1";
}

TEST(ImageCompare, ShareOfPixelsOverDecides) {
    Image a = solid(10, 10, 0, 0, 0, 255);
    Image b = a;
    b.bytes()[0] = 200;  // one pixel of 100 way off
    CompareResult loose = compareImages(a, b, {2, 0.01, 0.0});
    EXPECT_TRUE(loose.passed) << loose.summary;
    EXPECT_EQ(loose.pixelsOver, 1u);
    EXPECT_DOUBLE_EQ(loose.shareOver, 0.01);
    CompareResult strict = compareImages(a, b, {2, 0.001, 0.0});
    EXPECT_FALSE(strict.passed);
    EXPECT_NE(strict.summary.find("FAIL"), std::string::npos) << strict.summary;
}

TEST(ImageCompare, PsnrMatchesTheFormulaAndGatesThePass) {
    // Every channel off by 16: MSE = 256 -> PSNR = 10 log10(255^2 / 256) = 24.05 dB.
    const Image a = solid(4, 4, 50, 50, 50, 50);
    const Image b = solid(4, 4, 66, 66, 66, 66);
    CompareResult r = compareImages(a, b, {255, 1.0, 30.0});
    EXPECT_NEAR(r.psnr, 10.0 * std::log10(255.0 * 255.0 / 256.0), 1e-9);
    EXPECT_FALSE(r.passed) << "PSNR 24 dB must fail a 30 dB minimum";
    EXPECT_TRUE(compareImages(a, b, {255, 1.0, 20.0}).passed);
}

TEST(ImageCompare, AlphaDifferencesCount) {
    const Image a = solid(2, 2, 10, 10, 10, 0);
    const Image b = solid(2, 2, 10, 10, 10, 255);
    EXPECT_FALSE(compareImages(a, b, {2, 0.0, 0.0}).passed);
}

TEST(ImageCompare, SizeMismatchFailsWithAMessage) {
    CompareResult r = compareImages(solid(4, 4, 0, 0, 0, 0), solid(4, 5, 0, 0, 0, 0), {255, 1.0, 0.0});
    EXPECT_FALSE(r.passed);
    EXPECT_FALSE(r.sizeMatches);
    EXPECT_NE(r.summary.find("4x5"), std::string::npos) << r.summary;
    EXPECT_TRUE(r.diff.empty());
}

TEST(ImageCompare, DiffImageMarksPixelsOverInRed) {
    Image a = solid(3, 1, 90, 90, 90, 255);
    Image b = a;
    b.bytes()[4 * 2 + 1] = 0;  // pixel 2, green channel off by 90
    CompareResult r = compareImages(a, b, {2, 0.0, 0.0});
    ASSERT_EQ(r.diff.width(), 3u);
    const auto& d = r.diff.bytes();
    EXPECT_GT(d[8], 128) << "the bad pixel is red";
    EXPECT_EQ(d[9], 0);
    EXPECT_EQ(d[10], 0);
    EXPECT_EQ(d[0], d[1]) << "a good pixel is grey";
    EXPECT_EQ(d[1], d[2]);
    EXPECT_EQ(d[3], 255);
}

TEST(ImageCompare, FloatImagesCompareAtEightBitPrecision) {
    Image a(2, 2, ImageFormat::RGBA32F);
    Image b(2, 2, ImageFormat::RGBA32F);
    a.setPixel(0, 0, {0.5f, 0.5f, 0.5f, 1.0f});
    b.setPixel(0, 0, {0.5f + 0.5f / 255.0f * 0.9f, 0.5f, 0.5f, 1.0f});
    CompareResult r = compareImages(a, b, {1, 0.0, 0.0});
    EXPECT_TRUE(r.passed) << r.summary;
    EXPECT_LE(r.maxChannelDiff, 1u);
}
