// fxrt gl: image files to GL textures (stb: PNG, JPEG, HDR, TGA, BMP).
//
// 2D files upload top row first (D3D's texel row 0 is the top, and the runtime's
// upper-left origin keeps it so). Cube maps come from one file in a 6:1 horizontal strip,
// 1:6 vertical strip (faces +X,-X,+Y,-Y,+Z,-Z) or a 4:3 horizontal cross, or from six files
// `<stem>_posx<ext>` ... `_negz` (also `_px`...`_nz`) next to the named one. Mipmaps are
// generated. Failures return a message; the caller substitutes the error texture. Only
// regular files are read, and each is checked against TextureFileLimits before decoding.
#pragma once

#include <cstdint>
#include <string>

#include "fxrt/core/path_sandbox.h"
#include "fxrt/gl/gl_object.h"
#include "fxrt/image/image_io.h"
#include "fxrt/model/enums.h"

namespace fxrt::gl {

class Device;

struct LoadedTexture {
    Object texture;
    TextureKind kind = TextureKind::Texture2D;
    uint32_t width = 0, height = 0;
    std::string error;  // non-empty on failure (texture then empty)
};

// What an image file may cost before it is decoded (image_io's limits: a small PNG or TGA
// header can declare 20000 x 20000 texels, and stb would allocate gigabytes).
using TextureFileLimits = ImageReadOptions;

// A 2D texture of `image` (RGBA8 or RGBA32F -> RGBA16F) with a mip chain, row 0 at the top.
LoadedTexture uploadImage(Device& device, const fxrt::Image& image);

// `sandbox`, when given, must allow every file read (the named one and the six face files
// a cube may fall back to), after resolving symlinks.
LoadedTexture loadTextureFile(Device& device, const std::string& path, TextureKind kind,
                              const PathSandbox* sandbox = nullptr, const TextureFileLimits& limits = {});

}  // namespace fxrt::gl
