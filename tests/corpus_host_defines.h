// Macros that the host application of a corpus effect defines when it creates the effect
// (D3DXCreateEffectFromFile with D3DXMACROs, a content pipeline's /D): these files say so
// and cannot compile without them. Keyed by the path under ../shared/corpus/fx.
#pragma once

#include <map>
#include <string>
#include <vector>

inline const std::map<std::string, std::vector<std::string>>& corpusHostDefines() {
    static const std::map<std::string, std::vector<std::string>> defines = {
        // "The values for NUM_CLUSTERS and NUM_PCA are defined by the app" (the DXSDK sample
        // passes its PRT compression settings).
        {"walbourn__directx-sdk-legacy-samples/Direct3D/IrradianceVolume/PRT.fx", {"NUM_CLUSTERS=1", "NUM_PCA=24"}},
        // The sample sets MAX_INSTANCES from its instance buffer size.
        {"walbourn__directx-sdk-legacy-samples/Direct3D10/DeferredParticles/DeferredParticles.fx", {"MAX_INSTANCES=200"}},
        // MonoGame's test passes /D MACRO_DEFINE_TEST=3 (the file guards a deliberate error with it).
        {"MonoGame__MonoGame/Tests/Assets/Effects/DefinesTest.fx", {"MACRO_DEFINE_TEST=3"}},
    };
    return defines;
}
