#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "fxrt/image/image_io.h"

using namespace fxrt;
namespace fs = std::filesystem;

namespace {

fs::path tempDir(const std::string& name) {
    fs::path dir = fs::path(FXRT_BINARY_DIR) / "test-output" / "image" / name;
    fs::remove_all(dir);
    fs::create_directories(dir);
    return dir;
}

Image gradient(uint32_t w, uint32_t h) {
    Image image(w, h);
    for (uint32_t y = 0; y < h; ++y)
        for (uint32_t x = 0; x < w; ++x)
            image.setPixel(x, y, {x / float(w - 1), y / float(h - 1), 0.25f, (x + y) % 2 ? 1.0f : 0.5f});
    return image;
}

}  // namespace

TEST(ImageIo, PngRoundTripIsLosslessAndTopRowFirst) {
    const fs::path dir = tempDir("roundtrip");
    const Image original = gradient(17, 9);
    Diagnostics d;
    ASSERT_TRUE(writePngFile(original, (dir / "g.png").string(), d)) << (d.empty() ? "" : formatGcc(d.items()[0]));
    ImageReadResult read = readImageFile((dir / "g.png").string());
    ASSERT_TRUE(read.image.has_value()) << formatGcc(read.diagnostics.items().at(0));
    EXPECT_TRUE(read.diagnostics.empty());
    EXPECT_EQ(*read.image, original);
}

TEST(ImageIo, WriteLeavesNoTemporaryFilesBehind) {
    const fs::path dir = tempDir("notemp");
    Diagnostics d;
    ASSERT_TRUE(writePngFile(gradient(4, 4), (dir / "a.png").string(), d));
    ASSERT_TRUE(writePngFile(gradient(5, 5), (dir / "a.png").string(), d)) << "overwriting must work";
    size_t files = 0;
    for (const auto& e : fs::directory_iterator(dir)) {
        ++files;
        EXPECT_EQ(e.path().filename(), "a.png") << "stray file " << e.path();
    }
    EXPECT_EQ(files, 1u);
    EXPECT_EQ(readImageFile((dir / "a.png").string()).image->width(), 5u);
}

TEST(ImageIo, FailedWriteKeepsTheOldFileAndReportsThePath) {
    const fs::path dir = tempDir("failwrite");
    Diagnostics d;
    const std::string target = (dir / "missing-folder" / "x.png").string();
    EXPECT_FALSE(writePngFile(gradient(2, 2), target, d));
    ASSERT_TRUE(d.hasErrors());
    EXPECT_EQ(d.items()[0].location.file, target);
    EXPECT_FALSE(fs::exists(target));
}

TEST(ImageIo, EmptyImageIsRefused) {
    Diagnostics d;
    EXPECT_FALSE(writePngFile(Image(), (tempDir("empty") / "e.png").string(), d));
    EXPECT_TRUE(d.hasErrors());
}

TEST(ImageIo, MissingFileIsADiagnosticNamingIt) {
    ImageReadResult r = readImageFile("/nonexistent/fxrt/nothing.png");
    EXPECT_FALSE(r.image.has_value());
    ASSERT_TRUE(r.diagnostics.hasErrors());
    EXPECT_EQ(r.diagnostics.items()[0].location.file, "/nonexistent/fxrt/nothing.png");
}

TEST(ImageIo, GarbageAndTruncatedFilesAreDiagnosticsNotCrashes) {
    ImageReadResult garbage = readImageFromMemory("this is not an image at all", "garbage.png");
    EXPECT_FALSE(garbage.image.has_value());
    EXPECT_TRUE(garbage.diagnostics.hasErrors());

    std::string png = encodePng(gradient(32, 32));
    ASSERT_GT(png.size(), 100u);
    for (size_t cut : {size_t(8), size_t(40), png.size() / 2, png.size() - 13}) {
        ImageReadResult truncated = readImageFromMemory(std::string_view(png).substr(0, cut), "t.png");
        EXPECT_FALSE(truncated.image.has_value()) << "cut at " << cut;
        EXPECT_TRUE(truncated.diagnostics.hasErrors()) << "cut at " << cut;
    }
    EXPECT_TRUE(readImageFromMemory("", "empty.png").diagnostics.hasErrors());
}

TEST(ImageIo, OversizedImageIsRefusedBeforeDecoding) {
    const std::string png = encodePng(gradient(64, 8));
    ImageReadOptions options;
    options.maxDimension = 32;
    ImageReadResult r = readImageFromMemory(png, "big.png", options);
    EXPECT_FALSE(r.image.has_value());
    ASSERT_TRUE(r.diagnostics.hasErrors());
    EXPECT_NE(r.diagnostics.items()[0].message.find("64x8"), std::string::npos) << r.diagnostics.items()[0].message;
}

TEST(ImageIo, HdrFilesLoadAsFloat) {
    // A 1x1 Radiance RGBE file written by hand: (R,G,B,E) = (128, 64, 32, 129) -> 1.0, 0.5, 0.25.
    std::string hdr = "#?RADIANCE\nFORMAT=32-bit_rle_rgbe\n\n-Y 1 +X 1\n";
    hdr += std::string{char(128), char(64), char(32), char(129)};
    ImageReadResult r = readImageFromMemory(hdr, "one.hdr");
    ASSERT_TRUE(r.image.has_value()) << formatGcc(r.diagnostics.items().at(0));
    EXPECT_EQ(r.image->format(), ImageFormat::RGBA32F);
    const auto p = r.image->pixel(0, 0);
    EXPECT_NEAR(p[0], 1.0f, 1e-3);
    EXPECT_NEAR(p[1], 0.5f, 1e-3);
    EXPECT_NEAR(p[2], 0.25f, 1e-3);
    EXPECT_NEAR(p[3], 1.0f, 1e-6);
}

TEST(ImageIo, ReadsThroughAGivenFileSystem) {
    MemoryFileSystem memory;
    memory.set("mem/tex.png", encodePng(gradient(3, 3)));
    ImageReadOptions options;
    options.fileSystem = &memory;
    ImageReadResult r = readImageFile("mem/tex.png", options);
    ASSERT_TRUE(r.image.has_value());
    EXPECT_EQ(r.image->width(), 3u);
}

// fuzz_image_reader found it: an 8x8 PNG whose second IDAT declares 1.7 GB, which stb
// allocated before reading. A chunk longer than the rest of the file is refused first.
TEST(ImageIo, APngChunkLongerThanTheFileIsRefusedBeforeDecoding) {
    fxrt::ImageReadResult r = fxrt::readImageFile(std::string(FXRT_SOURCE_DIR) + "/tests/image/fixtures/forged_chunk_length.png");
    EXPECT_FALSE(r.image);
    ASSERT_FALSE(r.diagnostics.items().empty());
    EXPECT_NE(r.diagnostics.items().front().message.find("PNG chunk at byte 115 declares 1694498886 bytes"), std::string::npos)
        << r.diagnostics.items().front().message;
}
