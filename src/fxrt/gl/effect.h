// fxrt gl: an effect on the GPU, built from a CompiledEffect.
//
// create() links one program per pass (a link error is a Diagnostic naming technique and
// pass; that technique is then not runnable, the rest still works; a pass whose linked
// program another live effect already has, same GLSL and bindings, shares it), creates a sampler
// object per sampler_state (all states, incl. Border + BorderColor), loads textures from
// their ResourceName (relative to the effect file, sandboxed to its folder and the asset
// dirs unless allowed; a missing or unloadable file = Diagnostic + the magenta/black error
// texture), creates declared render targets, and one uniform buffer per parameter block
// filled with the file's defaults (std140 offsets from reflection).
//
// Parameters are resolved once to a ParameterHandle; set() checks type and size (a
// mismatch is a Diagnostic and returns false, nothing is written). Matrices follow the
// rule in frame_context.h: pass GLM matrices; mul(v, M) in the effect computes M_glm * v.
// Raw float spans are in HLSL order: row r of the HLSL matrix = column r of the GLM one,
// i.e. exactly glm::value_ptr's memory. Runtime diagnostics (set errors, draw problems,
// debug-mode GL errors) accumulate until takeDiagnostics().
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include <glm/glm.hpp>

#include "fxrt/compile/compiled_effect.h"
#include "fxrt/core/diagnostic.h"
#include "fxrt/gl/frame_context.h"
#include "fxrt/gl/parameter_handle.h"
#include "fxrt/gl/technique.h"
#include "fxrt/model/host_semantics.h"

namespace fxrt::gl {

class Device;

// What creating the effect may read and cost: texture files inside the sandbox, the
// render-target budget. The pipeline (pipeline/build_effect.h) fills it from the loader's.
struct EffectSandbox {
    // Folders besides the effect file's own where texture files may live.
    std::vector<std::string> assetDirs;
    std::string root;                // the sandbox root ("": as LoadOptions::root, core/path_sandbox.h)
    bool allowPathsOutside = false;  // permit absolute paths and escapes from the root
    // All render targets together, viewport-sized ones at the viewport they are drawn at.
    uint64_t maxRenderTargetBytes = 1ull << 30;
};

// How the GL effect is made, beside its sandbox.
struct EffectCreation {
    bool loadTextures = true;        // false: every file texture is the error texture
    // Reuse a live effect's identical linked program (Device::sharedProgram); false links
    // every pass anew (what a reload cost before sharing; benchmarks compare the two).
    bool shareLinkedPrograms = true;
    // Reload warm-up (gl/program_warmup.h): a pass whose program key this returns true for is
    // left unlinked (not runnable) because the render context already has that program.
    std::function<bool(const std::string& programKey)> skipProgram;
};

struct EffectOptions : EffectSandbox, EffectCreation {};

struct EffectResult {
    std::unique_ptr<class Effect> effect;  // nullptr only when nothing could be built
    Diagnostics diagnostics;
    uint32_t programsLinked = 0;  // GL compile + link
    uint32_t programsReused = 0;  // shared with a live effect's identical pass (Device::sharedProgram)
};

class Effect {
public:
    // The effect keeps its own CompiledEffect: an rvalue is moved in, an lvalue copied.
    static EffectResult create(Device& device, const CompiledEffect& compiled, const EffectOptions& options = {});
    static EffectResult create(Device& device, CompiledEffect&& compiled, const EffectOptions& options = {});
    ~Effect();
    Effect(const Effect&) = delete;
    Effect& operator=(const Effect&) = delete;

    Device& device() const { return *m_device; }
    const EffectDesc& desc() const { return m_compiled.desc; }
    const CompiledEffect& compiled() const { return m_compiled; }

    uint32_t techniqueCount() const { return uint32_t(m_techniques.size()); }
    Technique& technique(uint32_t index) { return m_techniques[index]; }
    Technique* findTechnique(std::string_view name);

    // --- parameters -------------------------------------------------------------
    ParameterHandle parameter(std::string_view name) const;          // invalid when absent
    ParameterHandle parameterBySemantic(std::string_view semantic) const;  // case-insensitive
    const ParameterDesc& parameterDesc(ParameterHandle handle) const;
    const std::vector<Annotation>& annotations(ParameterHandle handle) const;

    bool set(ParameterHandle handle, float value);
    bool set(ParameterHandle handle, const glm::vec2& value);
    bool set(ParameterHandle handle, const glm::vec3& value);
    bool set(ParameterHandle handle, const glm::vec4& value);
    bool set(ParameterHandle handle, const glm::mat3& value);  // float3x3
    bool set(ParameterHandle handle, const glm::mat4& value);  // float4x4
    bool set(ParameterHandle handle, int32_t value);           // int/uint/bool
    bool set(ParameterHandle handle, bool value);              // bool
    // Exactly componentCount() values in HLSL order (see above) for float-like types...
    bool set(ParameterHandle handle, std::span<const float> values);
    // ...and for int/uint/bool types.
    bool set(ParameterHandle handle, std::span<const int32_t> values);
    // The current value (numbers in HLSL row-major order), nullopt for non-numeric.
    std::optional<Value> get(ParameterHandle handle) const;

    // Binds every host-bound parameter (model/host_semantics.h: by semantic, else by the name
    // D3D hosts use) from the frame.
    void bindSemantics(const FrameContext& frame);
    // What the host binds `handle` to; nullopt when the parameter is the caller's to set.
    std::optional<HostBinding> hostBinding(ParameterHandle handle) const;
    // Stops binding `handle` from the frame (a value the user sets by hand wins over a
    // binding made by name). False when it was not bound.
    bool releaseHostBinding(ParameterHandle handle);
    // Names of the semantic-bound parameters (for tools and tests).
    std::vector<std::string> boundSemanticParameters() const;

    // Copies values of parameters with the same name and type from an effect this one
    // replaces (hot reload), and host texture bindings. Returns how many were copied.
    uint32_t copyParameterValuesFrom(const Effect& previous);

    // --- textures ---------------------------------------------------------------
    // `name` is a texture (or a sampler, meaning its texture); an invalid handle when there
    // is none. `index` is an index into desc().textures.
    TextureHandle texture(std::string_view name) const;
    TextureHandle texture(uint32_t index) const;
    // From a file (absolute, or relative to the effect file; the host is trusted, no sandbox):
    bool setTexture(TextureHandle texture, const std::string& path);
    bool setTexture(std::string_view name, const std::string& path);
    // Textures whose file (as the effect names it) could not be used and draw with the error
    // texture: missing, unreadable, refused by the sandbox or the size limits. Hosts that
    // must not pass such a frame off as correct (fxrt render, fxrt test) check it.
    std::vector<uint32_t> texturesMissingTheirFile() const;  // indices into desc().textures
    // A host-owned GL texture (not deleted by the effect); 0 restores the effect's own.
    bool setTexture(TextureHandle texture, uint32_t glTexture);
    bool setTexture(std::string_view name, uint32_t glTexture);
    // What a full-screen-quad pass's sampler with no texture reads (XNA/MonoGame SpriteBatch
    // effects' `sampler TextureSampler : register(s0);`: SpriteBatch binds the sprite there, a
    // post-processor the frame drawn before). A host-owned 2D texture; 0, the default: the
    // error texture, as for every other sampler without one.
    void setTexturelessSamplerImage(uint32_t glTexture);
    // The GL texture a texture slot currently samples (file, render target, host, error).
    uint32_t textureObject(std::string_view name) const;
    // True when the slot fell back to the error texture.
    bool usesErrorTexture(std::string_view name) const;

    // --- render targets -----------------------------------------------------------
    // RGBA8 readback of a colour render target (a layer of a cube/array; float formats are
    // clamped to [0,1]); rows top first. Empty when `name` is not a colour target.
    std::vector<uint8_t> readRenderTarget(std::string_view name, uint32_t layer, uint32_t* width, uint32_t* height);

    // --- linked programs (reload warm-up, gl/program_warmup.h) -------------------------
    // The keys (Device::sharedProgram) of the programs this effect's passes draw with.
    std::vector<std::string> programKeys() const;
    // Hands the names of the programs this effect linked itself (not reused, not skipped) to
    // the caller with their keys; those passes are no longer runnable here. Programs another
    // live object of this Device still shares are left alone.
    std::vector<std::pair<std::string, uint32_t>> releaseLinkedPrograms();

    // Diagnostics produced since the last call (set errors, draw problems, GL errors).
    Diagnostics takeDiagnostics();
    const Diagnostics& diagnostics() const { return m_diagnostics; }

private:
    friend class Pass;
    friend class Technique;
    Effect(Device& device, CompiledEffect compiled);
    struct Impl;
    class Loader;  // create()'s stages (effect.cpp)
    TextureHandle textureOrReport(std::string_view name);

    Device* m_device;
    CompiledEffect m_compiled;
    std::vector<Technique> m_techniques;
    Diagnostics m_diagnostics;
    std::unique_ptr<Impl> m_impl;
};

}  // namespace fxrt::gl
