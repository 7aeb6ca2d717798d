// fxrt model: what each PixelFormat is, and the names effect files give formats.
//
// One table for both front ends and the GL runtime: D3D9 `D3DFORMAT` names (`A8R8G8B8`,
// `D3DFMT_L8`, FX Composer's and MME's `D24S8_SHADOWMAP`), DXGI names (`R16G16B16A16_FLOAT`,
// `DXGI_FORMAT_R8G8B8A8_UNORM_SRGB`) and fxrt's own (`RGBA16F`) map to the nearest format GL
// renders into; anything else is refused with supportedFormatNames().
#pragma once

#include <cstdint>
#include <optional>
#include <string_view>
#include <vector>

#include "fxrt/model/effect_desc.h"
#include "fxrt/model/enums.h"

namespace fxrt {

struct PixelFormatInfo {
    uint32_t bytesPerTexel;
    bool depth;
};

PixelFormatInfo formatInfo(PixelFormat format);
inline bool isDepthFormat(PixelFormat format) { return formatInfo(format).depth; }

// Case-insensitive; nullopt for an unknown name or one GL has no near format for (signed
// normalised, palettes, YUV, compressed formats are not render targets).
std::optional<PixelFormat> pixelFormatFromName(std::string_view name);
// Every name pixelFormatFromName takes, for "expected one of" diagnostics.
const std::vector<std::string_view>& supportedFormatNames();

// Bytes a render target takes at the given viewport size (fixed sizes ignore it): every
// layer, plus a third for the mip chain when it has more than one level or a full one (0).
uint64_t renderTargetBytes(const RenderTargetDesc& target, uint32_t viewportWidth, uint32_t viewportHeight);

}  // namespace fxrt
