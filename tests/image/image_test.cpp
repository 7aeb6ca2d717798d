#include <gtest/gtest.h>

#include "fxrt/image/image.h"

using namespace fxrt;

TEST(Image, NewImageIsTransparentBlackOfTheRequestedSize) {
    Image image(3, 2);
    EXPECT_EQ(image.width(), 3u);
    EXPECT_EQ(image.height(), 2u);
    ASSERT_EQ(image.bytes().size(), 3u * 2u * 4u);
    for (uint8_t b : image.bytes()) EXPECT_EQ(b, 0);
    EXPECT_TRUE(image.floats().empty());
}

TEST(Image, SetPixelRoundsAndClampsInEightBit) {
    Image image(2, 1);
    image.setPixel(1, 0, {0.5f, -1.0f, 2.0f, 1.0f});
    const auto p = image.pixel(1, 0);
    EXPECT_FLOAT_EQ(p[0], 128.0f / 255.0f);
    EXPECT_FLOAT_EQ(p[1], 0.0f);
    EXPECT_FLOAT_EQ(p[2], 1.0f);
    EXPECT_EQ(image.bytes()[4], 128);
}

TEST(Image, FloatToEightBitClampsAndNanBecomesZero) {
    Image image(1, 1, ImageFormat::RGBA32F);
    image.setPixel(0, 0, {1.5f, 0.25f, std::numeric_limits<float>::quiet_NaN(), -3.0f});
    const Image b = image.toRgba8();
    ASSERT_EQ(b.format(), ImageFormat::RGBA8);
    EXPECT_EQ(b.bytes()[0], 255);
    EXPECT_EQ(b.bytes()[1], 64);
    EXPECT_EQ(b.bytes()[2], 0);
    EXPECT_EQ(b.bytes()[3], 0);
}

TEST(Image, FlipVerticallySwapsRows) {
    Image image(1, 3);
    image.setPixel(0, 0, {1, 0, 0, 1});
    image.setPixel(0, 2, {0, 0, 1, 1});
    image.flipVertically();
    EXPECT_EQ(image.pixel(0, 0)[2], 1.0f) << "bottom row should now be on top";
    EXPECT_EQ(image.pixel(0, 2)[0], 1.0f);
    EXPECT_EQ(image.pixel(0, 1)[3], 0.0f);
}
