// fxrt compile: the result of compiling an effect, as plain data.
//
// A CompiledEffect is a pure value (no GL, no glslang types): per pass and stage the
// SPIR-V and the GLSL 4.50 that GL links, plus the reflection the runtime binds by:
// the parameter block layout(s), a texture unit per sampler, vertex inputs by semantic.
// It can be tested without a GL context and printed by `fxrt reflect`.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "fxrt/model/effect_desc.h"

namespace fxrt {

// One member of a uniform block, with the layout the GLSL declares (std140).
struct BlockMember {
    std::string name;
    uint32_t parameter = kNoIndex;  // index into EffectDesc::parameters
    ValueType type;
    uint32_t offset = 0;       // bytes from the start of the block
    uint32_t size = 0;         // bytes occupied, including array/matrix padding
    uint32_t arrayStride = 0;  // 0 when not an array
    uint32_t matrixStride = 0; // 0 when not a matrix
    bool rowMajor = false;     // matrix storage: HLSL's default packing becomes row_major
};

// A uniform block: D3D9's implicit $Global, or a D3D10 cbuffer. Every stage of every
// pass declares the same layout, so one buffer per block serves the whole effect.
struct ParameterBlockLayout {
    std::string name;       // "$Global" or the cbuffer's name
    std::string glslName;   // the block name in the generated GLSL ("_Global")
    uint32_t binding = 0;   // GL uniform-buffer binding point
    uint32_t size = 0;      // bytes
    std::vector<BlockMember> members;
};

// A sampler the GLSL declares, with the texture unit it is bound to.
struct SamplerBinding {
    uint32_t sampler = kNoIndex;  // index into EffectDesc::samplers (its states)
    // Index into EffectDesc::textures: a D3D9 sampler's `Texture = <T>`, or for D3D10 code
    // (`T.Sample(S, uv)`) the texture the shader pairs with the sampler state.
    uint32_t texture = kNoIndex;
    uint32_t textureUnit = 0;
    TextureKind kind = TextureKind::Texture2D;  // what the shader samples: 2D, cube, 3D
    std::string glslName;
};

// A vertex attribute the pass reads, matched to mesh data by semantic.
struct VertexInput {
    std::string semantic;  // normalised: upper case with index ("POSITION0", "TEXCOORD1")
    std::string name;      // the HLSL name
    ValueType type;
    uint32_t location = 0;
};

// A stage input or output that is not a builtin, located by its semantic (HLSL links stages by
// semantic; fxrt gives a consumer the locations its producer's outputs got).
struct ShaderVarying {
    std::string semantic;  // normalised ("TEXCOORD0")
    std::string name;      // the variable in the GLSL
    ValueType type;
    uint32_t location = 0;
    uint32_t locationCount = 1;
    bool patch = false;    // tessellation per-patch variable
};

struct CompiledShader {
    ShaderStage stage = ShaderStage::Vertex;
    std::string entryPoint;
    std::string profile;
    std::vector<uint32_t> spirv;
    std::string glsl;  // GLSL 4.50 core, ready for glShaderSource
    // 128-bit content hash of `glsl` (32 hex digits): what the GL runtime keys a shared
    // linked program on, instead of the whole texts.
    std::string glslHash;
    // The function glslang compiled: entryPoint itself, or the generated wrapper that passes a
    // pass's uniform arguments (`compile vs_2_0 VS(1, true)`). For `fxrt compile` dumps/tools.
    std::string glslangEntryPoint;
    std::vector<ShaderVarying> inputs;   // vertex attributes for a vertex shader
    std::vector<ShaderVarying> outputs;  // fragment outputs by target index for a pixel shader
};

struct CompiledPass {
    std::string name;
    // Index into CompiledEffect::shaders per stage present (shared shaders compile once).
    std::vector<uint32_t> shaders;
    std::vector<VertexInput> vertexInputs;
    std::vector<SamplerBinding> samplers;  // those this pass samples
    std::vector<bool> parameterUsed;       // per EffectDesc::parameters entry
    // What geometry the pass's vertex shader expects when the effect does not say (no SAS
    // Script): one that reads POSITION and no matrix parameter, in no stage before the
    // rasterizer, transforms nothing: it is drawn a full-screen quad, as D3D post-processing
    // hosts do (XNA/MonoGame and DigitalRune post-processors, the DXSDK PostProcess sample),
    // in clip space, or in pixels when the vertex shader also reads the viewport size
    // (`Position.xy /= ViewportSize`). One that reads no vertex input at all (positions made
    // from SV_VertexID, the D3D11 full-screen idiom) and feeds no geometry or tessellation
    // stage is drawn four vertices as a triangle strip: a quad from ids 0-3, or the
    // oversized-triangle trick's ids 0-2 (the fourth triangle falls outside the screen).
    enum class ScreenSpace : uint8_t { No, ClipSpace, Pixels, FromVertexId };
    ScreenSpace screenSpace = ScreenSpace::No;
    // A pass with a hull shader draws patches of this many control points (its
    // `InputPatch<T, N>`); 0 without tessellation. A host draws a triangle mesh as 3-point
    // patches, as a D3D11 application sets a 3-control-point patch list for the same buffers.
    uint32_t patchControlPoints = 0;
    // A stage before the rasterizer picks the target layer or viewport (SV_RenderTargetArrayIndex,
    // SV_ViewportArrayIndex): the pass renders into a cube map or texture array in one draw
    // (the DXSDK's CubeMapGS), an off-screen capture, not a picture of its own.
    bool layered = false;
    // Its geometry shader takes `triangleadj` input (D3D10 silhouette fins, shadow volumes): the
    // host draws its triangles with their neighbours (GL_TRIANGLES_ADJACENCY, Mesh::adjacency).
    bool triangleAdjacency = false;
    bool runnable = true;
    std::vector<Unsupported> notRunnable;  // why not, when !runnable
};

struct CompiledTechnique {
    std::string name;
    std::vector<CompiledPass> passes;
    bool runnable = true;  // every pass runnable
    // False when CompileOptions::techniques left it out: no shaders, not runnable, and its
    // passes say so; compile again with it listed to use it.
    bool compiled = true;
};

struct CompiledEffect {
    EffectDesc desc;  // the model it was compiled from (states, targets, annotations)
    std::vector<ParameterBlockLayout> blocks;
    std::vector<CompiledShader> shaders;
    std::vector<CompiledTechnique> techniques;  // parallel to desc.techniques
    // The HLSL unit every stage was compiled from (sampler declarations + the effect's cleaned
    // HLSL + generated entry points), for tools, debugging and the command-line-tool baseline.
    std::string glslangSource;
};

}  // namespace fxrt
