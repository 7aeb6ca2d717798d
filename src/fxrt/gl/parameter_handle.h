// fxrt gl: a parameter resolved once (by name or semantic) to a typed handle; a texture slot
// resolved once to a handle.
//
// Effect::set/get take a handle, never a name, so the per-frame path does no string
// lookups; the handle carries the parameter's type so a mismatch is caught at the call.
#pragma once

#include <cstdint>

#include "fxrt/model/effect_desc.h"

namespace fxrt::gl {

struct ParameterHandle {
    uint32_t index = kNoIndex;  // into EffectDesc::parameters
    ValueType type;
    bool valid() const { return index != kNoIndex; }
    explicit operator bool() const { return valid(); }
};

// A texture slot resolved once (by a texture's name or a sampler's, meaning its texture), so
// hosts that rebind every frame (a scene image after a reload) do no string lookups.
struct TextureHandle {
    uint32_t index = kNoIndex;  // into EffectDesc::textures
    bool valid() const { return index != kNoIndex; }
    explicit operator bool() const { return valid(); }
};

}  // namespace fxrt::gl
