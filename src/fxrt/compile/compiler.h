// fxrt compile: EffectDesc -> CompiledEffect (HLSL -> glslang -> SPIR-V -> SPIRV-Cross -> GLSL).
//
// Pure: no GL. glslang and SPIRV-Cross are private to this module. Every glslang and
// SPIRV-Cross message becomes a Diagnostic at the user's file:line:col. A technique that
// cannot run on GL is reported with a warning and marked not runnable; the rest of the
// effect still compiles. Shaders shared by passes compile once; with a cacheDir, an
// unchanged effect is served from a content-addressed disk cache.
//
// What the GL side can rely on (all in the reflection, nothing implicit):
// - uniform blocks are std140 with explicit bindings ($Global = 0, cbuffers 1.. in source
//   order), the same layout in every stage; upload by BlockMember::offset.
// - one texture unit per D3D9 sampler (effect order), then one per D3D10 texture+SamplerState
//   pair (first use in the code); SamplerBinding says which sampler states and texture.
// - varyings are located by semantic (a consumer takes its producer's locations); vertex
//   inputs are reflected by normalised semantic ("TEXCOORD1") with their location.
// - the D3D9 alpha test (AlphaTestEnable/AlphaFunc/AlphaRef) is compiled into the pixel
//   shader as a discard, so the runtime sets no alpha-test state.
// Implementation map: hlsl_scan (lexical facts), glslang_frontend (HLSL -> SPIR-V + messages),
// spirv_backend (locations, bindings, GLSL, reflection), shader_cache (disk cache).
#pragma once

#include <cstddef>
#include <atomic>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "fxrt/compile/compiled_effect.h"
#include "fxrt/core/diagnostic.h"
#include "fxrt/model/effect_desc.h"

namespace fxrt {

// Compiled shaders kept in memory across compiles of an effect (hot reload: the shaders an
// edit did not touch come back without glslang). Keyed like the disk cache, by what each
// shader can reach in the source, so an edit to one function recompiles only the shaders
// that call it. Thread-safe; bounded (least recently used entries go first).
class ShaderMemoryCache {
public:
    explicit ShaderMemoryCache(size_t maxEntries = 128);  // a few versions of a large effect
    ~ShaderMemoryCache();
    ShaderMemoryCache(const ShaderMemoryCache&) = delete;
    ShaderMemoryCache& operator=(const ShaderMemoryCache&) = delete;
    size_t size() const;

    struct Impl;  // compile/shader_cache.cpp
    Impl& impl() { return *m_impl; }

private:
    std::unique_ptr<Impl> m_impl;
};

struct CompileOptions {
    std::string cacheDir;  // "" = no disk cache
    bool strict = false;   // warnings (not-runnable techniques, ...) become errors
    // Techniques to compile, by name; empty = all. Every technique is still planned and
    // checked (entry points, profiles), but only these go through glslang: the others are in
    // the result with CompiledTechnique::compiled == false. A host that draws a few
    // techniques of a large effect (the browser, on every hot reload) pays only for those.
    // A name the effect does not have is an error.
    std::vector<std::string> techniques;
    ShaderMemoryCache* memoryCache = nullptr;  // null = none; checked before the disk cache
    // Set by another thread to abandon the compile (a host quitting during a hot reload):
    // checked before every shader, the result is then an error "compile cancelled".
    const std::atomic<bool>* cancel = nullptr;
};

struct CompileStats {
    uint32_t shadersCompiled = 0;  // went through glslang + SPIRV-Cross
    uint32_t shadersFromCache = 0;   // from the disk cache
    uint32_t shadersFromMemory = 0;  // from CompileOptions::memoryCache
    uint32_t techniquesSkipped = 0;  // not in CompileOptions::techniques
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
// The same, moving the model into the result's effect instead of copying it (`effect` is
// left empty when an effect comes back, untouched otherwise).
CompileResult compileEffect(EffectDesc&& effect, const CompileOptions& options = {});

// Versions that go into the cache key and `fxrt --version`.
std::string compilerVersionString();
// Where glslang runs: in fxrt-hlsl-worker processes (a glslang crash is an error of that
// shader), or in this process (FXRT_GLSLANG_IN_PROCESS=1, or no worker found). `fxrt --version`.
std::string compilerProcessDescription();

}  // namespace fxrt
