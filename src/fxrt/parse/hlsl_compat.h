// fxrt parse: mechanical rewrites that make glslang accept what fxc accepts, same meaning.
//
// Each works on the token stream of one function body before the HLSL writer lays it out,
// so lines stay where they were (a rewritten token may push the rest of its own line).
#pragma once

#include <cstddef>
#include <vector>

#include "fxrt/parse/token.h"

namespace fxrt {

// fxc (D3D9-era HLSL) lets a `for (int i = ...)` variable live on after the loop, as in
// pre-standard C++: `for (int i = 0; ...) ...; for (i = 1; ...)`. glslang scopes it to the
// loop. Where the name is used after its loop without being declared again, the
// declaration moves in front of the loop (`int i; for (i = 0; ...)`). `body` is the
// function's `{`, `end` one past its `}`.
void hoistLeakedLoopVariables(std::vector<Token>& tokens, size_t body, size_t end);

}  // namespace fxrt
