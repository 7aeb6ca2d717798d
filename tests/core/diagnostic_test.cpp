#include <gtest/gtest.h>

#include "fxrt/core/diagnostic.h"

using namespace fxrt;

TEST(Diagnostic, FormatsGccStyleWithLineAndColumn) {
    Diagnostic d{Severity::Error, {"effects/a.fx", 12, 7}, "unknown state 'ZEnabel'"};
    EXPECT_EQ(formatGcc(d), "effects/a.fx:12:7: error: unknown state 'ZEnabel'");
}

TEST(Diagnostic, OmitsUnknownColumnAndLine) {
    EXPECT_EQ(formatGcc({Severity::Warning, {"a.fx", 3, 0}, "m"}), "a.fx:3: warning: m");
    EXPECT_EQ(formatGcc({Severity::Error, {"a.fx", 0, 0}, "m"}), "a.fx: error: m");
}

TEST(Diagnostic, CountsAndPromotesWarnings) {
    Diagnostics list;
    list.warning({"a.fx", 1, 1}, "w");
    EXPECT_FALSE(list.hasErrors());
    list.promoteWarningsToErrors();
    EXPECT_TRUE(list.hasErrors());
    EXPECT_EQ(list.errorCount(), 1u);
}

TEST(ClosestMatch, SuggestsATypoButNotAnUnrelatedWord) {
    std::vector<std::string_view> states = {"ZEnable", "ZWriteEnable", "CullMode", "AlphaBlendEnable"};
    EXPECT_EQ(closestMatch("ZEnabel", states), "ZEnable");
    EXPECT_EQ(closestMatch("cullmod", states), "CullMode");
    EXPECT_EQ(closestMatch("Lighting", states), "");
}
