#include "fxrt/model/shader_profile.h"

#include <algorithm>
#include <cctype>
#include <string>

namespace fxrt {

const std::vector<std::string_view>& knownShaderProfiles() {
    static const std::vector<std::string_view> names = {
        "vs_1_1", "vs_2_0", "vs_2_a", "vs_2_sw", "vs_3_0", "vs_4_0", "vs_4_1", "vs_5_0",
        "ps_1_1", "ps_1_2", "ps_1_3", "ps_1_4", "ps_2_0", "ps_2_a", "ps_2_b", "ps_2_sw", "ps_3_0",
        "ps_4_0", "ps_4_1", "ps_5_0", "gs_4_0", "gs_4_1", "gs_5_0", "hs_5_0", "ds_5_0",
        "cs_4_0", "cs_4_1", "cs_5_0", "vs_4_0_level_9_1", "vs_4_0_level_9_3", "ps_4_0_level_9_1",
        "ps_4_0_level_9_3"};
    return names;
}

std::optional<ShaderProfile> parseShaderProfile(std::string_view name) {
    std::string lower(name);
    for (char& c : lower) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    if (std::find(knownShaderProfiles().begin(), knownShaderProfiles().end(), lower) == knownShaderProfiles().end()) return std::nullopt;
    ShaderProfile p;
    std::string_view prefix = std::string_view(lower).substr(0, 2);
    if (prefix == "vs") p.stage = ShaderStage::Vertex;
    else if (prefix == "ps") p.stage = ShaderStage::Pixel;
    else if (prefix == "gs") p.stage = ShaderStage::Geometry;
    else if (prefix == "hs") p.stage = ShaderStage::Hull;
    else if (prefix == "ds") p.stage = ShaderStage::Domain;
    else p.stage = ShaderStage::Compute;
    p.major = lower[3] - '0';
    p.dx9 = p.major <= 3;
    return p;
}

}  // namespace fxrt
