// fxrt gl: image files to GL textures (stb: PNG, JPEG, HDR, TGA, BMP).
//
// 2D files upload top row first (D3D's texel row 0 is the top, and the runtime's
// upper-left origin keeps it so). Cube maps come from one file in a 6:1 horizontal strip,
// 1:6 vertical strip (faces +X,-X,+Y,-Y,+Z,-Z) or a 4:3 horizontal cross, or from six files
// `<stem>_posx<ext>` ... `_negz` (also `_px`...`_nz`) next to the named one. Mipmaps are
// generated. Failures return a message; the caller substitutes the error texture.
#pragma once

#include <string>

#include "fxrt/gl/gl_object.h"
#include "fxrt/model/enums.h"

namespace fxrt::gl {

class Device;

struct LoadedTexture {
    Object texture;
    TextureKind kind = TextureKind::Texture2D;
    uint32_t width = 0, height = 0;
    std::string error;  // non-empty on failure (texture then empty)
};

LoadedTexture loadTextureFile(Device& device, const std::string& path, TextureKind kind);

}  // namespace fxrt::gl
