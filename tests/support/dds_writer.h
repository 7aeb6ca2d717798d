// Test support: DDS files written byte by byte (legacy header, or DX10 with a DXGI format),
// so the reader and the GL upload are tested on files whose every field the test chose.
#pragma once

#include <cstdint>
#include <cstring>
#include <vector>

namespace fxrt::test {

struct DdsSpec {
    uint32_t width = 4, height = 4, depth = 0, mipLevels = 1;
    uint32_t fourCC = 0;        // e.g. 'DXT1'; 0 with rgbBits: an uncompressed RGB layout
    uint32_t rgbBits = 0, rMask = 0, gMask = 0, bMask = 0, aMask = 0;
    uint32_t caps2 = 0;         // 0xfe00 = a cube with all six faces, 0x200000 = volume
    bool dx10 = false;
    uint32_t dxgiFormat = 0, dimension = 3, miscFlag = 0, arraySize = 1;
};

inline uint32_t fourCC(const char (&s)[5]) {
    return uint32_t(uint8_t(s[0])) | uint32_t(uint8_t(s[1])) << 8 | uint32_t(uint8_t(s[2])) << 16 | uint32_t(uint8_t(s[3])) << 24;
}

inline std::vector<uint8_t> ddsFile(const DdsSpec& spec, const std::vector<uint8_t>& texels) {
    std::vector<uint8_t> b(128, 0);
    auto put = [&](size_t at, uint32_t v) { std::memcpy(b.data() + at, &v, 4); };
    put(0, fourCC("DDS "));
    put(4, 124);
    put(8, 0x1 | 0x2 | 0x4 | 0x1000 | (spec.mipLevels > 1 ? 0x20000 : 0) | (spec.depth ? 0x800000 : 0));
    put(12, spec.height);
    put(16, spec.width);
    put(24, spec.depth);
    put(28, spec.mipLevels);
    put(76, 32);
    const uint32_t code = spec.dx10 ? fourCC("DX10") : spec.fourCC;
    put(80, code ? 0x4 : (0x40 | (spec.aMask ? 0x1 : 0)));
    put(84, code);
    put(88, spec.rgbBits);
    put(92, spec.rMask);
    put(96, spec.gMask);
    put(100, spec.bMask);
    put(104, spec.aMask);
    put(108, 0x1000);
    put(112, spec.caps2);
    if (spec.dx10) {
        b.resize(148, 0);
        put(128, spec.dxgiFormat);
        put(132, spec.dimension);
        put(136, spec.miscFlag);
        put(140, spec.arraySize);
    }
    b.insert(b.end(), texels.begin(), texels.end());
    return b;
}

// One BC1 block of one opaque colour (RGB565 endpoints equal, every index 0).
inline std::vector<uint8_t> bc1Block(uint16_t rgb565) {
    return {uint8_t(rgb565), uint8_t(rgb565 >> 8), uint8_t(rgb565), uint8_t(rgb565 >> 8), 0, 0, 0, 0};
}

}  // namespace fxrt::test
