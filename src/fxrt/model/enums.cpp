#include "fxrt/model/enums.h"

#include <array>

#include "fxrt/core/diagnostic.h"

namespace fxrt {
namespace {

template <class E> struct Names;
#define FXRT_ENUM_NAMES(E, ...)                                                   \
    template <> struct Names<E> {                                                 \
        static constexpr std::string_view list[] = {__VA_ARGS__};                 \
    };                                                                            \
    std::string_view nameOf(E value) {                                            \
        auto i = static_cast<size_t>(value);                                      \
        return i < std::size(Names<E>::list) ? Names<E>::list[i] : "?";           \
    }

FXRT_ENUM_NAMES(BaseType, "Bool", "Int", "UInt", "Half", "Float", "Double", "String", "Texture", "Sampler", "Struct")
FXRT_ENUM_NAMES(TextureKind, "Unspecified", "Texture1D", "Texture2D", "Texture3D", "TextureCube", "Texture2DArray")
FXRT_ENUM_NAMES(RenderTargetKind, "Color", "DepthStencil")
FXRT_ENUM_NAMES(PixelFormat, "RGBA8", "RGBA8_SRGB", "RGBA16F", "RGBA32F", "R32F", "RG16F", "RG32F", "Depth16",
                "Depth24Stencil8", "Depth32F", "R8", "RG8", "R16", "RG16", "RGBA16", "RGB10A2", "R16F", "RG11B10F")
FXRT_ENUM_NAMES(Filter, "None", "Point", "Linear", "Anisotropic")
FXRT_ENUM_NAMES(AddressMode, "Wrap", "Mirror", "Clamp", "Border", "MirrorOnce")
FXRT_ENUM_NAMES(CompareFunc, "Never", "Less", "Equal", "LessEqual", "Greater", "NotEqual", "GreaterEqual", "Always")
FXRT_ENUM_NAMES(CullMode, "None", "CW", "CCW")
FXRT_ENUM_NAMES(FillMode, "Point", "Wireframe", "Solid")
FXRT_ENUM_NAMES(Blend, "Zero", "One", "SrcColor", "InvSrcColor", "SrcAlpha", "InvSrcAlpha", "DestAlpha",
                "InvDestAlpha", "DestColor", "InvDestColor", "SrcAlphaSat", "BlendFactor", "InvBlendFactor")
FXRT_ENUM_NAMES(BlendOp, "Add", "Subtract", "RevSubtract", "Min", "Max")
FXRT_ENUM_NAMES(StencilOp, "Keep", "Zero", "Replace", "IncrSat", "DecrSat", "Invert", "Incr", "Decr")
FXRT_ENUM_NAMES(ShaderStage, "Vertex", "Pixel", "Geometry", "Hull", "Domain", "Compute")
FXRT_ENUM_NAMES(ShaderSourceKind, "Hlsl", "Asm", "Null")
FXRT_ENUM_NAMES(TechniqueSyntax, "D3D9", "D3D10", "D3D11")
#undef FXRT_ENUM_NAMES

}  // namespace

#define FXRT_ENUM_API(E)                                                          \
    std::string_view toString(E value) { return nameOf(value); }                  \
    template <> std::optional<E> enumFromString<E>(std::string_view name) {       \
        for (size_t i = 0; i < std::size(Names<E>::list); ++i)                    \
            if (equalsIgnoreCase(Names<E>::list[i], name)) return static_cast<E>(i); \
        return std::nullopt;                                                      \
    }                                                                             \
    template <> std::vector<std::string_view> enumNames<E>() {                    \
        return {std::begin(Names<E>::list), std::end(Names<E>::list)};            \
    }

FXRT_ENUM_API(BaseType)
FXRT_ENUM_API(TextureKind)
FXRT_ENUM_API(RenderTargetKind)
FXRT_ENUM_API(PixelFormat)
FXRT_ENUM_API(Filter)
FXRT_ENUM_API(AddressMode)
FXRT_ENUM_API(CompareFunc)
FXRT_ENUM_API(CullMode)
FXRT_ENUM_API(FillMode)
FXRT_ENUM_API(Blend)
FXRT_ENUM_API(BlendOp)
FXRT_ENUM_API(StencilOp)
FXRT_ENUM_API(ShaderStage)
FXRT_ENUM_API(ShaderSourceKind)
FXRT_ENUM_API(TechniqueSyntax)
#undef FXRT_ENUM_API

}  // namespace fxrt
