#include "fxrt/gl/texture_loader.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string_view>
#include <memory>
#include <vector>

#include "fxrt/gl/device.h"
#include "fxrt/image/dds_file.h"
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

// EXT_texture_sRGB's S3TC formats (glcorearb.h has only the linear ones).
constexpr GLenum kSrgbDxt1 = 0x8C4D, kSrgbDxt3 = 0x8C4E, kSrgbDxt5 = 0x8C4F;

struct GlFormat {
    GLenum internal, format = 0, type = 0;  // format/type 0: compressed
    bool alphaOne = false;                  // BGRX: the file's fourth byte is not alpha
};

GlFormat glFormatOf(DdsFormat f, bool srgb) {
    switch (f) {
        case DdsFormat::RGBA8: return {GLenum(srgb ? GL_SRGB8_ALPHA8 : GL_RGBA8), GL_RGBA, GL_UNSIGNED_BYTE};
        case DdsFormat::BGRA8: return {GLenum(srgb ? GL_SRGB8_ALPHA8 : GL_RGBA8), GL_BGRA, GL_UNSIGNED_BYTE};
        case DdsFormat::BGRX8: return {GLenum(srgb ? GL_SRGB8_ALPHA8 : GL_RGBA8), GL_BGRA, GL_UNSIGNED_BYTE, true};
        case DdsFormat::RGB10A2: return {GL_RGB10_A2, GL_RGBA, GL_UNSIGNED_INT_2_10_10_10_REV};
        case DdsFormat::RG16: return {GL_RG16, GL_RG, GL_UNSIGNED_SHORT};
        case DdsFormat::R8: return {GL_R8, GL_RED, GL_UNSIGNED_BYTE};
        case DdsFormat::RG8: return {GL_RG8, GL_RG, GL_UNSIGNED_BYTE};
        case DdsFormat::R16F: return {GL_R16F, GL_RED, GL_HALF_FLOAT};
        case DdsFormat::RG16F: return {GL_RG16F, GL_RG, GL_HALF_FLOAT};
        case DdsFormat::RGBA16F: return {GL_RGBA16F, GL_RGBA, GL_HALF_FLOAT};
        case DdsFormat::R32F: return {GL_R32F, GL_RED, GL_FLOAT};
        case DdsFormat::RG32F: return {GL_RG32F, GL_RG, GL_FLOAT};
        case DdsFormat::RGBA32F: return {GL_RGBA32F, GL_RGBA, GL_FLOAT};
        case DdsFormat::RGBA16: return {GL_RGBA16, GL_RGBA, GL_UNSIGNED_SHORT};
        case DdsFormat::BC1: return {GLenum(srgb ? kSrgbDxt1 : GL_COMPRESSED_RGBA_S3TC_DXT1_EXT)};
        case DdsFormat::BC2: return {GLenum(srgb ? kSrgbDxt3 : GL_COMPRESSED_RGBA_S3TC_DXT3_EXT)};
        case DdsFormat::BC3: return {GLenum(srgb ? kSrgbDxt5 : GL_COMPRESSED_RGBA_S3TC_DXT5_EXT)};
        case DdsFormat::BC4: return {GL_COMPRESSED_RED_RGTC1};
        case DdsFormat::BC4Signed: return {GL_COMPRESSED_SIGNED_RED_RGTC1};
        case DdsFormat::BC5: return {GL_COMPRESSED_RG_RGTC2};
        case DdsFormat::BC5Signed: return {GL_COMPRESSED_SIGNED_RG_RGTC2};
        case DdsFormat::BC6HUnsigned: return {GL_COMPRESSED_RGB_BPTC_UNSIGNED_FLOAT};
        case DdsFormat::BC6HSigned: return {GL_COMPRESSED_RGB_BPTC_SIGNED_FLOAT};
        case DdsFormat::BC7: return {GLenum(srgb ? GL_COMPRESSED_SRGB_ALPHA_BPTC_UNORM : GL_COMPRESSED_RGBA_BPTC_UNORM)};
    }
    return {GL_RGBA8, GL_RGBA, GL_UNSIGNED_BYTE};
}

bool hasExtension(const Functions& gl, std::string_view name) {
    GLint count = 0;
    gl.GetIntegerv(GL_NUM_EXTENSIONS, &count);
    for (GLint i = 0; i < count; ++i)
        if (const auto* e = reinterpret_cast<const char*>(gl.GetStringi(GL_EXTENSIONS, GLuint(i))); e && name == e) return true;
    return false;
}

const char* kindName(TextureKind kind) {
    switch (kind) {
        case TextureKind::TextureCube: return "a cube map";
        case TextureKind::Texture3D: return "a volume (3D) texture";
        case TextureKind::Texture2DArray: return "a 2D array";
        default: return "a 2D texture";
    }
}

// A DDS file as it is stored: BC blocks uploaded compressed (RGTC and BPTC are core GL 4.5;
// S3TC, BC1-BC3, needs GL_EXT_texture_compression_s3tc), mip chains as given; a file without
// mips of an uncompressed format gets them generated.
LoadedTexture uploadDds(Device& device, const std::string& path, TextureKind wanted, const TextureFileLimits& limits) {
    const Functions& gl = device.functions();
    LoadedTexture result;
    DdsReadResult read = readDdsFile(path, limits);
    if (!read.image) {
        result.error = "'" + path + "': " + (read.diagnostics.items().empty() ? "cannot read it" : read.diagnostics.items().front().message);
        return result;
    }
    const DdsImage& dds = *read.image;
    const TextureKind kind = dds.kind == DdsKind::TextureCube ? TextureKind::TextureCube
                             : dds.kind == DdsKind::Texture3D ? TextureKind::Texture3D
                             : dds.kind == DdsKind::Texture2DArray ? TextureKind::Texture2DArray
                                                                   : TextureKind::Texture2D;
    const bool wants2D = wanted == TextureKind::Texture2D || wanted == TextureKind::Unspecified;
    if (kind != wanted && !(wants2D && kind == TextureKind::Texture2D)) {
        result.error = "'" + path + "' is " + kindName(kind) + "; the effect samples it as " + kindName(wants2D ? TextureKind::Texture2D : wanted);
        return result;
    }
    const GlFormat f = glFormatOf(dds.format, dds.srgb);
    const bool compressed = isBlockCompressed(dds.format);
    if ((dds.format == DdsFormat::BC1 || dds.format == DdsFormat::BC2 || dds.format == DdsFormat::BC3) &&
        !hasExtension(gl, "GL_EXT_texture_compression_s3tc")) {
        result.error = "'" + path + "' is " + std::string(ddsFormatName(dds.format)) +
                       " (S3TC), which this GL does not have (GL_EXT_texture_compression_s3tc)";
        return result;
    }
    const bool generate = dds.mipLevels == 1 && !compressed;
    const GLsizei levels = generate ? mipCount(int(std::max({dds.width, dds.height, dds.depth})), 1) : GLsizei(dds.mipLevels);
    const GLenum target = kind == TextureKind::TextureCube ? GL_TEXTURE_CUBE_MAP : kind == TextureKind::Texture3D ? GL_TEXTURE_3D
                          : kind == TextureKind::Texture2DArray ? GL_TEXTURE_2D_ARRAY : GL_TEXTURE_2D;
    result.texture = device.createTexture(target);
    const GLuint tex = result.texture.name();
    if (target == GL_TEXTURE_3D) gl.TextureStorage3D(tex, levels, f.internal, GLsizei(dds.width), GLsizei(dds.height), GLsizei(dds.depth));
    else if (target == GL_TEXTURE_2D_ARRAY) gl.TextureStorage3D(tex, levels, f.internal, GLsizei(dds.width), GLsizei(dds.height), GLsizei(dds.layers));
    else gl.TextureStorage2D(tex, levels, f.internal, GLsizei(dds.width), GLsizei(dds.height));
    for (uint32_t layer = 0; layer < dds.layers; ++layer)
        for (uint32_t mip = 0; mip < dds.mipLevels; ++mip) {
            const DdsImage::Level& l = dds.level(layer, mip);
            const uint8_t* data = dds.data.data() + l.offset;
            const GLint z = target == GL_TEXTURE_2D ? 0 : target == GL_TEXTURE_3D ? 0 : GLint(layer);
            const GLsizei depth = target == GL_TEXTURE_3D ? GLsizei(l.depth) : 1;
            if (target == GL_TEXTURE_2D) {
                if (compressed) gl.CompressedTextureSubImage2D(tex, GLint(mip), 0, 0, GLsizei(l.width), GLsizei(l.height), f.internal, GLsizei(l.size), data);
                else gl.TextureSubImage2D(tex, GLint(mip), 0, 0, GLsizei(l.width), GLsizei(l.height), f.format, f.type, data);
            } else if (compressed) {
                gl.CompressedTextureSubImage3D(tex, GLint(mip), 0, 0, z, GLsizei(l.width), GLsizei(l.height), depth, f.internal, GLsizei(l.size), data);
            } else {
                gl.TextureSubImage3D(tex, GLint(mip), 0, 0, z, GLsizei(l.width), GLsizei(l.height), depth, f.format, f.type, data);
            }
        }
    if (f.alphaOne) gl.TextureParameteri(tex, GL_TEXTURE_SWIZZLE_A, GL_ONE);
    if (generate) gl.GenerateTextureMipmap(tex);
    else gl.TextureParameteri(tex, GL_TEXTURE_MAX_LEVEL, GLint(dds.mipLevels - 1));
    result.kind = kind;
    result.width = dds.width;
    result.height = dds.height;
    return result;
}

bool isDdsFile(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    std::vector<uint8_t> magic(4, 0);
    in.read(reinterpret_cast<char*>(magic.data()), 4);
    return in.gcount() == 4 && looksLikeDds(magic);
}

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
    {
        std::error_code ec;
        if (std::filesystem::is_regular_file(path, ec) && isDdsFile(path)) {
            if (sandbox && !sandbox->allows(path)) {
                result.error = "'" + path + "' is outside the sandbox root";
                return result;
            }
            return uploadDds(device, path, kind, limits);
        }
    }
    if (kind != TextureKind::TextureCube) {
        if (kind == TextureKind::Texture3D || kind == TextureKind::Texture1D || kind == TextureKind::Texture2DArray) {
            result.error = "cannot load '" + path + "': only 2D and cube textures load from image files (volume textures and arrays from .dds files)";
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
