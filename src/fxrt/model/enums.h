// fxrt model enums: every name an effect file can spell, as a typed value.
//
// One table per enum (enums.cpp) gives each value its canonical name, the one fxrt
// writes (JSON, reflection). Names are the D3D9 effect spellings. enumFromString() is
// case-insensitive, as D3D9 effect state values are; dialect spellings (D3D10's
// SRC_ALPHA, D3DCMP_LESSEQUAL, ...) are mapped by the parser, not here.
#pragma once

#include <cstdint>
#include <optional>
#include <string_view>
#include <vector>

namespace fxrt {

enum class BaseType : uint8_t { Bool, Int, UInt, Half, Float, Double, String, Texture, Sampler, Struct };
enum class TextureKind : uint8_t { Unspecified, Texture1D, Texture2D, Texture3D, TextureCube, Texture2DArray };
enum class RenderTargetKind : uint8_t { Color, DepthStencil };
enum class PixelFormat : uint8_t {
    RGBA8, RGBA8_SRGB, RGBA16F, RGBA32F, R32F, RG16F, RG32F, Depth16, Depth24Stencil8, Depth32F,
    R8, RG8, R16, RG16, RGBA16, RGB10A2, R16F, RG11B10F
};
enum class Filter : uint8_t { None, Point, Linear, Anisotropic };
enum class AddressMode : uint8_t { Wrap, Mirror, Clamp, Border, MirrorOnce };
enum class CompareFunc : uint8_t { Never, Less, Equal, LessEqual, Greater, NotEqual, GreaterEqual, Always };
enum class CullMode : uint8_t { None, CW, CCW };
enum class FillMode : uint8_t { Point, Wireframe, Solid };
enum class Blend : uint8_t {
    Zero, One, SrcColor, InvSrcColor, SrcAlpha, InvSrcAlpha, DestAlpha, InvDestAlpha,
    DestColor, InvDestColor, SrcAlphaSat, BlendFactor, InvBlendFactor
};
enum class BlendOp : uint8_t { Add, Subtract, RevSubtract, Min, Max };
enum class StencilOp : uint8_t { Keep, Zero, Replace, IncrSat, DecrSat, Invert, Incr, Decr };
enum class ShaderStage : uint8_t { Vertex, Pixel, Geometry, Hull, Domain, Compute };
enum class ShaderSourceKind : uint8_t { Hlsl, Asm, Null };
enum class TechniqueSyntax : uint8_t { D3D9, D3D10, D3D11 };

inline constexpr uint32_t kShaderStageCount = 6;

// Canonical name of a value ("LessEqual", "CCW", "Texture2D", "Vertex", ...).
std::string_view toString(BaseType);
std::string_view toString(TextureKind);
std::string_view toString(RenderTargetKind);
std::string_view toString(PixelFormat);
std::string_view toString(Filter);
std::string_view toString(AddressMode);
std::string_view toString(CompareFunc);
std::string_view toString(CullMode);
std::string_view toString(FillMode);
std::string_view toString(Blend);
std::string_view toString(BlendOp);
std::string_view toString(StencilOp);
std::string_view toString(ShaderStage);
std::string_view toString(ShaderSourceKind);
std::string_view toString(TechniqueSyntax);

// Case-insensitive parse of a canonical name; nullopt when unknown.
template <class E> std::optional<E> enumFromString(std::string_view name);
// All canonical names of an enum in value order (for "did you mean" and JSON Schema).
template <class E> std::vector<std::string_view> enumNames();

}  // namespace fxrt
