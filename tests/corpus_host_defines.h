// Macros that the host application of a corpus effect defines when it creates the effect
// (D3DXCreateEffectFromFile with D3DXMACROs, a content pipeline's /D): these files say so
// and cannot compile without them. Keyed by the path under ../shared/corpus/fx.
#pragma once

#include <cstdlib>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

inline const std::map<std::string, std::vector<std::string>>& corpusHostDefines() {
    static const std::map<std::string, std::vector<std::string>> defines = {
        // "The values for NUM_CLUSTERS and NUM_PCA are defined by the app" (the DXSDK sample
        // passes its PRT compression settings).
        {"walbourn__directx-sdk-legacy-samples/Direct3D/IrradianceVolume/PRT.fx", {"NUM_CLUSTERS=1", "NUM_PCA=24"}},
        // The sample sets MAX_INSTANCES and MAX_GLOWLIGHTS from its buffer sizes.
        {"walbourn__directx-sdk-legacy-samples/Direct3D10/DeferredParticles/DeferredParticles.fx",
         {"MAX_INSTANCES=200", "MAX_GLOWLIGHTS=8"}},
        // MonoGame's test passes /D MACRO_DEFINE_TEST=3 (the file guards a deliberate error with it).
        {"MonoGame__MonoGame/Tests/Assets/Effects/DefinesTest.fx", {"MACRO_DEFINE_TEST=3"}},
    };
    return defines;
}

// Corpus files that fxc rejects as well: they test a toolchain's own diagnostics. They must
// fail with a positioned error, and count as failures in the pass rate.
inline const std::map<std::string, std::string>& corpusExpectedFailures() {
    static const std::map<std::string, std::string> failures = {
        {"MonoGame__MonoGame/Tests/Assets/Effects/PreprocessorTest.fx",
         "`#if foo(TEST)` with foo undefined is `#if 0(TEST)`, a syntax error in any C preprocessor; MonoGame's test "
         "checks where the message points"},
    };
    return failures;
}

// Where the shared corpus is: FXRT_CORPUS_DIR (e.g. a build of a copied tree), else
// ../shared/corpus/fx beside the source tree.
inline std::filesystem::path corpusDir() {
    const char* overrideDir = std::getenv("FXRT_CORPUS_DIR");
    return overrideDir && *overrideDir ? std::filesystem::path(overrideDir)
                                       : std::filesystem::path(FXRT_SOURCE_DIR) / ".." / "shared" / "corpus" / "fx";
}

// Corpus files that load and compile but have no technique GL can run (fixed-function
// passes, asm shaders, ...): each with why. Any other file with 0 runnable techniques fails
// CliCorpus.CheckPassesMostRealEffectsAndExplainsTheRest.
inline const std::map<std::string, std::string>& corpusNoRunnableTechniques() {
    static const std::map<std::string, std::string> files = {
        // Shader assembly: fxrt compiles HLSL through glslang, which has no D3D asm front end.
        {"studio-nine__Engine-Nine/Samples/Content/Shaders/Cellophane.fx", "its pixel shader is asm { ... }"},
        // D3D10 stream output (ConstructGSWithSO) in every technique: fxrt maps no
        // transform feedback.
        {"walbourn__directx-sdk-legacy-samples/Direct3D10/SubD10/SubDtoBezier.fx",
         "all 8 techniques use stream output (ConstructGSWithSO)"},
    };
    return files;
}
