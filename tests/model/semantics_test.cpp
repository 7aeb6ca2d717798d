// One rule for semantics: what the compiler links stages and reflects inputs by, and what a
// mesh stream is matched with (the same, minus the SV_ prefix).
#include "fxrt/model/semantics.h"

#include <gtest/gtest.h>

namespace fxrt {
namespace {

TEST(Semantics, UpperCaseWithAnIndex) {
    EXPECT_EQ(normalizeSemantic("texcoord"), "TEXCOORD0");
    EXPECT_EQ(normalizeSemantic("Color1"), "COLOR1");
    EXPECT_EQ(normalizeSemantic(""), "0");
}

TEST(Semantics, InterpolationModifiersNameTheSameVarying) {
    EXPECT_EQ(normalizeSemantic("TEXCOORD0_centroid"), "TEXCOORD0");
    EXPECT_EQ(normalizeSemantic("texcoord2_sample"), "TEXCOORD2");
    EXPECT_EQ(normalizeSemantic("_CENTROID"), "_CENTROID0") << "a modifier alone is a name";
}

TEST(Semantics, SystemValuesKeepTheirPrefixUntilMatchedToAStream) {
    EXPECT_EQ(normalizeSemantic("SV_Target"), "SV_TARGET0");
    EXPECT_EQ(normalizeSemantic("sv_position"), "SV_POSITION0");
    EXPECT_EQ(streamSemantic("SV_Position"), "POSITION0");
    EXPECT_EQ(streamSemantic("position"), "POSITION0");
    EXPECT_EQ(streamSemantic("TEXCOORD1_centroid"), "TEXCOORD1");
    EXPECT_EQ(streamSemantic(streamSemantic("normal")), "NORMAL0") << "normalising twice changes nothing";
}

}  // namespace
}  // namespace fxrt
