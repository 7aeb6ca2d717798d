#include "fxrt/image/dds_file.h"

#include <algorithm>
#include <cstring>
#include <filesystem>
#include <fstream>

#include <fmt/format.h>

namespace fxrt {
namespace {

constexpr uint32_t fourCC(char a, char b, char c, char d) {
    return uint32_t(uint8_t(a)) | uint32_t(uint8_t(b)) << 8 | uint32_t(uint8_t(c)) << 16 | uint32_t(uint8_t(d)) << 24;
}

// DDS_HEADER flags and caps.
constexpr uint32_t kPixelFormatFourCC = 0x4, kPixelFormatRgb = 0x40, kPixelFormatAlphaPixels = 0x1,
                   kPixelFormatLuminance = 0x20000;
constexpr uint32_t kCaps2Cube = 0x200, kCaps2Volume = 0x200000;
constexpr uint32_t kMaxDepth = 2048, kMaxLayers = 2048;

uint32_t u32(const std::vector<uint8_t>& b, size_t at) {
    uint32_t v;
    std::memcpy(&v, b.data() + at, 4);
    return v;
}

struct DxgiEntry {
    uint32_t dxgi;
    DdsFormat format;
    bool srgb;
};
// DXGI_FORMAT values of the formats fxrt uploads (dxgiformat.h).
constexpr DxgiEntry kDxgi[] = {
    {2, DdsFormat::RGBA32F, false},   {10, DdsFormat::RGBA16F, false}, {11, DdsFormat::RGBA16, false},
    {16, DdsFormat::RG32F, false},    {24, DdsFormat::RGB10A2, false}, {28, DdsFormat::RGBA8, false},
    {29, DdsFormat::RGBA8, true},     {34, DdsFormat::RG16F, false},   {35, DdsFormat::RG16, false},
    {41, DdsFormat::R32F, false},     {49, DdsFormat::RG8, false},     {54, DdsFormat::R16F, false},
    {61, DdsFormat::R8, false},       {71, DdsFormat::BC1, false},     {72, DdsFormat::BC1, true},
    {74, DdsFormat::BC2, false},      {75, DdsFormat::BC2, true},      {77, DdsFormat::BC3, false},
    {78, DdsFormat::BC3, true},       {80, DdsFormat::BC4, false},     {81, DdsFormat::BC4Signed, false},
    {83, DdsFormat::BC5, false},      {84, DdsFormat::BC5Signed, false}, {87, DdsFormat::BGRA8, false},
    {88, DdsFormat::BGRX8, false},    {91, DdsFormat::BGRA8, true},    {93, DdsFormat::BGRX8, true},
    {95, DdsFormat::BC6HUnsigned, false}, {96, DdsFormat::BC6HSigned, false}, {98, DdsFormat::BC7, false},
    {99, DdsFormat::BC7, true},
};

// A legacy DDS_PIXELFORMAT: FourCC codes, or RGB bit masks of the common layouts.
std::optional<DdsFormat> legacyFormat(uint32_t flags, uint32_t code, uint32_t bits, uint32_t r, uint32_t g, uint32_t b,
                                      uint32_t a, std::string& name) {
    if (flags & kPixelFormatFourCC) {
        switch (code) {
            case fourCC('D', 'X', 'T', '1'): return DdsFormat::BC1;
            case fourCC('D', 'X', 'T', '2'):
            case fourCC('D', 'X', 'T', '3'): return DdsFormat::BC2;
            case fourCC('D', 'X', 'T', '4'):
            case fourCC('D', 'X', 'T', '5'): return DdsFormat::BC3;
            case fourCC('A', 'T', 'I', '1'):
            case fourCC('B', 'C', '4', 'U'): return DdsFormat::BC4;
            case fourCC('B', 'C', '4', 'S'): return DdsFormat::BC4Signed;
            case fourCC('A', 'T', 'I', '2'):
            case fourCC('B', 'C', '5', 'U'): return DdsFormat::BC5;
            case fourCC('B', 'C', '5', 'S'): return DdsFormat::BC5Signed;
            case 36: return DdsFormat::RGBA16;   // D3DFMT_A16B16G16R16
            case 111: return DdsFormat::R16F;    // D3DFMT_R16F
            case 112: return DdsFormat::RG16F;   // D3DFMT_G16R16F
            case 113: return DdsFormat::RGBA16F; // D3DFMT_A16B16G16R16F
            case 114: return DdsFormat::R32F;    // D3DFMT_R32F
            case 115: return DdsFormat::RG32F;   // D3DFMT_G32R32F
            case 116: return DdsFormat::RGBA32F; // D3DFMT_A32B32G32R32F
            default: break;
        }
        char text[5] = {char(code), char(code >> 8), char(code >> 16), char(code >> 24), 0};
        for (char& c : text)
            if (c && (c < 32 || c > 126)) c = '?';
        name = code < 256 ? fmt::format("D3DFORMAT {}", code) : fmt::format("FourCC '{}'", text);
        return std::nullopt;
    }
    if ((flags & kPixelFormatRgb) && bits == 32) {
        if (r == 0xff && g == 0xff00 && b == 0xff0000) return DdsFormat::RGBA8;
        if (r == 0xff0000 && g == 0xff00 && b == 0xff) return (flags & kPixelFormatAlphaPixels) && a ? DdsFormat::BGRA8 : DdsFormat::BGRX8;
        if (r == 0x3ff && g == 0xffc00 && b == 0x3ff00000) return DdsFormat::RGB10A2;
        if (r == 0xffff && g == 0xffff0000) return DdsFormat::RG16;
    }
    if ((flags & kPixelFormatLuminance) && bits == 8 && r == 0xff) return DdsFormat::R8;
    if ((flags & kPixelFormatLuminance) && bits == 16 && r == 0xff && a == 0xff00) return DdsFormat::RG8;
    name = fmt::format("an uncompressed layout of {} bits (masks r {:#x} g {:#x} b {:#x} a {:#x})", bits, r, g, b, a);
    return std::nullopt;
}

}  // namespace

bool isBlockCompressed(DdsFormat f) { return f >= DdsFormat::BC1; }

uint32_t bytesPerBlockOrTexel(DdsFormat f) {
    switch (f) {
        case DdsFormat::BC1:
        case DdsFormat::BC4:
        case DdsFormat::BC4Signed: return 8;
        case DdsFormat::BC2:
        case DdsFormat::BC3:
        case DdsFormat::BC5:
        case DdsFormat::BC5Signed:
        case DdsFormat::BC6HUnsigned:
        case DdsFormat::BC6HSigned:
        case DdsFormat::BC7: return 16;
        case DdsFormat::R8: return 1;
        case DdsFormat::RG8:
        case DdsFormat::R16F: return 2;
        case DdsFormat::RGBA8:
        case DdsFormat::BGRA8:
        case DdsFormat::BGRX8:
        case DdsFormat::RGB10A2:
        case DdsFormat::RG16:
        case DdsFormat::RG16F:
        case DdsFormat::R32F: return 4;
        case DdsFormat::RGBA16F:
        case DdsFormat::RGBA16:
        case DdsFormat::RG32F: return 8;
        case DdsFormat::RGBA32F: return 16;
    }
    return 4;
}

const char* ddsFormatName(DdsFormat f) {
    static const char* names[] = {"RGBA8", "BGRA8", "BGRX8", "RGB10A2", "RG16", "R8", "RG8", "R16F", "RG16F", "RGBA16F",
                                  "R32F", "RG32F", "RGBA32F", "RGBA16", "BC1", "BC2", "BC3", "BC4", "BC4_SNORM", "BC5",
                                  "BC5_SNORM", "BC6H_UF16", "BC6H_SF16", "BC7"};
    return names[size_t(f)];
}

bool looksLikeDds(const std::vector<uint8_t>& b) { return b.size() >= 4 && u32(b, 0) == fourCC('D', 'D', 'S', ' '); }

DdsReadResult readDds(const std::vector<uint8_t>& bytes, const std::string& path, const ImageReadOptions& limits) {
    DdsReadResult result;
    auto fail = [&](const std::string& message) {
        result.diagnostics.error({path, 0, 0}, "DDS file: " + message);
        return std::move(result);
    };
    if (!looksLikeDds(bytes)) return fail("does not start with 'DDS '");
    if (bytes.size() < 128) return fail(fmt::format("{} bytes, shorter than its 128-byte header", bytes.size()));
    if (u32(bytes, 4) != 124 || u32(bytes, 76) != 32) return fail("header or pixel-format size is not 124 / 32 bytes");
    DdsImage image;
    image.height = u32(bytes, 12);
    image.width = u32(bytes, 16);
    const uint32_t headerFlags = u32(bytes, 8);
    image.depth = (headerFlags & 0x800000) ? std::max(1u, u32(bytes, 24)) : 1;
    image.mipLevels = std::max(1u, u32(bytes, 28));
    const uint32_t pfFlags = u32(bytes, 80), code = u32(bytes, 84), bits = u32(bytes, 88);
    const uint32_t caps2 = u32(bytes, 112);
    size_t dataStart = 128;
    bool volume = (caps2 & kCaps2Volume) != 0;
    bool cube = (caps2 & kCaps2Cube) != 0;
    uint32_t arraySize = 1;
    if ((pfFlags & kPixelFormatFourCC) && code == fourCC('D', 'X', '1', '0')) {
        if (bytes.size() < 148) return fail("DX10 header missing");
        const uint32_t dxgi = u32(bytes, 128), dimension = u32(bytes, 132), misc = u32(bytes, 136);
        arraySize = std::max(1u, u32(bytes, 140));
        dataStart = 148;
        const DxgiEntry* entry = nullptr;
        for (const auto& e : kDxgi)
            if (e.dxgi == dxgi) entry = &e;
        if (!entry) return fail(fmt::format("DXGI_FORMAT {} is not one fxrt reads (BC1-BC7, RGBA8/BGRA8, float and 16-bit formats)", dxgi));
        image.format = entry->format;
        image.srgb = entry->srgb;
        volume = dimension == 4;  // D3D10_RESOURCE_DIMENSION_TEXTURE3D
        cube = (misc & 0x4) != 0;
        if (dimension != 3 && dimension != 4) return fail(fmt::format("resource dimension {} (only 2D and 3D textures)", dimension));
    } else {
        std::string name;
        auto format = legacyFormat(pfFlags, code, bits, u32(bytes, 92), u32(bytes, 96), u32(bytes, 100), u32(bytes, 104), name);
        if (!format) return fail(name + " is not a pixel format fxrt reads");
        image.format = *format;
    }
    if (image.width == 0 || image.height == 0) return fail("width or height is 0");
    if (image.width > limits.maxDimension || image.height > limits.maxDimension || image.depth > kMaxDepth)
        return fail(fmt::format("{}x{}x{} texels is beyond the limit of {} a side", image.width, image.height, image.depth,
                                limits.maxDimension));
    if (volume && cube) return fail("both a cube map and a volume");
    if (cube && arraySize > 1) return fail("cube map arrays are not supported");
    if (arraySize > kMaxLayers) return fail(fmt::format("array size {} beyond the limit of {}", arraySize, kMaxLayers));
    if (cube && image.width != image.height) return fail("cube faces are not square");
    image.kind = volume ? DdsKind::Texture3D : cube ? DdsKind::TextureCube : arraySize > 1 ? DdsKind::Texture2DArray : DdsKind::Texture2D;
    if (!volume) image.depth = 1;
    image.layers = cube ? 6 : arraySize;
    const uint32_t largest = std::max({image.width, image.height, image.depth});
    uint32_t fullChain = 1;
    while ((largest >> fullChain) > 0) ++fullChain;
    if (image.mipLevels > fullChain) return fail(fmt::format("{} mip levels for a largest side of {} (at most {})", image.mipLevels, largest, fullChain));
    if (cube && (caps2 & 0xfc00) != 0xfc00 && !((pfFlags & kPixelFormatFourCC) && code == fourCC('D', 'X', '1', '0')))
        return fail("cube map without all six faces");

    const bool blocks = isBlockCompressed(image.format);
    const uint64_t unit = bytesPerBlockOrTexel(image.format);
    uint64_t offset = 0, texels = 0;
    for (uint32_t layer = 0; layer < image.layers; ++layer)
        for (uint32_t mip = 0; mip < image.mipLevels; ++mip) {
            const uint32_t w = std::max(1u, image.width >> mip), h = std::max(1u, image.height >> mip),
                           d = std::max(1u, image.depth >> mip);
            const uint64_t size = blocks ? uint64_t((w + 3) / 4) * ((h + 3) / 4) * unit * d : uint64_t(w) * h * d * unit;
            texels += uint64_t(w) * h * d;
            image.levels.push_back({w, h, d, size_t(offset), size_t(size)});
            offset += size;
        }
    if (texels > limits.maxTexels * 2)
        return fail(fmt::format("{} texels in all, beyond the limit of {}", texels, limits.maxTexels * 2));
    if (dataStart + offset > bytes.size())
        return fail(fmt::format("the header declares {} bytes of texels ({} {}x{}x{}, {} layer(s), {} mip level(s)); the file "
                                "holds {}",
                                offset, ddsFormatName(image.format), image.width, image.height, image.depth, image.layers,
                                image.mipLevels, bytes.size() - dataStart));
    image.data.assign(bytes.begin() + long(dataStart), bytes.begin() + long(dataStart + offset));
    result.image = std::move(image);
    return result;
}

DdsReadResult readDdsFile(const std::string& path, const ImageReadOptions& limits) {
    DdsReadResult result;
    std::error_code ec;
    if (!std::filesystem::is_regular_file(path, ec)) {
        result.diagnostics.error({path, 0, 0}, std::filesystem::exists(path, ec) ? "not a regular file" : "cannot open the file");
        return result;
    }
    const uintmax_t size = std::filesystem::file_size(path, ec);
    if (ec || size > limits.maxFileBytes) {
        result.diagnostics.error({path, 0, 0}, fmt::format("DDS file of {} bytes, beyond the limit of {}", size, limits.maxFileBytes));
        return result;
    }
    std::ifstream in(path, std::ios::binary);
    std::vector<uint8_t> bytes(size);
    if (size && !in.read(reinterpret_cast<char*>(bytes.data()), std::streamsize(size))) {
        result.diagnostics.error({path, 0, 0}, "cannot read the file");
        return result;
    }
    return readDds(bytes, path, limits);
}

}  // namespace fxrt
