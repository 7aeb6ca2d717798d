// fxrt model: a shader profile ("vs_3_0", "ps_4_0_level_9_1") as a typed value.
//
// The front ends read the profile a pass names once (ShaderDesc::resolvedProfile); the
// compiler takes the stage and the shader model from there instead of the text.
#pragma once

#include <optional>
#include <string_view>
#include <vector>

#include "fxrt/model/enums.h"

namespace fxrt {

struct ShaderProfile {
    ShaderStage stage = ShaderStage::Vertex;
    int major = 0;     // shader model 1..5
    bool dx9 = false;  // shader model 3 and older: D3D9 semantics and samplers
    friend bool operator==(const ShaderProfile&, const ShaderProfile&) = default;
};

// The profile `name` (case-insensitive) names; nullopt when fxc knows no such profile.
std::optional<ShaderProfile> parseShaderProfile(std::string_view name);

// Every profile name parseShaderProfile accepts, lower case (for "did you mean").
const std::vector<std::string_view>& knownShaderProfiles();

}  // namespace fxrt
