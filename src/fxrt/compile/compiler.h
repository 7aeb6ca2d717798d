// fxrt compile: EffectDesc -> CompiledEffect (HLSL -> glslang -> SPIR-V -> SPIRV-Cross -> GLSL).
//
// Pure: no GL. glslang and SPIRV-Cross are private to this module. Every glslang and
// SPIRV-Cross message becomes a Diagnostic at the user's file:line:col. A technique that
// cannot run on GL is reported with a warning and marked not runnable; the rest of the
// effect still compiles. Shaders shared by passes compile once; with a cacheDir, an
// unchanged effect is served from a content-addressed disk cache.
#pragma once

#include <cstdint>
#include <optional>
#include <string>

#include "fxrt/compile/compiled_effect.h"
#include "fxrt/core/diagnostic.h"
#include "fxrt/model/effect_desc.h"

namespace fxrt {

struct CompileOptions {
    std::string cacheDir;  // "" = no disk cache
    bool strict = false;   // warnings (not-runnable techniques, ...) become errors
};

struct CompileStats {
    uint32_t shadersCompiled = 0;  // went through glslang + SPIRV-Cross
    uint32_t shadersFromCache = 0;
    double milliseconds = 0.0;
};

struct CompileResult {
    // Present unless the effect as a whole could not be processed. Techniques whose shaders
    // failed are present and not runnable; diagnostics.hasErrors() tells whether to use it.
    std::optional<CompiledEffect> effect;
    Diagnostics diagnostics;
    CompileStats stats;
};

CompileResult compileEffect(const EffectDesc& effect, const CompileOptions& options = {});

// Versions that go into the cache key and `fxrt --version`.
std::string compilerVersionString();

}  // namespace fxrt
