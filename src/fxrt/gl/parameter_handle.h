// fxrt gl: a parameter resolved once (by name or semantic) to a typed handle.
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

}  // namespace fxrt::gl
