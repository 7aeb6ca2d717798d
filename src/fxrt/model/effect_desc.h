// fxrt model: the one plain-data description of an effect.
//
// Both front ends (.fx parser and JSON loader) produce an EffectDesc; the compiler,
// the JSON writer, reflection and the GL runtime consume it. It holds no GL, glslang or
// JSON types and no behaviour beyond small helpers. Cross references are typed indices
// (resolved once by the front end), never names looked up later. Every field that the
// user can misspell is an enum here: strings stop at the parser.
//
// Render and sampler states are std::optional: "not set in the file". The runtime
// resolves an unset state to the Direct3D 9 default (gl/pipeline_state.cpp), so a
// pass never inherits state from the pass drawn before it.
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "fxrt/core/diagnostic.h"
#include "fxrt/model/enums.h"
#include "fxrt/model/host_binding.h"
#include "fxrt/model/shader_profile.h"

namespace fxrt {

inline constexpr uint32_t kNoIndex = UINT32_MAX;

// The type of a parameter, annotation or value: float4x4 is {Float, rows 4, columns 4},
// float3 is {Float, 1, 3}, a texture is {Texture, textureKind}.
struct ValueType {
    BaseType base = BaseType::Float;
    uint8_t rows = 1;     // > 1 only for matrices
    uint8_t columns = 1;  // vector size, or matrix column count
    uint32_t arraySize = 0;  // 0: not an array
    TextureKind textureKind = TextureKind::Unspecified;  // for BaseType::Texture/Sampler

    bool isNumeric() const;
    bool isMatrix() const { return rows > 1; }
    uint32_t componentCount() const;  // rows * columns * max(arraySize, 1)
    friend bool operator==(const ValueType&, const ValueType&) = default;
};

// A typed constant: a default value or an annotation value. Numbers are stored row-major
// as doubles (exact for every int and float an effect can hold); `text` holds strings.
struct Value {
    ValueType type;
    std::vector<double> numbers;
    std::string text;
    friend bool operator==(const Value&, const Value&) = default;
};

struct Annotation {
    std::string name;
    Value value;
    SourceLocation location;
};

// A uniform parameter of the effect (a global the host can set).
struct ParameterDesc {
    std::string name;
    ValueType type;
    std::string semantic;  // as written ("WorldViewProjection"); matched case-insensitively
    std::vector<Annotation> annotations;
    std::optional<Value> defaultValue;
    bool shared = false;  // D3D `shared` keyword (effect pools)
    std::string constantBuffer;  // D3D10 `cbuffer` it was declared in ("" = the global block)
    // What the host sets it to, read from the semantic or the name once by the loader
    // (resolveHostBindings, model/host_semantics.h); nullopt: the host leaves it alone.
    std::optional<HostBinding> hostBinding;
    SourceLocation location;
};

// What a texture's storage is when the effect declares it as a render target
// (FX Composer convention: semantic RENDERCOLORTARGET / RENDERDEPTHSTENCILTARGET).
struct RenderTargetDesc {
    RenderTargetKind kind = RenderTargetKind::Color;
    PixelFormat format = PixelFormat::RGBA8;
    // Either a fixed size or a ratio of the viewport (FX Composer's ViewportRatio).
    uint32_t width = 0, height = 0;
    float viewportRatio[2] = {1.0f, 1.0f};
    bool sizeFromViewport = false;
    uint32_t layers = 1;  // 6 for a cube target, > 1 for a 2D array
    uint32_t mipLevels = 1;
};

struct TextureDesc {
    std::string name;
    TextureKind kind = TextureKind::Unspecified;
    std::string semantic;
    std::vector<Annotation> annotations;
    // File to load, relative to the effect file (ResourceName annotation or JSON "file").
    std::string resourceFile;
    std::optional<RenderTargetDesc> renderTarget;
    SourceLocation location;
};

struct SamplerDesc {
    std::string name;
    TextureKind kind = TextureKind::Unspecified;  // sampler2D, samplerCUBE, ... or from use
    // An untyped D3D9 `sampler` that took its kind from its texture's declaration (a type
    // annotation): the intrinsic sampling it (tex2D, texCUBE) decides what fxc compiles.
    bool kindFromTexture = false;
    bool d3d10SamplerState = false;               // `SamplerState S {...}`: texture set in code
    uint32_t texture = kNoIndex;                  // index into EffectDesc::textures
    std::optional<Filter> minFilter, magFilter, mipFilter;
    std::optional<AddressMode> addressU, addressV, addressW;
    std::optional<std::array<float, 4>> borderColor;
    std::optional<uint32_t> maxAnisotropy;
    std::optional<float> mipLodBias;
    std::optional<uint32_t> maxMipLevel;
    std::optional<CompareFunc> comparisonFunc;  // D3D10 comparison samplers
    std::optional<float> minLod, maxLod;        // D3D10 MinLOD / MaxLOD
    std::optional<bool> srgbTexture;            // D3D9 SRGBTexture: decode sRGB when sampling
    std::vector<Annotation> annotations;
    SourceLocation location;
};

// Every render state of D3D9 (and the D3D10/11 state blocks folded onto them) that has a
// GL meaning. Unset = D3D9 default, applied by the runtime.
struct StencilFace {
    std::optional<CompareFunc> func;
    std::optional<StencilOp> fail, depthFail, pass;
};

struct RenderState {
    std::optional<CullMode> cullMode;
    std::optional<FillMode> fillMode;
    std::optional<bool> zEnable, zWriteEnable;
    std::optional<CompareFunc> zFunc;
    std::optional<float> depthBias, slopeScaleDepthBias;
    std::optional<bool> depthClipEnable;  // D3D10 DepthClipEnable
    std::optional<bool> scissorTestEnable;

    std::optional<bool> alphaBlendEnable, separateAlphaBlendEnable;
    std::optional<Blend> srcBlend, destBlend, srcBlendAlpha, destBlendAlpha;
    std::optional<BlendOp> blendOp, blendOpAlpha;
    std::optional<std::array<float, 4>> blendFactor;
    std::optional<uint8_t> colorWriteMask;  // bit 0 red, 1 green, 2 blue, 3 alpha
    // Render targets 1..7 (index 0 is target 1): D3D10/11 BlendEnable[i] and
    // RenderTargetWriteMask[i], D3D9 ColorWriteEnable1..3. Unset: what target 0 has (D3D9
    // blends every target alike; a D3D10 blend state block sets all of them).
    std::array<std::optional<bool>, 7> targetBlendEnable{};
    std::array<std::optional<uint8_t>, 7> targetColorWriteMask{};
    std::optional<bool> alphaToCoverageEnable;

    std::optional<bool> alphaTestEnable;
    std::optional<CompareFunc> alphaFunc;
    std::optional<float> alphaRef;  // 0..1 (D3D9's 0..255 is divided by 255 by the parser)

    std::optional<bool> stencilEnable, twoSidedStencilMode;
    std::optional<uint32_t> stencilRef, stencilMask, stencilWriteMask;
    StencilFace stencilFront;  // D3D9 Stencil*; D3D10 FrontFace*
    StencilFace stencilBack;   // D3D9 Ccw*;     D3D10 BackFace*

    std::optional<bool> srgbWriteEnable;
    // D3D9 MultiSampleAntialias / D3D10 MultisampleEnable, and AntialiasedLineEnable.
    std::optional<bool> multisampleEnable, antialiasedLineEnable;
};

// One shader of a pass: `VertexShader = compile vs_2_0 VS(1, true);` or
// `SetPixelShader(CompileShader(ps_4_0, PS()))`.
struct ShaderDesc {
    ShaderStage stage = ShaderStage::Vertex;
    ShaderSourceKind kind = ShaderSourceKind::Hlsl;  // Hlsl, Asm, Null
    std::string entryPoint;
    std::string profile;  // "vs_2_0", "ps_4_0", ... as written
    // The front end's reading of `profile`; nullopt when fxc knows no such profile (the
    // compiler reports that, with the nearest name).
    std::optional<ShaderProfile> resolvedProfile;
    // Uniform arguments of the entry point as HLSL expressions ("1", "true", "NumLights").
    std::vector<std::string> uniformArguments;
    SourceLocation location;
};

// Where a pass draws. Empty colorTargets + no depthTarget = the host's framebuffer.
struct TargetBinding {
    uint32_t texture = kNoIndex;  // index into EffectDesc::textures (a render target)
    int32_t layer = -1;           // -1: the whole texture (layered rendering); else face/layer
};

struct PassTargets {
    std::vector<TargetBinding> colorTargets;
    std::optional<TargetBinding> depthTarget;
    std::optional<std::array<float, 4>> clearColor;  // clear colour targets before drawing
    std::optional<float> clearDepth;                 // clear depth before drawing
    std::optional<uint32_t> clearStencil;
    // The pass Script names no target, only clears: draw into the targets in force (the
    // technique Script's, else the host's) instead of the host's.
    bool keepCurrentTargets = false;
};

// A reason a pass cannot run on OpenGL (fixed-function pass, asm shader, state with no
// GL meaning, ...). The technique is then reported not runnable, the effect still loads.
struct Unsupported {
    SourceLocation location;
    std::string reason;
};

// What a pass draws (FX Composer / SAS pass Script `Draw=`): the host's geometry (the
// default, and `Draw=Geometry`), a full-screen quad (`Draw=Buffer`: POSITION in clip space,
// TEXCOORD0 (0,0) at the top left), or nothing (a pass Script without Draw: clears only).
enum class PassDraw : uint8_t { Geometry, Buffer, Nothing };

// One command of a technique's SAS Script, resolved: targets and parameters are indices.
// Run in order by the runtime; without a technique Script the passes run in order.
struct ScriptStep {
    enum class Op : uint8_t {
        ColorTarget,   // RenderColorTarget<slot>=name[layer] (target unset: the host's)
        DepthTarget,   // RenderDepthStencilTarget=name (unset: the host's)
        Clear,         // Clear=Color|Depth|Stencil with the ClearSet* value in force
        RunPass,       // Pass=name
        LoopByCount,   // LoopByCount=parameter or literal count
        LoopGetIndex,  // LoopGetIndex=parameter: receives the loop's index
        LoopEnd,
        DrawScene,     // ScriptExternal=color: the host draws the scene this effect post-processes
    };
    Op op = Op::RunPass;
    uint32_t slot = 0;
    std::optional<TargetBinding> target;
    std::optional<std::array<float, 4>> clearColor;
    std::optional<float> clearDepth;
    std::optional<uint32_t> clearStencil;
    uint32_t pass = kNoIndex;       // RunPass: index into the technique's passes
    uint32_t parameter = kNoIndex;  // LoopByCount (count from its value) / LoopGetIndex
    uint32_t count = 0;             // LoopByCount with a literal or the parameter's default
    SourceLocation location;
};

struct PassDesc {
    std::string name;
    std::vector<Annotation> annotations;
    std::vector<ShaderDesc> shaders;  // at most one per stage
    RenderState renderState;
    std::optional<PassTargets> targets;
    PassDraw draw = PassDraw::Geometry;
    std::vector<Unsupported> unsupported;
    SourceLocation location;

    const ShaderDesc* shader(ShaderStage stage) const;
};

struct TechniqueDesc {
    std::string name;
    TechniqueSyntax syntax = TechniqueSyntax::D3D9;  // technique / technique10 / technique11
    std::vector<Annotation> annotations;
    std::vector<PassDesc> passes;
    std::vector<ScriptStep> script;  // SAS technique Script; empty: the passes in order
    SourceLocation location;
};

// The effect's STANDARDSGLOBAL parameter (SAS): what kind of effect this is and which
// technique a SAS host runs.
enum class ScriptClass : uint8_t { Object, Scene, SceneOrObject };
enum class ScriptOrder : uint8_t { Standard, PreProcess, PostProcess };
struct SasGlobal {
    ScriptClass scriptClass = ScriptClass::Object;
    ScriptOrder scriptOrder = ScriptOrder::Standard;
    uint32_t technique = kNoIndex;  // its Script's `Technique=name`; kNoIndex: the first runnable
    SourceLocation location;
};

// The HLSL translation unit of the effect as glslang must see it: preprocessed, effect-only
// syntax (techniques, annotations, state blocks, D3D9 texture/sampler declarations) removed,
// positions kept: `#line N "file"` directives plus original columns, so a glslang message at
// (line, col) of this text is a position in the user's file.
struct HlslSource {
    // A parameter the HLSL assigns (fxc allows it, glslang does not) is declared in `text`
    // as `NAME` + this suffix, the uniform, plus `static T NAME = NAME_fxrtUniform;`, the copy
    // the code uses; reflected names drop the suffix again.
    static constexpr std::string_view kUniformCopySuffix = "_fxrtUniform";
    std::string text;
    // Every file that went into the text (the effect file first, then includes), for the
    // compile cache key and the hot-reload watcher.
    std::vector<std::string> files;
};

struct EffectDesc {
    std::string path;  // the file it came from ("" when built in memory)
    std::vector<ParameterDesc> parameters;
    std::vector<TextureDesc> textures;
    std::vector<SamplerDesc> samplers;
    std::vector<TechniqueDesc> techniques;
    std::vector<Annotation> annotations;  // effect-level (e.g. STANDARDSGLOBAL's)
    HlslSource hlsl;
    std::vector<std::string> defines;  // "NAME" or "NAME=VALUE" passed to the preprocessor
    std::optional<SasGlobal> sas;      // present when a parameter has semantic STANDARDSGLOBAL

    uint32_t findParameter(std::string_view name) const;  // kNoIndex when absent
    uint32_t findTexture(std::string_view name) const;
    uint32_t findSampler(std::string_view name) const;
    uint32_t findTechnique(std::string_view name) const;
};

const Annotation* findAnnotation(const std::vector<Annotation>& annotations, std::string_view name);

}  // namespace fxrt
