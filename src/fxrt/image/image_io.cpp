#include "fxrt/image/image_io.h"

#include "fxrt/core/output_policy.h"

#include <fmt/format.h>
#include <stb_image.h>
#include <stb_image_write.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <memory>
#include <random>

#include <unistd.h>

namespace fxrt {

namespace {

SourceLocation fileLocation(const std::string& path) { return SourceLocation{path, 0, 0}; }

}  // namespace

ImageReadResult readImageFromMemory(std::string_view bytes, const std::string& name,
                                    const ImageReadOptions& options) {
    ImageReadResult result;
    if (bytes.empty()) {
        result.diagnostics.error(fileLocation(name), "image file is empty");
        return result;
    }
    if (bytes.size() > size_t(INT32_MAX)) {
        result.diagnostics.error(fileLocation(name), "image file is larger than 2 GiB");
        return result;
    }
    const auto* data = reinterpret_cast<const stbi_uc*>(bytes.data());
    const int length = static_cast<int>(bytes.size());
    int w = 0, h = 0, channels = 0;
    // Check the header first so a hostile size never reaches the decoder's allocation.
    if (!stbi_info_from_memory(data, length, &w, &h, &channels)) {
        result.diagnostics.error(fileLocation(name),
                                 fmt::format("cannot decode image: {} (PNG, JPEG, HDR, BMP, TGA are read)",
                                             stbi_failure_reason() ? stbi_failure_reason() : "unknown format"));
        return result;
    }
    if (w <= 0 || h <= 0 || uint32_t(w) > options.maxDimension || uint32_t(h) > options.maxDimension) {
        result.diagnostics.error(fileLocation(name),
                                 fmt::format("image is {}x{}; the limit is {} pixels a side", w, h,
                                             options.maxDimension));
        return result;
    }
    // PNG chunks declare their own length, and stb allocates a chunk's declared size before it
    // reads it: a chunk longer than what is left of the file is a forged header (an 8x8 PNG
    // with an IDAT "of 2 GiB" made stb ask for 2 GiB).
    if (bytes.size() >= 8 && std::memcmp(bytes.data(), "\x89PNG\r\n\x1a\n", 8) == 0) {
        for (size_t at = 8; at + 8 <= bytes.size();) {
            const auto* b = reinterpret_cast<const unsigned char*>(bytes.data()) + at;
            const uint64_t chunk = uint64_t(b[0]) << 24 | uint64_t(b[1]) << 16 | uint64_t(b[2]) << 8 | b[3];
            if (chunk > bytes.size() - at - 8) {
                result.diagnostics.error(fileLocation(name),
                                         fmt::format("PNG chunk at byte {} declares {} bytes, more than the file holds after "
                                                     "it (a truncated or forged file)",
                                                     at, chunk));
                return result;
            }
            if (std::memcmp(b + 4, "IEND", 4) == 0) break;
            at += 12 + chunk;  // length, type, data, CRC
        }
    }
    const bool hdr = stbi_is_hdr_from_memory(data, length) != 0;
    const uint64_t texels = uint64_t(w) * uint64_t(h);
    if (texels > options.maxTexels) {
        result.diagnostics.error(fileLocation(name), fmt::format("image is {}x{}: more than the limit of {} texels", w, h,
                                                                 options.maxTexels));
        return result;
    }
    if (texels * (hdr ? 16 : 4) > (uint64_t(length) + 4096) * options.maxExpansion) {
        result.diagnostics.error(fileLocation(name),
                                 fmt::format("image declares {}x{} texels in {} bytes: more than any compression holds "
                                             "(a truncated or forged header)",
                                             w, h, length));
        return result;
    }
    if (hdr) {
        std::unique_ptr<float, void (*)(void*)> pixels(stbi_loadf_from_memory(data, length, &w, &h, &channels, 4),
                                                       stbi_image_free);
        if (!pixels) {
            result.diagnostics.error(fileLocation(name), fmt::format("cannot decode HDR image: {}",
                                                                     stbi_failure_reason()));
            return result;
        }
        Image image(uint32_t(w), uint32_t(h), ImageFormat::RGBA32F);
        std::memcpy(image.floats().data(), pixels.get(), image.floats().size() * sizeof(float));
        result.image = std::move(image);
        return result;
    }
    std::unique_ptr<stbi_uc, void (*)(void*)> pixels(stbi_load_from_memory(data, length, &w, &h, &channels, 4),
                                                     stbi_image_free);
    if (!pixels) {
        result.diagnostics.error(fileLocation(name), fmt::format("cannot decode image: {}", stbi_failure_reason()));
        return result;
    }
    Image image(uint32_t(w), uint32_t(h), ImageFormat::RGBA8);
    std::memcpy(image.bytes().data(), pixels.get(), image.bytes().size());
    result.image = std::move(image);
    return result;
}

ImageReadResult readImageFile(const std::string& path, const ImageReadOptions& options) {
    DiskFileSystem disk;
    FileSystem& fs = options.fileSystem ? *options.fileSystem : disk;
    if (auto size = fs.fileSize(path); size && *size > options.maxFileBytes) {
        ImageReadResult result;
        result.diagnostics.error(fileLocation(path), fmt::format("image file is {} bytes, more than the limit of {}", *size,
                                                                 options.maxFileBytes));
        return result;
    }
    std::optional<std::string> bytes = fs.readFile(path);
    if (!bytes) {
        ImageReadResult result;
        result.diagnostics.error(fileLocation(path), "cannot read image file (missing or unreadable)");
        return result;
    }
    return readImageFromMemory(*bytes, path, options);
}

std::string encodePng(const Image& image) {
    if (image.empty()) return {};
    const Image rgba8 = image.toRgba8();
    std::string out;
    auto append = [](void* context, void* data, int size) {
        static_cast<std::string*>(context)->append(static_cast<const char*>(data), size_t(size));
    };
    const int ok = stbi_write_png_to_func(append, &out, int(rgba8.width()), int(rgba8.height()), 4,
                                          rgba8.bytes().data(), int(rgba8.width() * 4));
    if (!ok) return {};
    return out;
}

bool writeFileAtomically(const std::string& path, std::string_view contents, Diagnostics& diagnostics) {
    namespace fs = std::filesystem;
    const fs::path target(path);
    const fs::path dir = target.has_parent_path() ? target.parent_path() : fs::path(".");
    // A unique name beside the target: rename() is atomic only within one filesystem.
    std::random_device rd;
    if (auto refusal = outputRefusal(path)) {
        diagnostics.error(fileLocation(path), *refusal);
        return false;
    }
    const fs::path temp = dir / fmt::format(".{}.{}-{:08x}.tmp", target.filename().string(), getpid(), rd());
    FILE* f = std::fopen(temp.c_str(), "wb");
    if (!f) {
        diagnostics.error(fileLocation(path), fmt::format("cannot create file: {}", std::strerror(errno)));
        return false;
    }
    const bool written = std::fwrite(contents.data(), 1, contents.size(), f) == contents.size() && std::fflush(f) == 0;
    const int writeErrno = errno;
    const bool closed = std::fclose(f) == 0;
    // A full disk often shows only when the buffer is flushed or closed: keep that errno.
    const int closeErrno = errno;
    if (!written || !closed) {
        std::error_code ignored;
        fs::remove(temp, ignored);
        diagnostics.error(fileLocation(path),
                          fmt::format("cannot write file: {}", std::strerror(!written ? writeErrno : closeErrno)));
        return false;
    }
    if (std::rename(temp.c_str(), target.c_str()) != 0) {
        const int renameErrno = errno;
        std::error_code ignored;
        fs::remove(temp, ignored);
        diagnostics.error(fileLocation(path), fmt::format("cannot replace file: {}", std::strerror(renameErrno)));
        return false;
    }
    return true;
}

bool writePngFile(const Image& image, const std::string& path, Diagnostics& diagnostics) {
    if (image.empty()) {
        diagnostics.error(fileLocation(path), "refusing to write an empty (0x0) image");
        return false;
    }
    const std::string png = encodePng(image);
    if (png.empty()) {
        diagnostics.error(fileLocation(path), "PNG encoding failed");
        return false;
    }
    return writeFileAtomically(path, png, diagnostics);
}

}  // namespace fxrt
