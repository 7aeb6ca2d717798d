// libFuzzer target: the DDS reader on untrusted texture files: a forged header (sizes, mip
// counts, array sizes, formats) must be refused by message before anything is allocated or
// read past the end, and what it accepts must describe only bytes the file holds.
#include <cstddef>
#include <cstdint>
#include <vector>

#include "fxrt/image/dds_file.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    fxrt::ImageReadOptions options;
    options.maxDimension = 4096;
    options.maxTexels = 1u << 20;
    const std::vector<uint8_t> bytes(data, data + size);
    fxrt::DdsReadResult r = fxrt::readDds(bytes, "fuzz.dds", options);
    if (r.image) {
        for (const auto& level : r.image->levels)
            if (level.offset + level.size > r.image->data.size()) __builtin_trap();  // a level outside the data
        if (r.image->levels.size() != size_t(r.image->layers) * r.image->mipLevels) __builtin_trap();
    }
    return 0;
}
