#include "fxrt/pipeline/build_effect.h"

#include "fxrt/parse/load_effect.h"

namespace fxrt {

const char* buildStageName(BuildStage stage) {
    switch (stage) {
        case BuildStage::Load: return "load";
        case BuildStage::Compile: return "compile";
        case BuildStage::Create: return "create";
    }
    return "?";
}

const EffectDesc* BuildResult::model() const {
    if (effect) return &effect->desc();
    if (compiledEffect) return &compiledEffect->desc;
    return desc ? &*desc : nullptr;
}

const CompiledEffect* BuildResult::compiled() const {
    if (effect) return &effect->compiled();
    return compiledEffect ? &*compiledEffect : nullptr;
}

LoadResult loadStage(const std::string& effectPath, const BuildOptions& options) {
    LoadResult loaded = loadEffectFile(effectPath, options.load);
    if (options.strict) loaded.diagnostics.promoteWarningsToErrors();
    return loaded;
}

namespace {
CompileOptions compileOptionsFor(const BuildOptions& options) {
    CompileOptions compile = options.compile;
    compile.strict = compile.strict || options.strict;
    return compile;
}
}  // namespace

CompileResult compileStage(const EffectDesc& effect, const BuildOptions& options) {
    return compileStage(EffectDesc(effect), options);
}

CompileResult compileStage(EffectDesc&& effect, const BuildOptions& options) {
    const CompileOptions compile = compileOptionsFor(options);
    CompileResult compiled = compileEffect(std::move(effect), compile);
    if (compile.strict) compiled.diagnostics.promoteWarningsToErrors();
    return compiled;
}

gl::EffectOptions effectOptionsFor(const BuildOptions& options) {
    gl::EffectOptions effect;
    static_cast<gl::EffectCreation&>(effect) = options.gpu;
    effect.root = options.load.root;
    effect.assetDirs = options.load.assetDirs;
    effect.allowPathsOutside = options.load.allowPathsOutside;
    effect.maxRenderTargetBytes = options.load.limits.maxRenderTargetBytes;
    return effect;
}

gl::EffectResult createStage(gl::Device& device, const CompiledEffect& compiled, const BuildOptions& options) {
    return createStage(device, CompiledEffect(compiled), options);
}

gl::EffectResult createStage(gl::Device& device, CompiledEffect&& compiled, const BuildOptions& options) {
    gl::EffectResult created = gl::Effect::create(device, std::move(compiled), effectOptionsFor(options));
    if (options.strict) created.diagnostics.promoteWarningsToErrors();
    return created;
}

BuildResult buildEffect(const std::string& effectPath, const BuildOptions& options, gl::Device* device) {
    BuildResult result;
    LoadResult loaded = loadStage(effectPath, options);
    result.diagnostics.append(loaded.diagnostics);
    result.desc = std::move(loaded.effect);
    if (!result.desc || loaded.diagnostics.hasErrors()) {
        result.failedAt = BuildStage::Load;
        return result;
    }

    // The model moves into the compiled effect (result.desc stays when none comes back).
    CompileResult compiled = compileStage(std::move(*result.desc), options);
    result.diagnostics.append(compiled.diagnostics);
    result.compileStats = compiled.stats;
    if (!compiled.effect || compiled.diagnostics.hasErrors()) {
        // The compiled effect (techniques marked not runnable) is kept for tools that show why.
        if (compiled.effect) result.compiledEffect = std::move(compiled.effect);
        result.failedAt = BuildStage::Compile;
        return result;
    }
    result.compiledEffect = std::move(compiled.effect);
    result.desc.reset();  // the compiled effect carries the same model
    if (!device) return result;

    // The GL effect takes the compiled effect over rather than copying it.
    gl::EffectResult created = createStage(*device, std::move(*result.compiledEffect), options);
    result.compiledEffect.reset();
    result.diagnostics.append(created.diagnostics);
    result.programsLinked = created.programsLinked;
    result.programsReused = created.programsReused;
    if (!created.effect || created.diagnostics.hasErrors()) {
        // compiled() and model() still show what failed: a copy, on this error path only.
        if (created.effect) result.compiledEffect = created.effect->compiled();
        result.failedAt = BuildStage::Create;
        return result;
    }
    result.effect = std::move(created.effect);
    return result;
}

}  // namespace fxrt
