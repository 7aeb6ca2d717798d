// fxrt image: DirectDraw Surface (.dds) files, the texture format D3D effects name.
//
// Reads the header (legacy pixel formats and the DX10 extension), and hands back the
// texel data as stored, level by level and layer by layer: 2D textures, cube maps (six
// faces), volume textures and 2D arrays, with their mip chains; BC1-BC7 blocks stay
// compressed (the GL runtime uploads them as they are). Every size in the header is checked
// against the file's length and ImageReadOptions' limits before anything is trusted, so a
// hostile header is a message, never a read past the end or a huge allocation. Debian
// packages no DDS reader (gli and DirectXTex are not there), hence this file.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "fxrt/core/diagnostic.h"
#include "fxrt/image/image_io.h"

namespace fxrt {

enum class DdsFormat : uint8_t {
    RGBA8, BGRA8, BGRX8, RGB10A2, RG16, R8, RG8, R16F, RG16F, RGBA16F, R32F, RG32F, RGBA32F, RGBA16,
    BC1, BC2, BC3, BC4, BC4Signed, BC5, BC5Signed, BC6HUnsigned, BC6HSigned, BC7,
};

bool isBlockCompressed(DdsFormat format);
uint32_t bytesPerBlockOrTexel(DdsFormat format);  // 8/16 for BC formats, else bytes a texel
const char* ddsFormatName(DdsFormat format);

enum class DdsKind : uint8_t { Texture2D, TextureCube, Texture3D, Texture2DArray };

struct DdsImage {
    DdsFormat format = DdsFormat::RGBA8;
    bool srgb = false;  // a *_SRGB DXGI format
    DdsKind kind = DdsKind::Texture2D;
    uint32_t width = 0, height = 0, depth = 1;
    uint32_t layers = 1;  // 6 for a cube (times the array size for cube arrays: refused)
    uint32_t mipLevels = 1;
    struct Level {
        uint32_t width, height, depth;
        size_t offset, size;  // into `data`
    };
    std::vector<Level> levels;  // layer-major: levels[layer * mipLevels + mip]
    std::vector<uint8_t> data;
    const Level& level(uint32_t layer, uint32_t mip) const { return levels[size_t(layer) * mipLevels + mip]; }
};

struct DdsReadResult {
    std::optional<DdsImage> image;
    Diagnostics diagnostics;  // at the file, with the field that is wrong
};

DdsReadResult readDds(const std::vector<uint8_t>& bytes, const std::string& path, const ImageReadOptions& limits = {});
DdsReadResult readDdsFile(const std::string& path, const ImageReadOptions& limits = {});

// True when the file starts with the DDS magic ("DDS ").
bool looksLikeDds(const std::vector<uint8_t>& firstBytes);

}  // namespace fxrt
