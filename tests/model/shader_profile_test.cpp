// A shader profile name read once into a typed value: stage, shader model, D3D9 or not.
#include "fxrt/model/shader_profile.h"

#include <gtest/gtest.h>

namespace fxrt {
namespace {

TEST(ShaderProfile, ReadsStageAndShaderModel) {
    EXPECT_EQ(parseShaderProfile("vs_3_0"), (ShaderProfile{ShaderStage::Vertex, 3, true}));
    EXPECT_EQ(parseShaderProfile("PS_4_0"), (ShaderProfile{ShaderStage::Pixel, 4, false})) << "case-insensitive";
    EXPECT_EQ(parseShaderProfile("gs_5_0"), (ShaderProfile{ShaderStage::Geometry, 5, false}));
    EXPECT_EQ(parseShaderProfile("ps_4_0_level_9_3"), (ShaderProfile{ShaderStage::Pixel, 4, false}));
    EXPECT_EQ(parseShaderProfile("cs_5_0")->stage, ShaderStage::Compute);
}

TEST(ShaderProfile, UnknownNamesAreNoProfile) {
    EXPECT_FALSE(parseShaderProfile("vs_9_9"));
    EXPECT_FALSE(parseShaderProfile(""));
    EXPECT_FALSE(parseShaderProfile("vs_3_0 "));
    for (std::string_view name : knownShaderProfiles()) EXPECT_TRUE(parseShaderProfile(name)) << name;
}

}  // namespace
}  // namespace fxrt
