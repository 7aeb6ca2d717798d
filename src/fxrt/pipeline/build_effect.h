// fxrt pipeline: the one way from an effect file to an effect on the GPU.
//
//   loadStage     file            -> EffectDesc      parse/: .fx or .json, sandboxed, limited
//   compileStage  EffectDesc      -> CompiledEffect  compile/: HLSL -> SPIR-V -> GLSL + reflection
//   createStage   CompiledEffect  -> gl::Effect      gl/: samplers, textures, targets, programs
//
// buildEffect runs the stages in order and stops at the first one that reports an error.
// Every host (the CLI, its render session, the reloader, the showcase, the browser) goes
// through these functions with one BuildOptions value, so the sandbox and the limits the
// user set hold in every stage that reads a file or allocates: includes at load, texture
// files and render targets at GL creation. A host that runs the stages apart (the reloader
// compiles on a worker thread, the render thread creates) calls the stage functions with
// the same options.
#pragma once

#include <memory>
#include <optional>
#include <string>

#include "fxrt/compile/compiler.h"
#include "fxrt/core/diagnostic.h"
#include "fxrt/gl/effect.h"
#include "fxrt/parse/load_options.h"

namespace fxrt {

namespace gl {
class Device;
}

struct BuildOptions {
    // What the effect may read and cost: the sandbox (root, allowPathsOutside, includeDirs,
    // assetDirs), the defines and the limits. GL creation applies the same sandbox to texture
    // files and the same render-target budget (effectOptionsFor).
    LoadOptions load;
    CompileOptions compile;
    // How the GL effect is made (texture loading, program sharing, warm-up skips); its
    // sandbox and budget are `load`'s (effectOptionsFor).
    gl::EffectCreation gpu;
    bool strict = false;  // warnings of every stage count as errors (`fxrt check --strict`)
};

enum class BuildStage { Load, Compile, Create };
const char* buildStageName(BuildStage stage);  // "load", "compile", "create"

struct BuildResult {
    // The stage whose errors stopped the build; nullopt when every stage that ran succeeded.
    std::optional<BuildStage> failedAt;
    // Each stage's product, kept until the next stage's product carries it (the model moves
    // into the compiled effect, the compiled effect into the GL effect): model() and
    // compiled() reach them whichever stage the build ended at.
    std::optional<EffectDesc> desc;          // loaded (with or without errors) and not yet compiled
    std::optional<CompiledEffect> compiledEffect;  // compiled and not yet created
    std::unique_ptr<gl::Effect> effect;       // created (buildEffect with a device)
    Diagnostics diagnostics;                  // of every stage that ran, in order
    CompileStats compileStats;
    uint32_t programsLinked = 0, programsReused = 0;

    bool succeeded() const { return !failedAt; }
    const EffectDesc* model() const;          // the effect as loaded; null when loading failed outright
    const CompiledEffect* compiled() const;   // null before a successful compile
};

// The stages, each with the options every host shares.
LoadResult loadStage(const std::string& effectPath, const BuildOptions& options);
CompileResult compileStage(const EffectDesc& effect, const BuildOptions& options);
CompileResult compileStage(EffectDesc&& effect, const BuildOptions& options);  // moves the model in
// The GL effect keeps its own CompiledEffect: an rvalue is moved in, an lvalue copied.
gl::EffectResult createStage(gl::Device& device, const CompiledEffect& compiled, const BuildOptions& options);
gl::EffectResult createStage(gl::Device& device, CompiledEffect&& compiled, const BuildOptions& options);

// The options createStage hands gl::Effect::create: `gpu` with the sandbox and the
// render-target budget of `load` (the one place they are carried from the loader to GL).
gl::EffectOptions effectOptionsFor(const BuildOptions& options);

// Load, compile and (with a device, whose context must be current) create. Without a device
// the build ends after compiling (tools that need no GL: check, compile, reflect).
BuildResult buildEffect(const std::string& effectPath, const BuildOptions& options = {}, gl::Device* device = nullptr);

}  // namespace fxrt
