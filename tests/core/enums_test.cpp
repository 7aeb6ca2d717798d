#include <gtest/gtest.h>

#include "fxrt/model/enums.h"

using namespace fxrt;

TEST(Enums, RoundTripEveryCanonicalName) {
    for (auto name : enumNames<Blend>()) {
        auto value = enumFromString<Blend>(name);
        ASSERT_TRUE(value) << name;
        EXPECT_EQ(toString(*value), name);
    }
}

TEST(Enums, ParseIsCaseInsensitiveAndRejectsUnknown) {
    EXPECT_EQ(enumFromString<CompareFunc>("lessequal"), CompareFunc::LessEqual);
    EXPECT_EQ(enumFromString<CullMode>("ccw"), CullMode::CCW);
    EXPECT_FALSE(enumFromString<CullMode>("Backface"));
}
