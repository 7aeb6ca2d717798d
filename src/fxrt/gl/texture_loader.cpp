#include "fxrt/gl/texture_loader.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <vector>

#include "fxrt/gl/device.h"
#include "fxrt/image/image.h"

namespace fxrt::gl {
namespace {

struct Image {
    int width = 0, height = 0;
    bool hdr = false;
    std::vector<uint8_t> bytes;  // RGBA8 or RGBA32F, top row first
    size_t texelSize() const { return hdr ? 16 : 4; }
};

// Only regular files (a FIFO or a device would block or never end); decoding, with every
// size check before it, is image_io's (one rule for effect textures, goldens and inputs).
bool readImage(const std::string& path, Image& image, std::string& error, const TextureFileLimits& limits) {
    namespace fs = std::filesystem;
    std::error_code ec;
    if (!fs::is_regular_file(path, ec)) {
        error = fs::exists(path, ec) ? "'" + path + "' is not a regular file" : "cannot load image '" + path + "': can't fopen";
        return false;
    }
    ImageReadResult read = readImageFile(path, limits);
    if (!read.image) {
        error = read.diagnostics.items().empty() ? "cannot load image '" + path + "'"
                                                 : "image '" + path + "': " + read.diagnostics.items().front().message;
        return false;
    }
    const fxrt::Image& decoded = *read.image;
    image.width = int(decoded.width());
    image.height = int(decoded.height());
    image.hdr = decoded.format() == ImageFormat::RGBA32F;
    if (image.hdr) {
        const auto* bytes = reinterpret_cast<const uint8_t*>(decoded.floats().data());
        image.bytes.assign(bytes, bytes + decoded.floats().size() * sizeof(float));
    } else {
        image.bytes = decoded.bytes();
    }
    return true;
}

// Copies the face-sized block at (fx, fy) (in face units) out of `image`.
std::vector<uint8_t> crop(const Image& image, int size, int fx, int fy) {
    std::vector<uint8_t> out(size_t(size) * size * image.texelSize());
    const size_t row = size_t(size) * image.texelSize();
    for (int y = 0; y < size; ++y) {
        const size_t src = ((size_t(fy) * size + y) * image.width + size_t(fx) * size) * image.texelSize();
        std::copy_n(&image.bytes[src], row, &out[y * row]);
    }
    return out;
}

int mipCount(int w, int h) { return 1 + int(std::floor(std::log2(std::max(1, std::max(w, h))))); }

}  // namespace

LoadedTexture uploadImage(Device& device, const fxrt::Image& image) {
    const Functions& gl = device.functions();
    LoadedTexture result;
    if (image.empty()) {
        result.error = "empty image";
        return result;
    }
    const bool hdr = image.format() == ImageFormat::RGBA32F;
    const int w = int(image.width()), h = int(image.height());
    result.kind = TextureKind::Texture2D;
    result.width = image.width();
    result.height = image.height();
    result.texture = device.createTexture(GL_TEXTURE_2D);
    gl.TextureStorage2D(result.texture.name(), mipCount(w, h), hdr ? GL_RGBA16F : GL_RGBA8, w, h);
    gl.TextureSubImage2D(result.texture.name(), 0, 0, 0, w, h, GL_RGBA, hdr ? GL_FLOAT : GL_UNSIGNED_BYTE,
                         hdr ? static_cast<const void*>(image.floats().data()) : static_cast<const void*>(image.bytes().data()));
    gl.GenerateTextureMipmap(result.texture.name());
    return result;
}

LoadedTexture loadTextureFile(Device& device, const std::string& path, TextureKind kind, const PathSandbox* sandbox,
                              const TextureFileLimits& limits) {
    const Functions& gl = device.functions();
    LoadedTexture result;
    if (kind != TextureKind::TextureCube) {
        if (kind == TextureKind::Texture3D || kind == TextureKind::Texture1D || kind == TextureKind::Texture2DArray) {
            result.error = "cannot load '" + path + "': only 2D and cube textures load from files";
            return result;
        }
        Image image;
        if (!readImage(path, image, result.error, limits)) return result;
        result.kind = TextureKind::Texture2D;
        result.width = uint32_t(image.width);
        result.height = uint32_t(image.height);
        result.texture = device.createTexture(GL_TEXTURE_2D);
        gl.TextureStorage2D(result.texture.name(), mipCount(image.width, image.height), image.hdr ? GL_RGBA16F : GL_RGBA8,
                            image.width, image.height);
        gl.TextureSubImage2D(result.texture.name(), 0, 0, 0, image.width, image.height, GL_RGBA,
                             image.hdr ? GL_FLOAT : GL_UNSIGNED_BYTE, image.bytes.data());
        gl.GenerateTextureMipmap(result.texture.name());
        return result;
    }

    // Cube: six faces as (image index, face x, face y) into one or six images.
    std::vector<Image> images;
    std::array<std::vector<uint8_t>, 6> faces;
    int size = 0;
    bool hdr = false;
    namespace fs = std::filesystem;
    Image single;
    std::string singleError;
    if (fs::exists(path) && readImage(path, single, singleError, limits)) {
        hdr = single.hdr;
        const int w = single.width, h = single.height;
        if (w == 6 * h) {
            size = h;
            for (int f = 0; f < 6; ++f) faces[f] = crop(single, size, f, 0);
        } else if (h == 6 * w) {
            size = w;
            for (int f = 0; f < 6; ++f) faces[f] = crop(single, size, 0, f);
        } else if (w * 3 == h * 4) {
            // Horizontal cross:    [+Y]
            //                  [-X][+Z][+X][-Z]
            //                      [-Y]
            size = w / 4;
            const int at[6][2] = {{2, 1}, {0, 1}, {1, 0}, {1, 2}, {1, 1}, {3, 1}};
            for (int f = 0; f < 6; ++f) faces[f] = crop(single, size, at[f][0], at[f][1]);
        } else {
            result.error = "cube map '" + path + "' is " + std::to_string(w) + "x" + std::to_string(h) +
                           ": expected a 6:1 or 1:6 strip or a 4:3 cross";
            return result;
        }
    } else {
        const fs::path p(path);
        const std::string stem = (p.parent_path() / p.stem()).string(), ext = p.extension().string();
        static const char* longNames[6] = {"posx", "negx", "posy", "negy", "posz", "negz"};
        static const char* shortNames[6] = {"px", "nx", "py", "ny", "pz", "nz"};
        for (int f = 0; f < 6; ++f) {
            std::string facePath = stem + "_" + longNames[f] + ext;
            if (!fs::exists(facePath)) facePath = stem + "_" + shortNames[f] + ext;
            // The face files go through the same sandbox as the named file (a face may be a
            // symlink to anywhere).
            if (sandbox && fs::exists(facePath) && !sandbox->allows(facePath)) {
                result.error = "cube face '" + facePath + "' is outside the sandbox root and the asset folders";
                return result;
            }
            Image face;
            if (!readImage(facePath, face, result.error, limits)) {
                if (!singleError.empty()) result.error = singleError;
                else result.error = "cube map '" + path + "' not found, nor its six face files (" + stem + "_posx" + ext + " ...)";
                return result;
            }
            if (face.width != face.height || (size && face.width != size)) {
                result.error = "cube face '" + facePath + "' must be square and the same size as the others";
                return result;
            }
            if (f > 0 && face.hdr != hdr) {
                result.error = "cube face '" + facePath + "' is " + (face.hdr ? "an HDR" : "an 8-bit") +
                               " image and the faces before it are not: all six must be HDR or all 8-bit";
                return result;
            }
            size = face.width;
            hdr = face.hdr;
            faces[f] = std::move(face.bytes);
        }
    }
    result.kind = TextureKind::TextureCube;
    result.width = result.height = uint32_t(size);
    result.texture = device.createTexture(GL_TEXTURE_CUBE_MAP);
    gl.TextureStorage2D(result.texture.name(), mipCount(size, size), hdr ? GL_RGBA16F : GL_RGBA8, size, size);
    for (int f = 0; f < 6; ++f)
        gl.TextureSubImage3D(result.texture.name(), 0, 0, 0, f, size, size, 1, GL_RGBA, hdr ? GL_FLOAT : GL_UNSIGNED_BYTE,
                             faces[f].data());
    gl.GenerateTextureMipmap(result.texture.name());
    return result;
}

}  // namespace fxrt::gl
