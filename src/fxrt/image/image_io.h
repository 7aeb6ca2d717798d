// fxrt image: reading PNG/JPEG/HDR (and what else stb_image reads) and writing PNG.
//
// stb_image/stb_image_write (Debian's libstb) do the codecs, privately to this module.
// A file that cannot be read or decoded, or is larger than the limit, comes back as a
// Diagnostic naming the file (images have no line/column), never as a crash or an empty
// image passed off as success. Writes go to a temporary file in the target folder that is
// renamed over the target only once complete, so a failed write never leaves a truncated
// PNG where a good one (a golden, a user's output) was.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

#include "fxrt/core/diagnostic.h"
#include "fxrt/core/file_system.h"
#include "fxrt/image/image.h"

namespace fxrt {

struct ImageReadOptions {
    uint32_t maxDimension = 16384;  // width or height beyond this is refused (untrusted files)
    uint64_t maxTexels = 64ull << 20;  // width x height (8192 x 8192)
    // Decoded bytes per byte of file: deflate tops out near 1032:1, so more means a header
    // that declares texels the file does not hold (stb would pad them, allocating gigabytes).
    uint64_t maxExpansion = 1100;
    uint64_t maxFileBytes = 256ull << 20;
    FileSystem* fileSystem = nullptr;  // nullptr: the disk
};

struct ImageReadResult {
    std::optional<Image> image;  // HDR files give RGBA32F, everything else RGBA8
    Diagnostics diagnostics;
};

ImageReadResult readImageFile(const std::string& path, const ImageReadOptions& options = {});
// Encoded bytes; `name` labels diagnostics.
ImageReadResult readImageFromMemory(std::string_view bytes, const std::string& name,
                                    const ImageReadOptions& options = {});

// PNG bytes of the image (float images are clamped to 0..1 and rounded to 8 bits).
// Empty on failure (an empty image).
std::string encodePng(const Image& image);

// Writes `image` as PNG at `path` (temporary file + rename). Returns false and adds an
// error to `diagnostics` on failure.
bool writePngFile(const Image& image, const std::string& path, Diagnostics& diagnostics);

// Writes bytes to `path` via a temporary file in the same folder + rename (used for
// every file fxrt's image tools produce, the HTML report included).
bool writeFileAtomically(const std::string& path, std::string_view contents, Diagnostics& diagnostics);

}  // namespace fxrt
