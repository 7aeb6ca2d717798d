// fxrt parse: the tables of effect state names (D3D9 render and sampler states, D3D10/11
// state blocks) and how each value spelling maps onto the model's typed fields.
//
// The parser (fx_parser.cpp) reads the tokens of a value; the tables here say which kind of
// value a state takes and write the decoded value into RenderState / SamplerDesc. Names
// and enum values are case-insensitive; value spellings of D3D9 (LessEqual, D3DCMP_LESSEQUAL,
// 4) and D3D10 (LESS_EQUAL) all decode to the same enum. Nothing here reports errors: the
// parser does, with the candidate lists these tables provide.
#pragma once

#include <array>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "fxrt/model/effect_desc.h"

namespace fxrt {

enum class StateValueKind : uint8_t {
    Bool, Compare, Blend, BlendOp, StencilOp, Cull, Fill, Float, UInt, ColorMask, AlphaRef, Color,
    Filter, Address, D3D10Filter, D3D10Cull, DepthWriteMask, Texture
};

struct DecodedValue {
    bool b = false;
    double number = 0;
    uint32_t u = 0;
    int e = 0;  // enum index
    std::array<float, 4> color{};
    // D3D10Filter: the three filters and whether it is a comparison filter
    Filter minFilter = Filter::Point, magFilter = Filter::Point, mipFilter = Filter::Point;
    bool comparison = false;
    // Filter: an OpenGL-style name (FX Composer/CgFX `MinFilter = LinearMipMapLinear`) that
    // sets the mip filter too.
    bool setsMipFilter = false;
};

// D3D10 state blocks are collected first and folded into a pass on Set*State().
struct StateBlock {
    enum Kind : uint8_t { Blend, DepthStencil, Rasterizer } kind = Blend;
    RenderState state;
    // Rasterizer: CullMode is only known with FrontCounterClockwise (D3D10 cull semantics).
    int d3d10Cull = 3;  // 1 none, 2 front, 3 back (D3D10_CULL_*)
    bool frontCounterClockwise = false;
    std::vector<Unsupported> unsupported;
    SourceLocation location;
};

using RenderStateApply = void (*)(RenderState&, const DecodedValue&);
using SamplerStateApply = void (*)(SamplerDesc&, const DecodedValue&);
using BlockStateApply = void (*)(StateBlock&, const DecodedValue&);

struct RenderStateSpec {
    std::string_view name;
    StateValueKind kind;
    RenderStateApply apply;
};
struct SamplerStateSpec {
    std::string_view name;
    StateValueKind kind;
    SamplerStateApply apply;  // nullptr: accepted, no GL meaning (warning)
};
struct BlockStateSpec {
    std::string_view name;
    StateValueKind kind;
    BlockStateApply apply;
    bool indexed = false;  // per render target (BlendEnable[0]): only index 0 maps to GL state
};

const RenderStateSpec* findRenderState(std::string_view name);
const SamplerStateSpec* findSamplerState(std::string_view name);
const BlockStateSpec* findBlockState(StateBlock::Kind kind, std::string_view name);
// D3D9 pass states that exist but have no GL meaning (fixed function, shader constants...).
bool isFixedFunctionState(std::string_view name);

std::vector<std::string_view> renderStateNames();  // for "did you mean": mapped + fixed-function
std::vector<std::string_view> samplerStateNames();
std::vector<std::string_view> blockStateNames(StateBlock::Kind kind);

// Enum spelling -> index in the model enum for the value kind (Compare, Blend, ...), or -1.
int decodeEnumName(StateValueKind kind, std::string_view spelling);
// FX Composer and CgFX write sampler filters the OpenGL way (`LinearMipMapLinear`,
// `Nearest`): the min filter, and the mip filter when the name has one (GL_NEAREST and
// GL_LINEAR mean no mip mapping).
bool decodeGlFilter(std::string_view spelling, Filter& filter, std::optional<Filter>& mip);
// D3D's numeric value (D3DCMP_LESS = 2, ...) -> index, or -1.
int decodeEnumNumber(StateValueKind kind, int64_t number);
// The spellings listed in "expected one of" messages.
std::vector<std::string_view> enumSpellings(StateValueKind kind);
// D3D10 Filter = MIN_MAG_MIP_LINEAR / COMPARISON_... / ANISOTROPIC / a D3D10_FILTER number.
bool decodeD3D10Filter(std::string_view spelling, DecodedValue& out);
bool decodeD3D10Filter(int64_t number, DecodedValue& out);

// A D3D10 block folded into a pass's state, filling D3D10's defaults for what it leaves unset.
void finishStateBlock(StateBlock& block);
void foldStateBlock(const StateBlock& block, RenderState& into);

}  // namespace fxrt
