// fxrt CLI: the reflection `fxrt reflect --json` prints, built from a CompiledEffect.
//
// The whole effect as the runtime sees it: parameters (type, semantic, annotations,
// default, used per pass), textures (render targets), samplers (every state; unset states
// are null and take the Direct3D 9 default at run time), techniques -> passes (shaders,
// render states set by the file, targets, vertex inputs by semantic, sampler units,
// runnable + reasons) and the parameter block layouts. Key order is stable, so the output
// can be diffed and snapshot-tested. typeName()/valueToJson() are shared with `reflect`'s
// text form.
#pragma once

#include <string>

#include <nlohmann/json.hpp>

#include "fxrt/compile/compiled_effect.h"

namespace fxrt::cli {

// HLSL spelling of a type: "float4x4", "float3[4]", "bool", "texture2D", "samplerCUBE".
std::string typeName(const ValueType& type);
nlohmann::ordered_json valueToJson(const Value& value);
nlohmann::ordered_json reflectionToJson(const CompiledEffect& effect);

}  // namespace fxrt::cli
