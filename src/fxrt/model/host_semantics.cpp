#include "fxrt/model/host_semantics.h"

#include <algorithm>
#include <cmath>
#include <cctype>

namespace fxrt {
namespace {

std::string upper(std::string_view s) {
    std::string out;
    out.reserve(s.size());
    for (char c : s) out += char(std::toupper(static_cast<unsigned char>(c)));
    return out;
}

bool startsWith(std::string_view s, std::string_view prefix) { return s.size() > prefix.size() && s.substr(0, prefix.size()) == prefix; }
bool endsWith(std::string_view s, std::string_view suffix) {
    return s.size() > suffix.size() && s.substr(s.size() - suffix.size()) == suffix;
}

struct Spelling {
    std::string_view text;
    HostValue value;
};

// Semantic spellings (upper case). Matrices take the variant suffixes below.
constexpr Spelling kMatrixSpellings[] = {
    {"WORLD", HostValue::World},
    {"VIEW", HostValue::View},
    {"PROJECTION", HostValue::Projection},
    {"PROJ", HostValue::Projection},
    {"WORLDVIEW", HostValue::WorldView},
    {"VIEWPROJECTION", HostValue::ViewProjection},
    {"VIEWPROJ", HostValue::ViewProjection},
    {"WORLDVIEWPROJECTION", HostValue::WorldViewProjection},
    {"WORLDVIEWPROJ", HostValue::WorldViewProjection},
    {"WVP", HostValue::WorldViewProjection},
};
constexpr Spelling kOtherSpellings[] = {
    {"PARABOLOIDBASIS", HostValue::ParaboloidBasis},
    {"CAMERAPOSITION", HostValue::CameraPosition},
    {"VIEWPOSITION", HostValue::CameraPosition},
    {"EYEPOSITION", HostValue::CameraPosition},
    {"CAMERADIRECTION", HostValue::CameraDirection},
    {"VIEWDIRECTION", HostValue::CameraDirection},
    {"CAMERANEAR", HostValue::CameraNear},
    {"NEARCLIP", HostValue::CameraNear},
    {"CAMERAFAR", HostValue::CameraFar},
    {"FARCLIP", HostValue::CameraFar},
    {"TIME", HostValue::Time},
    {"ELAPSEDTIME", HostValue::ElapsedTime},
    {"VIEWPORTSIZE", HostValue::ViewportSize},
    {"VIEWPORTPIXELSIZE", HostValue::ViewportSize},
    {"LIGHTDIRECTION", HostValue::LightDirection},
    {"DIRECTIONALLIGHTDIRECTION", HostValue::LightDirection},
    {"LIGHTPOSITION", HostValue::LightPosition},
    {"LIGHTCOLOR", HostValue::LightColor},
    {"LIGHTDIFFUSE", HostValue::LightColor},
    {"DIRECTIONALLIGHTDIFFUSE", HostValue::LightColor},
};
// Only as parameter names (too short or too loose to be a semantic).
constexpr Spelling kNameOnlySpellings[] = {
    {"EYEPOS", HostValue::CameraPosition},   {"EYEPT", HostValue::CameraPosition},
    {"CAMERAPOS", HostValue::CameraPosition}, {"CAMPOS", HostValue::CameraPosition},
    {"VIEWPOS", HostValue::CameraPosition},  {"LIGHTDIR", HostValue::LightDirection},
    {"LIGHTPOS", HostValue::LightPosition},  {"SCREENSIZE", HostValue::ViewportSize},
    // One pixel in texture coordinates (SMAA's SMAA_PIXEL_SIZE, blur offsets): 1/width, 1/height.
    {"PIXELSIZE", HostValue::TexelSize},     {"TEXELSIZE", HostValue::TexelSize},
    {"INVVIEWPORTSIZE", HostValue::TexelSize}, {"INVSCREENSIZE", HostValue::TexelSize},
    // Half of it, D3D9's pixel-to-texel offset (XNA deferred renderers' halfPixel, Engine-Nine's).
    {"HALFPIXEL", HostValue::HalfTexelSize}, {"HALFTEXEL", HostValue::HalfTexelSize},
    {"TOTALTIME", HostValue::Time},
    // The size of the target a post-process pass draws (DXSDK GPUSpectrogram's g_TextureSize).
    {"TEXTURESIZE", HostValue::ViewportSize}, {"TEXSIZE", HostValue::ViewportSize},
};
// Semantics with a meaning for SAS hosts that fxrt leaves to the effect's default or --set:
// never reported as misspellings of the ones above.
constexpr std::string_view kKnownUnbound[] = {
    "DIFFUSE", "SPECULAR", "AMBIENT", "EMISSIVE", "SPECULARPOWER", "POSITION", "DIRECTION", "COLOR",
    "STANDARDSGLOBAL", "RENDERCOLORTARGET", "RENDERDEPTHSTENCILTARGET", "UNITSSCALE", "OPACITY", "REFRACTION",
    "NORMAL", "HEIGHT", "ENVIRONMENT", "ENVMAP", "DIFFUSEMAP", "NORMALMAP", "SPECULARMAP", "BUMPMAP",
    "CONSTANTATTENUATION", "LINEARATTENUATION", "QUADRATICATTENUATION", "FALLOFFANGLE", "FALLOFFEXPONENT",
    "MOUSEPOSITION", "LEFTMOUSEDOWN", "RIGHTMOUSEDOWN", "RANDOM", "FRAMENUMBER", "LASTTIME", "FPS",
};

constexpr std::pair<std::string_view, MatrixVariant> kVariantSuffixes[] = {
    // Longest first: INVERSETRANSPOSE before TRANSPOSE before T, IT before I and T.
    {"INVERSETRANSPOSE", MatrixVariant::InverseTranspose}, {"TRANSPOSE", MatrixVariant::Transpose},
    {"INVTRANSPOSE", MatrixVariant::InverseTranspose}, {"INVERSE", MatrixVariant::Inverse},
    {"INVTRANS", MatrixVariant::InverseTranspose}, {"INV", MatrixVariant::Inverse}, {"IT", MatrixVariant::InverseTranspose},
    {"I", MatrixVariant::Inverse}, {"T", MatrixVariant::Transpose}};

HostBinding bindingTo(HostValue value, MatrixVariant variant = MatrixVariant::Plain) {
    HostBinding b;
    b.value = value;
    b.variant = variant;
    return b;
}

std::optional<HostValue> findSpelling(std::string_view s, bool names) {
    for (const auto& sp : kMatrixSpellings)
        if (sp.text == s) return sp.value;
    for (const auto& sp : kOtherSpellings)
        if (sp.text == s) return sp.value;
    if (names)
        for (const auto& sp : kNameOnlySpellings)
            if (sp.text == s) return sp.value;
    return std::nullopt;
}

std::optional<HostBinding> parseUpper(const std::string& s, bool names) {
    if (s.empty()) return std::nullopt;
    if (auto v = findSpelling(s, names)) return bindingTo(*v);
    for (const auto& [suffix, variant] : kVariantSuffixes)
        if (endsWith(s, suffix))
            for (const auto& sp : kMatrixSpellings)
                if (s.substr(0, s.size() - suffix.size()) == sp.text) return bindingTo(sp.value, variant);
    return std::nullopt;
}

// A D3D host's name for a host value: drops scope and Hungarian prefixes (g_, m_, u_, m, mat,
// v, f), a "Matrix"/"Mat"/"Mtx" suffix, and reads "Inv"/"Inverse"/"InvTrans" placed either side.
std::optional<HostBinding> parseName(std::string_view name) {
    std::string s;
    for (char c : upper(name))
        if (c != '_') s += c;
    const std::string full = upper(name);
    std::vector<std::string> stems;
    auto addStems = [&](std::string base) {
        stems.push_back(base);
        for (std::string_view suffix : {"MATRIX", "MTX", "MAT"})
            if (endsWith(base, suffix)) stems.push_back(base.substr(0, base.size() - suffix.size()));
    };
    addStems(s);
    // Prefixes: the scope ones are only taken with their underscore ("g_World"), Hungarian
    // type letters only before a capital in the original ("mWorld", "vEyePt").
    std::string rest = full;
    for (std::string_view scope : {"G_", "M_", "U_", "C_", "S_"})
        if (startsWith(rest, scope)) {
            rest = rest.substr(scope.size());
            break;
        }
    std::string original(name);
    const size_t offset = full.size() - rest.size();
    for (std::string_view type : {"MATRIX", "MAT", "MTX", "M", "V", "F", "G", "X"}) {
        if (!startsWith(rest, type)) continue;
        const size_t next = offset + type.size();
        if (next < original.size() && std::isupper(static_cast<unsigned char>(original[next]))) {
            std::string stem;
            for (char c : rest.substr(type.size()))
                if (c != '_') stem += c;
            addStems(stem);
        }
    }
    if (rest.size() != full.size()) {
        std::string stem;
        for (char c : rest)
            if (c != '_') stem += c;
        addStems(stem);
    }
    for (const std::string& stem : stems) {
        if (auto b = parseUpper(stem, true)) return b;
        // "InvWorld", "InverseViewProj", "InvTransWorld"; "WorldInv", "WorldInvTrans".
        static const std::pair<std::string_view, std::string_view> prefixes[] = {
            {"INVERSETRANSPOSE", "INVERSETRANSPOSE"}, {"INVTRANSPOSE", "INVERSETRANSPOSE"}, {"INVTRANS", "INVERSETRANSPOSE"},
            {"INVERSE", "INVERSE"}, {"INV", "INVERSE"}, {"TRANSPOSE", "TRANSPOSE"}};
        for (const auto& [prefix, suffix] : prefixes)
            if (startsWith(stem, prefix))
                if (auto b = parseUpper(stem.substr(prefix.size()) + std::string(suffix), false); b && isMatrixValue(b->value))
                    return b;
        static const std::pair<std::string_view, std::string_view> suffixes[] = {
            {"INVTRANSPOSE", "INVERSETRANSPOSE"}, {"INVTRANS", "INVERSETRANSPOSE"}, {"INV", "INVERSE"}};
        for (const auto& [suffix, canonical] : suffixes)
            if (endsWith(stem, suffix))
                if (auto b = parseUpper(stem.substr(0, stem.size() - suffix.size()) + std::string(canonical), false);
                    b && isMatrixValue(b->value))
                    return b;
    }
    return std::nullopt;
}

bool typeHolds(HostValue value, const ValueType& t) {
    if (t.arraySize != 0 || (t.base != BaseType::Float && t.base != BaseType::Half)) return false;
    if (isMatrixValue(value)) return t.isMatrix() && t.rows >= 3 && t.rows <= 4 && t.columns >= 3 && t.columns <= 4;
    if (t.isMatrix()) return false;
    switch (value) {
        case HostValue::CameraPosition:
        case HostValue::CameraDirection:
        case HostValue::LightDirection:
        case HostValue::LightPosition:
        case HostValue::LightColor: return t.columns >= 3;
        case HostValue::ViewportSize:
        case HostValue::TexelSize:
        case HostValue::HalfTexelSize: return t.columns >= 2;
        case HostValue::CameraNear:
        case HostValue::CameraFar:
        case HostValue::Time:
        case HostValue::ElapsedTime: return true;
        default: return false;
    }
}

bool annotatesALight(const ParameterDesc& p) {
    const Annotation* object = findAnnotation(p.annotations, "Object");
    return object && object->value.type.base == BaseType::String && upper(object->value.text).find("LIGHT") != std::string::npos;
}

}  // namespace

bool isMatrixValue(HostValue value) { return value <= HostValue::ParaboloidBasis; }

std::optional<HostBinding> parseHostSemantic(std::string_view semantic) { return parseUpper(upper(semantic), false); }

bool isSceneInputTexture(const TextureDesc& texture) {
    if (!texture.resourceFile.empty() || texture.renderTarget) return false;
    if (texture.kind != TextureKind::Unspecified && texture.kind != TextureKind::Texture2D) return false;
    const std::string semantic = upper(texture.semantic);
    for (std::string_view s : {"SOURCETEXTURE", "SCENETEXTURE", "SCREENTEXTURE", "SCENECOLOR", "CURRENTSCENECOLOR", "SCENE"})
        if (semantic == s) return true;
    // The name without scope and type prefixes (g_, m_; tx, tex, t before a capital).
    std::string name = texture.name;
    for (std::string_view scope : {"g_", "m_", "s_"})
        if (name.rfind(scope, 0) == 0) {
            name = name.substr(scope.size());
            break;
        }
    for (std::string_view type : {"tex", "tx", "t"})
        if (name.size() > type.size() && name.compare(0, type.size(), type) == 0 &&
            std::isupper(static_cast<unsigned char>(name[type.size()]))) {
            name = name.substr(type.size());
            break;
        }
    // A trailing index is the slot a post-processor binds (Engine-Nine's SourceTexture0).
    std::string stem = upper(name);
    while (stem.size() > 1 && std::isdigit(static_cast<unsigned char>(stem.back()))) stem.pop_back();
    for (std::string_view n : {"SOURCETEXTURE", "SCENETEXTURE", "SCREENTEXTURE", "SCENECOLOR", "SRCCOLOR", "SCENE",
                               "INPUTTEXTURE", "BACKBUFFER", "SCENEMAP", "SCREENMAP", "FRAMEBUFFER", "RENDERTARGETTEXTURE",
                               "RENDERTARGET", "RENDERTEXTURE"})
        if (stem == n) return true;
    return false;
}

std::optional<HostBinding> hostBindingFor(const ParameterDesc& p) {
    std::optional<HostBinding> b;
    if (!p.semantic.empty()) {
        b = parseHostSemantic(p.semantic);
        // FX Composer's light parameters: `float3 Dir : DIRECTION < string Object = "DirectionalLight0"; >`.
        if (!b && annotatesALight(p)) {
            const std::string s = upper(p.semantic);
            if (s == "DIRECTION") b = bindingTo(HostValue::LightDirection);
            else if (s == "POSITION") b = bindingTo(HostValue::LightPosition);
            else if (s == "DIFFUSE" || s == "COLOR") b = bindingTo(HostValue::LightColor);
        }
    } else if (!p.defaultValue || upper(p.name) == "PARABOLOIDBASIS") {
        // By name only when the file gives no value: an author's default stands.
        b = parseName(p.name);
        if (b) b->source = HostBindingSource::Name;
    }
    if (!b || !typeHolds(b->value, p.type)) return std::nullopt;
    // The host's light is a stand-in for the scene's: an author's own light value stands.
    const bool light = b->value == HostValue::LightDirection || b->value == HostValue::LightPosition ||
                       b->value == HostValue::LightColor;
    if (light && p.defaultValue) return std::nullopt;
    return b;
}

namespace {

// The components a swizzle names, when they are contiguous and in order (".yzw", ".rg"):
// {first, count}; nullopt for ".yx", ".xz", ".xrg" or one past `columns`.
std::optional<std::pair<uint8_t, uint8_t>> contiguousComponents(std::string_view swizzle, uint8_t columns) {
    if (swizzle.empty() || swizzle.size() > columns) return std::nullopt;
    for (std::string_view set : {"xyzw", "rgba"}) {
        const size_t first = set.find(swizzle[0]);
        if (first == std::string_view::npos) continue;
        for (size_t i = 0; i < swizzle.size(); ++i)
            if (set.find(swizzle[i]) != first + i) return std::nullopt;
        if (first + swizzle.size() > columns) return std::nullopt;
        return std::pair{uint8_t(first), uint8_t(swizzle.size())};
    }
    return std::nullopt;
}

// `#define ViewportSize Parameters0.xy`: binds the components of Parameters0 (see
// resolveHostBindings in the header).
void bindMacroAlias(EffectDesc& effect, const ObjectMacro& macro) {
    const auto& body = macro.body;
    if (body.size() != 1 && !(body.size() == 3 && body[1] == ".")) return;
    const uint32_t index = effect.findParameter(body[0]);
    if (index == kNoIndex) return;
    ParameterDesc& p = effect.parameters[index];
    if (!p.semantic.empty() || p.hostBinding || (p.type.base != BaseType::Float && p.type.base != BaseType::Half) ||
        p.type.arraySize != 0)
        return;
    std::optional<HostBinding> b = parseName(macro.name);
    if (!b) return;
    ValueType aliased = p.type;
    if (body.size() == 3) {
        if (p.type.isMatrix()) return;
        const auto components = contiguousComponents(body[2], p.type.columns);
        if (!components) return;
        aliased.columns = components->second;
        if (aliased.columns != p.type.columns) {
            b->firstComponent = components->first;
            b->componentCount = components->second;
        }
    }
    if (!typeHolds(b->value, aliased)) return;
    // As by name: the host's light is a stand-in for the scene's, an author's own stands.
    const bool light = b->value == HostValue::LightDirection || b->value == HostValue::LightPosition ||
                       b->value == HostValue::LightColor;
    if (light && p.defaultValue) return;
    b->source = HostBindingSource::Macro;
    b->macro = macro.name;
    p.hostBinding = std::move(b);
}

}  // namespace

void resolveHostBindings(EffectDesc& effect, const std::vector<ObjectMacro>& macros) {
    for (ParameterDesc& p : effect.parameters) p.hostBinding = hostBindingFor(p);
    for (const ObjectMacro& macro : macros) bindMacroAlias(effect, macro);
}

std::string hostSemanticName(const HostBinding& b) {
    std::string name;
    for (const auto& sp : kMatrixSpellings)
        if (sp.value == b.value) {
            name = std::string(sp.text);
            break;
        }
    if (name.empty())
        for (const auto& sp : kOtherSpellings)
            if (sp.value == b.value) {
                name = std::string(sp.text);
                break;
            }
    switch (b.variant) {
        case MatrixVariant::Plain: break;
        case MatrixVariant::Inverse: name += "INVERSE"; break;
        case MatrixVariant::Transpose: name += "TRANSPOSE"; break;
        case MatrixVariant::InverseTranspose: name += "INVERSETRANSPOSE"; break;
    }
    return name;
}

std::string likelyMisspeltHostSemantic(std::string_view semantic) {
    const std::string s = upper(semantic);
    if (s.size() < 4 || parseUpper(s, false)) return {};
    for (std::string_view known : kKnownUnbound)
        if (s == known) return {};
    // Every bound spelling with its variants: a typo in "WorldViewProjectionInverse" is near
    // that, not near "WorldViewProjection".
    std::vector<std::string> candidates;
    for (const auto& sp : kMatrixSpellings) {
        candidates.emplace_back(sp.text);
        for (std::string_view suffix : {"INVERSE", "TRANSPOSE", "INVERSETRANSPOSE"})
            candidates.push_back(std::string(sp.text) + std::string(suffix));
    }
    for (const auto& sp : kOtherSpellings) candidates.emplace_back(sp.text);
    std::vector<std::string_view> views(candidates.begin(), candidates.end());
    for (std::string_view known : kKnownUnbound) views.push_back(known);
    const std::string best = closestMatch(s, views);
    if (best.empty()) return {};
    // closestMatch allows a third of the word; a semantic typo is one or two characters.
    if (std::find(std::begin(kKnownUnbound), std::end(kKnownUnbound), best) != std::end(kKnownUnbound)) return {};
    const size_t distance = editDistance(s, best);
    if (distance > 2 || distance * 5 > s.size()) return {};
    return best;
}

SceneInputs sceneInputsOf(const EffectDesc& effect, const TechniqueDesc& technique) {
    SceneInputs in;
    for (const ScriptStep& step : technique.script) in.scriptDrawsScene = in.scriptDrawsScene || step.op == ScriptStep::Op::DrawScene;
    for (uint32_t i = 0; i < effect.textures.size(); ++i)
        if (isSceneInputTexture(effect.textures[i])) in.textures.push_back(i);
    return in;
}

PixelToTexelConversions pixelToTexelConversions(const EffectDesc& effect) {
    PixelToTexelConversions out;
    for (uint32_t i = 0; i < effect.parameters.size(); ++i) {
        const ParameterDesc& target = effect.parameters[i];
        const Annotation* a = findAnnotation(target.annotations, kConvertPixelsToTexels);
        if (!a) continue;
        const uint32_t source = effect.findParameter(a->value.text);
        const auto isFloatVector = [](const ValueType& t) {
            return (t.base == BaseType::Float || t.base == BaseType::Half) && !t.isMatrix() && t.columns >= 2;
        };
        std::string problem;
        if (source == kNoIndex)
            problem = "names no parameter of the effect";
        else if (!isFloatVector(target.type) || !(effect.parameters[source].type == target.type))
            problem = "needs both parameters to be float2/float4 (or arrays of them) of one type";
        if (!problem.empty()) {
            out.problems.emplace_back(a->location, std::string("annotation ConvertPixelsToTexels = \"") + a->value.text + "\" on '" +
                                                       target.name + "' " + problem + "; the host leaves '" + target.name + "' as it is");
            continue;
        }
        out.conversions.push_back({i, source});
    }
    return out;
}

namespace {
// The last word of a name, upper case: "layer1Offset" OFFSET, "g_fDepthBias" BIAS,
// "LightShaftZ" Z, "lights[0].Direction" DIRECTION, "SCREEN_OFFSET" OFFSET.
std::string lastWordOf(std::string_view name) {
    if (const size_t cut = name.find_last_of(".]"); cut != std::string_view::npos) name = name.substr(cut + 1);
    const auto isUpper = [&](size_t i) { return std::isupper(static_cast<unsigned char>(name[i])) != 0; };
    size_t end = name.size();
    while (end > 0 && std::isdigit(static_cast<unsigned char>(name[end - 1]))) --end;
    if (end == 0) return {};
    size_t start = end - 1;
    if (isUpper(start)) {
        while (start > 0 && isUpper(start - 1)) --start;  // "SCREEN_OFFSET", "LightShaftZ"
    } else {
        while (start > 0 && std::islower(static_cast<unsigned char>(name[start - 1]))) --start;
        if (start > 0 && isUpper(start - 1)) --start;  // "layer1Offset", "g_fDepthBias"
    }
    return upper(name.substr(start, end - start));
}

// An offset, bias, shift, angle, phase or single coordinate is added to something, so its
// neutral value is 0, not the 1 that a factor needs (a shaft at z + 1 sits on the far plane
// and divides by zero; a texture offset of 1 clamps every sample to the edge).
bool namesAnAdditiveQuantity(std::string_view name) {
    const std::string word = lastWordOf(name);
    for (std::string_view additive : {"OFFSET", "OFFSETS", "BIAS", "SHIFT", "ANGLE", "ROTATION", "PHASE", "DELTA",
                                      "DISPLACEMENT", "X", "Y", "Z"})
        if (word == additive) return true;
    return false;
}

// A threshold is a level in 0..1 that values are compared against: at 1 nothing passes (a
// bloom extract divides by 1 - threshold), at 0 everything does; the preview takes the middle.
bool namesAThreshold(std::string_view name) { return lastWordOf(name) == "THRESHOLD"; }

// A direction is a unit vector: (1,1,1) is not one, and a spot light's cone test against it
// fails everywhere. Unset positions preview at (1,1,1), so an unset direction previews as the
// one from there to the origin, where the host's mesh is.
bool namesADirection(std::string_view name) {
    const std::string word = lastWordOf(name);
    return word == "DIRECTION" || word == "DIR";
}
}  // namespace

std::optional<std::vector<double>> previewValue(const ParameterDesc& p) {
    const ValueType& t = p.type;
    const bool hostSetsAll = p.hostBinding && p.hostBinding->wholeParameter();
    if (p.defaultValue || hostSetsAll || !t.isNumeric() || findAnnotation(p.annotations, kConvertPixelsToTexels))
        return std::nullopt;
    const uint32_t count = t.componentCount();
    if (t.isMatrix()) {
        if (t.base != BaseType::Float && t.base != BaseType::Half) return std::nullopt;
        std::vector<double> v(count, 0.0);
        const uint32_t perMatrix = uint32_t(t.rows) * t.columns;
        for (uint32_t m = 0; m < std::max(1u, t.arraySize); ++m)
            for (uint32_t d = 0; d < std::min<uint32_t>(t.rows, t.columns); ++d) v[m * perMatrix + d * t.columns + d] = 1.0;
        return v;
    }
    if (t.base != BaseType::Float && t.base != BaseType::Half) return std::nullopt;
    if (namesADirection(p.name) && (t.columns == 3 || t.columns == 4) && t.rows <= 1) {
        const double towardsOrigin = -1.0 / std::sqrt(3.0);
        std::vector<double> v(count, towardsOrigin);
        if (t.columns == 4)  // w = 0: a direction, not a point
            for (size_t w = 3; w < v.size(); w += 4) v[w] = 0.0;
        return v;
    }
    double value = namesAnAdditiveQuantity(p.name) ? 0.0 : namesAThreshold(p.name) ? 0.5 : 1.0;
    const auto bound = [&](std::string_view name) -> std::optional<double> {
        const Annotation* a = findAnnotation(p.annotations, name);
        if (!a || a->value.numbers.empty()) return std::nullopt;
        return a->value.numbers[0];
    };
    if (auto lo = bound("UIMin"); lo && value < *lo) value = *lo;
    if (auto hi = bound("UIMax"); hi && value > *hi) value = *hi;
    return std::vector<double>(count, value);
}

const std::vector<HostSemanticRow>& hostSemanticTable() {
    static const std::vector<HostSemanticRow> rows = {
        {"WORLD", "", "the object's world transform", true},
        {"VIEW", "", "the camera's view transform", true},
        {"PROJECTION", "PROJ", "the camera's projection (D3D clip space, z in 0..1)", true},
        {"WORLDVIEW", "", "VIEW * WORLD", true},
        {"VIEWPROJECTION", "VIEWPROJ", "PROJECTION * VIEW", true},
        {"WORLDVIEWPROJECTION", "WORLDVIEWPROJ, WVP", "PROJECTION * VIEW * WORLD", true},
        {"PARABOLOIDBASIS", "", "inverse of the reflector's world transform (dual paraboloid maps)", false},
        {"CAMERAPOSITION", "VIEWPOSITION, EYEPOSITION", "eye position in world space (float4: w = 1)", false},
        {"CAMERADIRECTION", "VIEWDIRECTION", "unit forward vector of the camera in world space", false},
        {"CAMERANEAR", "NEARCLIP", "near plane distance", false},
        {"CAMERAFAR", "FARCLIP", "far plane distance", false},
        {"TIME", "", "seconds since the start (--time, advancing with --frames/--fps)", false},
        {"ELAPSEDTIME", "", "seconds since the previous frame (1/fps in a sequence, else 0)", false},
        {"VIEWPORTPIXELSIZE", "VIEWPORTSIZE", "width, height (float4 adds 1/width, 1/height)", false},
        {"LIGHTDIRECTION", "DIRECTIONALLIGHTDIRECTION, DIRECTION with Object=\"...Light...\"",
         "the host's default light, the direction its light travels (unit, float4: w = 0)", false},
        {"LIGHTPOSITION", "POSITION with Object=\"...Light...\"", "the default light's position (float4: w = 1)", false},
        {"LIGHTCOLOR", "LIGHTDIFFUSE, DIRECTIONALLIGHTDIFFUSE, DIFFUSE/COLOR with Object=\"...Light...\"",
         "the default light's colour (white)", false},
    };
    return rows;
}

}  // namespace fxrt
