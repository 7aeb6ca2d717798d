// fxrt parse: HLSL intrinsics evaluated in constant expressions.
//
// D3DX evaluates a parameter's initializer when it loads the effect, calls included
// (`float3 L = normalize(float3(1, 1, -1));`, `float k = log2(64);`), so the effect
// parser's constant evaluator must too. Values are flat component lists (a float3 is three
// doubles); scalar arguments broadcast against vectors as in HLSL.
#pragma once

#include <string>
#include <string_view>
#include <vector>

namespace fxrt {

// True when `name` is an intrinsic the evaluator knows (case-sensitive, as HLSL is).
bool isConstantIntrinsic(std::string_view name);

// Applies intrinsic `name` to `args`; false with `why` when the arity or the component
// counts do not fit.
bool evaluateIntrinsic(std::string_view name, const std::vector<std::vector<double>>& args, std::vector<double>& out,
                       std::string& why);

}  // namespace fxrt
