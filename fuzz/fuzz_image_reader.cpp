// libFuzzer target: decoding untrusted image files (goldens, textures, --input images) with
// fxrt::readImageFromMemory's limits: a forged header must be refused before the decoder
// allocates, and no input may crash, leak or trip a sanitizer.
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "fxrt/image/image_io.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    fxrt::ImageReadOptions options;
    options.maxDimension = 4096;  // small limits keep each run fast; the checks run all the same
    options.maxTexels = 1u << 20;
    fxrt::ImageReadResult r =
        fxrt::readImageFromMemory(std::string_view(reinterpret_cast<const char*>(data), size), "fuzz.png", options);
    if (r.image && (r.image->width() == 0 || r.image->height() == 0)) __builtin_trap();  // decoded means non-empty
    return 0;
}
