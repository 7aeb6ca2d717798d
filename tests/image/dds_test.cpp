// The DDS reader: legacy and DX10 headers, mip chains, cube maps, volumes and arrays, and
// hostile headers (truncated data, huge sizes, impossible mip counts) refused by message.
#include <gtest/gtest.h>

#include "../support/dds_writer.h"
#include "fxrt/image/dds_file.h"

namespace fxrt {
namespace {

using test::DdsSpec;
using test::ddsFile;
using test::fourCC;

std::string firstError(const DdsReadResult& r) {
    return r.diagnostics.items().empty() ? std::string() : r.diagnostics.items().front().message;
}

TEST(Dds, Dxt1WithAMipChainKeepsItsBlocks) {
    DdsSpec spec;
    spec.width = 8;
    spec.height = 4;
    spec.mipLevels = 4;  // 8x4, 4x2, 2x1, 1x1: 2 + 1 + 1 + 1 blocks
    spec.fourCC = fourCC("DXT1");
    std::vector<uint8_t> texels(5 * 8, 0xab);
    DdsReadResult r = readDds(ddsFile(spec, texels), "t.dds");
    ASSERT_TRUE(r.image) << firstError(r);
    EXPECT_EQ(r.image->format, DdsFormat::BC1);
    EXPECT_EQ(r.image->kind, DdsKind::Texture2D);
    ASSERT_EQ(r.image->levels.size(), 4u);
    EXPECT_EQ(r.image->level(0, 0).size, 16u);
    EXPECT_EQ(r.image->level(0, 1).size, 8u);
    EXPECT_EQ(r.image->level(0, 3).width, 1u);
    EXPECT_EQ(r.image->level(0, 3).offset, 32u);
    EXPECT_EQ(r.image->data.size(), 40u);
}

TEST(Dds, Dx10FormatsCubesVolumesAndArrays) {
    DdsSpec bc7;
    bc7.dx10 = true;
    bc7.dxgiFormat = 99;  // BC7_UNORM_SRGB
    DdsReadResult r = readDds(ddsFile(bc7, std::vector<uint8_t>(16)), "t.dds");
    ASSERT_TRUE(r.image) << firstError(r);
    EXPECT_EQ(r.image->format, DdsFormat::BC7);
    EXPECT_TRUE(r.image->srgb);

    DdsSpec cube;
    cube.width = cube.height = 2;
    cube.rgbBits = 32;
    cube.rMask = 0xff;
    cube.gMask = 0xff00;
    cube.bMask = 0xff0000;
    cube.aMask = 0xff000000;
    cube.caps2 = 0xfe00;
    r = readDds(ddsFile(cube, std::vector<uint8_t>(6 * 2 * 2 * 4)), "cube.dds");
    ASSERT_TRUE(r.image) << firstError(r);
    EXPECT_EQ(r.image->kind, DdsKind::TextureCube);
    EXPECT_EQ(r.image->layers, 6u);
    EXPECT_EQ(r.image->level(5, 0).offset, 5u * 16u);

    DdsSpec volume = cube;
    volume.caps2 = 0x200000;
    volume.depth = 3;
    r = readDds(ddsFile(volume, std::vector<uint8_t>(2 * 2 * 3 * 4)), "vol.dds");
    ASSERT_TRUE(r.image) << firstError(r);
    EXPECT_EQ(r.image->kind, DdsKind::Texture3D);
    EXPECT_EQ(r.image->depth, 3u);

    DdsSpec array;
    array.dx10 = true;
    array.dxgiFormat = 28;  // R8G8B8A8_UNORM
    array.arraySize = 3;
    r = readDds(ddsFile(array, std::vector<uint8_t>(3 * 4 * 4 * 4)), "array.dds");
    ASSERT_TRUE(r.image) << firstError(r);
    EXPECT_EQ(r.image->kind, DdsKind::Texture2DArray);
    EXPECT_EQ(r.image->layers, 3u);
}

TEST(Dds, HostileHeadersAreMessagesNotReads) {
    DdsSpec spec;
    spec.fourCC = fourCC("DXT5");
    EXPECT_NE(firstError(readDds(ddsFile(spec, std::vector<uint8_t>(8)), "t.dds")).find("the file holds 8"), std::string::npos)
        << "16 bytes declared, 8 there";
    spec.width = spec.height = 1u << 20;
    EXPECT_NE(firstError(readDds(ddsFile(spec, {}), "t.dds")).find("beyond the limit"), std::string::npos);
    spec.width = spec.height = 4;
    spec.mipLevels = 9;
    EXPECT_NE(firstError(readDds(ddsFile(spec, std::vector<uint8_t>(1024)), "t.dds")).find("mip levels"), std::string::npos);
    spec.mipLevels = 1;
    spec.fourCC = fourCC("ABCD");
    EXPECT_NE(firstError(readDds(ddsFile(spec, std::vector<uint8_t>(16)), "t.dds")).find("FourCC 'ABCD'"), std::string::npos);
    spec.fourCC = fourCC("DXT1");
    spec.caps2 = 0x200 | 0x400;  // a cube with one face
    EXPECT_NE(firstError(readDds(ddsFile(spec, std::vector<uint8_t>(64)), "t.dds")).find("six faces"), std::string::npos);
    EXPECT_FALSE(readDds({'D', 'D', 'S', ' ', 1, 2}, "short.dds").image);
    EXPECT_FALSE(readDds({'P', 'N', 'G', ' '}, "png.dds").image);
}

TEST(Dds, ShippedFixturesRead) {
    for (const char* name : {"bc1_mips.dds", "cube_rgba8.dds", "volume_rgba8.dds"}) {
        DdsReadResult r = readDdsFile(std::string(FXRT_SOURCE_DIR) + "/tests/fixtures/dds/" + name);
        EXPECT_TRUE(r.image) << name << ": " << firstError(r);
    }
}

}  // namespace
}  // namespace fxrt
