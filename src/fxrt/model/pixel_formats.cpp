#include "fxrt/model/pixel_formats.h"

#include "fxrt/core/diagnostic.h"

#include <algorithm>
#include <cmath>
#include <utility>

namespace fxrt {
namespace {

using Alias = std::pair<std::string_view, PixelFormat>;

// D3DFORMAT (d3d9types.h) without the D3DFMT_ prefix. Formats GL has no render target for
// are mapped to the nearest one that keeps every channel and at least the precision.
const Alias kD3D9[] = {
    {"A8R8G8B8", PixelFormat::RGBA8},          {"X8R8G8B8", PixelFormat::RGBA8},
    {"R8G8B8", PixelFormat::RGBA8},            {"A8B8G8R8", PixelFormat::RGBA8},
    {"X8B8G8R8", PixelFormat::RGBA8},          {"R5G6B5", PixelFormat::RGBA8},
    {"X1R5G5B5", PixelFormat::RGBA8},          {"A1R5G5B5", PixelFormat::RGBA8},
    {"A4R4G4B4", PixelFormat::RGBA8},          {"X4R4G4B4", PixelFormat::RGBA8},
    {"R3G3B2", PixelFormat::RGBA8},            {"A8R3G3B2", PixelFormat::RGBA8},
    {"A2B10G10R10", PixelFormat::RGB10A2},     {"A2R10G10B10", PixelFormat::RGB10A2},
    {"G16R16", PixelFormat::RG16},             {"A16B16G16R16", PixelFormat::RGBA16},
    {"L8", PixelFormat::R8},                   {"A8", PixelFormat::R8},
    {"A8L8", PixelFormat::RG8},                {"A4L4", PixelFormat::RG8},
    {"L16", PixelFormat::R16},                 {"R16F", PixelFormat::R16F},
    {"G16R16F", PixelFormat::RG16F},           {"A16B16G16R16F", PixelFormat::RGBA16F},
    {"R32F", PixelFormat::R32F},               {"G32R32F", PixelFormat::RG32F},
    {"A32B32G32R32F", PixelFormat::RGBA32F},   {"D16", PixelFormat::Depth16},
    {"D16_LOCKABLE", PixelFormat::Depth16},    {"D15S1", PixelFormat::Depth16},
    {"D24S8", PixelFormat::Depth24Stencil8},   {"D24X8", PixelFormat::Depth24Stencil8},
    {"D24X4S4", PixelFormat::Depth24Stencil8}, {"D24FS8", PixelFormat::Depth24Stencil8},
    {"D32", PixelFormat::Depth32F},            {"D32F_LOCKABLE", PixelFormat::Depth32F},
    {"D32F", PixelFormat::Depth32F},
    // Depth textures by FOURCC (INTZ, DF24...) and FX Composer/MME's shadow-map spellings.
    {"INTZ", PixelFormat::Depth24Stencil8},    {"DF24", PixelFormat::Depth24Stencil8},
    {"RAWZ", PixelFormat::Depth24Stencil8},    {"DF16", PixelFormat::Depth16},
    {"D24S8_SHADOWMAP", PixelFormat::Depth24Stencil8}, {"D16_SHADOWMAP", PixelFormat::Depth16},
    {"D24X8_SHADOWMAP", PixelFormat::Depth24Stencil8},
};

// DXGI_FORMAT without the DXGI_FORMAT_ prefix: the typed formats effects render into.
const Alias kDxgi[] = {
    {"R8G8B8A8_UNORM", PixelFormat::RGBA8},        {"R8G8B8A8_UNORM_SRGB", PixelFormat::RGBA8_SRGB},
    {"R8G8B8A8_TYPELESS", PixelFormat::RGBA8},     {"B8G8R8A8_UNORM", PixelFormat::RGBA8},
    {"B8G8R8X8_UNORM", PixelFormat::RGBA8},        {"B8G8R8A8_UNORM_SRGB", PixelFormat::RGBA8_SRGB},
    {"R16G16B16A16_FLOAT", PixelFormat::RGBA16F},  {"R16G16B16A16_UNORM", PixelFormat::RGBA16},
    {"R16G16B16A16_TYPELESS", PixelFormat::RGBA16F}, {"R32G32B32A32_FLOAT", PixelFormat::RGBA32F},
    {"R32G32B32A32_TYPELESS", PixelFormat::RGBA32F}, {"R32_FLOAT", PixelFormat::R32F},
    {"R32_TYPELESS", PixelFormat::R32F},           {"R32G32_FLOAT", PixelFormat::RG32F},
    {"R16G16_FLOAT", PixelFormat::RG16F},          {"R16G16_UNORM", PixelFormat::RG16},
    {"R16_FLOAT", PixelFormat::R16F},              {"R16_UNORM", PixelFormat::R16},
    {"R8_UNORM", PixelFormat::R8},                 {"A8_UNORM", PixelFormat::R8},
    {"R8G8_UNORM", PixelFormat::RG8},              {"R10G10B10A2_UNORM", PixelFormat::RGB10A2},
    {"R11G11B10_FLOAT", PixelFormat::RG11B10F},    {"D16_UNORM", PixelFormat::Depth16},
    {"D24_UNORM_S8_UINT", PixelFormat::Depth24Stencil8}, {"R24G8_TYPELESS", PixelFormat::Depth24Stencil8},
    {"D32_FLOAT", PixelFormat::Depth32F},          {"D32_FLOAT_S8X24_UINT", PixelFormat::Depth32F},
};

std::string_view withoutPrefix(std::string_view name, std::string_view prefix) {
    return name.size() > prefix.size() && equalsIgnoreCase(name.substr(0, prefix.size()), prefix) ? name.substr(prefix.size()) : name;
}

}  // namespace

PixelFormatInfo formatInfo(PixelFormat f) {
    switch (f) {
        case PixelFormat::R8: return {1, false};
        case PixelFormat::RG8: case PixelFormat::R16: case PixelFormat::R16F: return {2, false};
        case PixelFormat::Depth16: return {2, true};
        case PixelFormat::RGBA8: case PixelFormat::RGBA8_SRGB: case PixelFormat::R32F: case PixelFormat::RG16F:
        case PixelFormat::RG16: case PixelFormat::RGB10A2: case PixelFormat::RG11B10F:
            return {4, false};
        case PixelFormat::Depth24Stencil8: case PixelFormat::Depth32F: return {4, true};
        case PixelFormat::RGBA16F: case PixelFormat::RG32F: case PixelFormat::RGBA16: return {8, false};
        case PixelFormat::RGBA32F: return {16, false};
    }
    return {16, false};
}

std::optional<PixelFormat> pixelFormatFromName(std::string_view name) {
    const std::string_view d3d9 = withoutPrefix(name, "D3DFMT_");
    for (const auto& [alias, format] : kD3D9)
        if (equalsIgnoreCase(alias, d3d9)) return format;
    const std::string_view dxgi = withoutPrefix(name, "DXGI_FORMAT_");
    for (const auto& [alias, format] : kDxgi)
        if (equalsIgnoreCase(alias, dxgi)) return format;
    for (auto own : enumNames<PixelFormat>())
        if (equalsIgnoreCase(own, name)) return enumFromString<PixelFormat>(own);
    return std::nullopt;
}

const std::vector<std::string_view>& supportedFormatNames() {
    static const std::vector<std::string_view> names = [] {
        std::vector<std::string_view> all;
        for (const auto& a : kD3D9) all.push_back(a.first);
        for (const auto& a : kDxgi) all.push_back(a.first);
        for (auto own : enumNames<PixelFormat>()) all.push_back(own);
        return all;
    }();
    return names;
}

uint64_t renderTargetBytes(const RenderTargetDesc& t, uint32_t viewportWidth, uint32_t viewportHeight) {
    uint64_t w = t.width, h = t.height;
    if (t.sizeFromViewport) {
        w = uint64_t(std::max(1.0, std::ceil(double(viewportWidth) * t.viewportRatio[0])));
        h = uint64_t(std::max(1.0, std::ceil(double(viewportHeight) * t.viewportRatio[1])));
    }
    uint64_t bytes = w * h * std::max<uint64_t>(1, t.layers) * formatInfo(t.format).bytesPerTexel;
    if (t.mipLevels != 1) bytes = bytes / 3 * 4 + 4;
    return bytes;
}

}  // namespace fxrt
