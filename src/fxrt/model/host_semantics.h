// fxrt model: the values a host fills in by themselves, and how a parameter asks for one.
//
// A parameter asks for a host value by its semantic (DXSDK / FX Composer SAS spellings,
// case-insensitive: `float4x4 WVP : WorldViewProjection;`) or, when it has no semantic, by the
// name D3D hosts set it by (XNA/MonoGame and DXSDK samples call `SetValue("World", ...)`:
// `World`, `g_mWorldViewProjection`, `matViewProj`, `inverseWorld`, `g_vEyePt`, `fTime`).
// The type must be able to hold the value (matrices 3x3..4x4, positions float3/4, ...);
// otherwise the parameter is the host's to set. Bound by name only without a default value;
// the host's default light (LIGHTDIRECTION/POSITION/COLOR) only without one either, so an
// author's own light stands. The table of every spelling is
// hostSemanticTable(); the README's semantic table lists the same entries.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "fxrt/model/effect_desc.h"
#include "fxrt/model/host_binding.h"

namespace fxrt {

bool isMatrixValue(HostValue value);

// A semantic as written: "WorldViewProjection", "VIEWI", "WorldInverseTranspose", "TIME".
std::optional<HostBinding> parseHostSemantic(std::string_view semantic);
// The semantic first, else the parameter name; nullopt when neither names a host value or
// the type cannot hold it (see the header comment).
std::optional<HostBinding> hostBindingFor(const ParameterDesc& parameter);
// Stores hostBindingFor(p) in every parameter's hostBinding: what the loaders do once
// (parse/finish_effect), so later stages read the typed binding instead of strings.
// Then the effect's object-like macros: one whose name is a host name (the rules for
// parameter names) and whose body is `PARAM` or `PARAM.swizzle` of contiguous components
// (.xy, .zw, .yzw; rgba too) binds those components of PARAM, a float parameter without a
// semantic or a binding of its own, when they can hold the value (DigitalRune:
// `float4 AOParameters1; #define ViewportSize AOParameters1.xy`; `P.x` cannot). The
// other components keep their default or preview value.
void resolveHostBindings(EffectDesc& effect, const std::vector<ObjectMacro>& macros = {});
// A texture the host fills with the frame drawn before the effect (the scene a
// post-processing effect reads), by semantic (SOURCETEXTURE, SCENETEXTURE, SCREENTEXTURE,
// SCENECOLOR, CURRENTSCENECOLOR) or by the name such hosts set (SourceTexture, SceneTexture, g_txSceneColor,
// g_txSrcColor, ScreenTexture, InputTexture, BackBuffer): no file, not a render target.
bool isSceneInputTexture(const TextureDesc& texture);
// What `technique` of a post-process effect reads of the scene drawn before it: a Script
// step ScriptExternal=color, and the effect's scene input textures (indices into
// effect.textures). The hosts that draw it (fxrt render, the browser) feed both the same image.
struct SceneInputs {
    bool scriptDrawsScene = false;
    std::vector<uint32_t> textures;
    bool any() const { return scriptDrawsScene || !textures.empty(); }
};
SceneInputs sceneInputsOf(const EffectDesc& effect, const TechniqueDesc& technique);
// The DXSDK PostProcess sample's convention: `float2 TexelKernel[13] < string
// ConvertPixelsToTexels = "PixelKernel"; >` is set by the host, every frame, to the named
// parameter's offsets in pixels divided by the render target's size (x by its width, y by its
// height), so a kernel written in pixels samples neighbouring texels. Conversions whose two
// parameters are not float vectors (or arrays of them) of the same type are left out, with why.
struct PixelToTexelConversion {
    uint32_t target = kNoIndex;  // the annotated parameter
    uint32_t source = kNoIndex;  // the one its annotation names
};
struct PixelToTexelConversions {
    std::vector<PixelToTexelConversion> conversions;
    std::vector<std::pair<SourceLocation, std::string>> problems;  // warnings: where, what
};
PixelToTexelConversions pixelToTexelConversions(const EffectDesc& effect);
inline constexpr std::string_view kConvertPixelsToTexels = "ConvertPixelsToTexels";

// Canonical spelling of a binding ("WORLDVIEWPROJECTIONINVERSE"), for tools and messages.
std::string hostSemanticName(const HostBinding& binding);

// A semantic that names no host value but is one edit or two away from one that does
// ("WorldViewProjecton"): the host value's spelling, for a "did you mean" warning. Empty
// for semantics that are simply the host's business (DIFFUSE, SPECULARPOWER, POSITION with
// an Object annotation, ...) or too far from any.
std::string likelyMisspeltHostSemantic(std::string_view semantic);

// What a previewing host (fxrt render, fxrt test, the browser) draws a parameter with when
// nothing sets it: no default, no host binding and no value from the user. HLSL makes such
// a global zero, which turns most materials black and every matrix into a point; the
// application that owned the effect would have set it (a parameter the host binds in part,
// through a macro, is previewed whole: the host then sets its bound components). Float matrices get the identity;
// other float values get 1 in every component (the neutral factor: a zero size, time span
// or scale divides by zero or collapses the geometry; a zero colour draws black), except
// those whose name ends in an additive word (Offset, Bias, Shift, Angle, Rotation, Phase,
// Delta, Displacement, a single X/Y/Z), which get the neutral 0; moved
// into the author's UIMin..UIMax range where the annotations give one; integers and bools
// stay zero (nullopt: an index or count of 1 can step outside an array). Hosts report every
// value they fill in.
std::optional<std::vector<double>> previewValue(const ParameterDesc& parameter);

// One row per base spelling, for the README and `fxrt reflect`.
struct HostSemanticRow {
    std::string_view spelling;  // "WORLDVIEWPROJECTION"
    std::string_view aliases;   // "WORLDVIEWPROJ, WVP"
    std::string_view meaning;   // what the host binds
    bool matrix;                // takes the INVERSE / TRANSPOSE / INVERSETRANSPOSE suffixes
};
const std::vector<HostSemanticRow>& hostSemanticTable();

}  // namespace fxrt
