// fxrt parse: mechanical rewrites that make glslang accept what fxc accepts, same meaning.
//
// Each works on the token stream of one function body before the HLSL writer lays it out,
// so lines stay where they were (a rewritten token may push the rest of its own line).
#pragma once

#include <cstddef>
#include <set>
#include <string>
#include <string_view>
#include <vector>

#include "fxrt/parse/token.h"

namespace fxrt {

// fxc (D3D9-era HLSL) lets a `for (int i = ...)` variable live on after the loop, as in
// pre-standard C++: `for (int i = 0; ...) ...; for (i = 1; ...)`. glslang scopes it to the
// loop. Where the name is used after its loop without being declared again, the
// declaration moves in front of the loop (`int i; for (i = 0; ...)`). `body` is the
// function's `{`, `end` one past its `}`.
void hoistLeakedLoopVariables(std::vector<Token>& tokens, size_t body, size_t end);

// fxc takes a flat initializer list for an array of vectors or matrices
// (`float4 K[3] = {0, 0, 0, 0, 1, 1, 1, 1, 2, 2, 2, 2};`); glslang wants one value per element.
// Each run of components is wrapped in its constructor (`float4(0, 0, 0, 0), ...`). Applies
// to every `T name[N] = {` in [begin, end).
void groupFlatInitializers(std::vector<Token>& tokens, size_t begin, size_t end);

// fxc casts a vector to an array (`int I[4] = (int[4])In.BlendIndices;`, the DXSDK's skinning
// samples); glslang has no array casts. In an array declaration's initializer the cast is
// written out as an initializer list: `{(int)(In.BlendIndices)[0], ..., (int)(...)[3]}`.
void expandArrayCasts(std::vector<Token>& tokens, size_t body, size_t end);

// HLSL's matrix swizzles (`world._m30_m31_m32`, zero-based; `M._41_42_43`, one-based) reach
// glslang's SPIR-V generator as "Missing functionality: matrix swizzle", which compiles to
// wrong values without an error. Each is written out with element indexing on its postfix
// operand: one element `M[3][0]` (still assignable), several as a constructor
// `float3(M[3][0], M[3][1], M[3][2])`. A multi-element swizzle that is assigned to is left
// as it is (glslang's warning stays).
void expandMatrixSwizzles(std::vector<Token>& tokens, size_t body, size_t end);

// fxc (D3D9 and compatibility mode) lets shader code assign a non-static global: the
// assignment changes a per-invocation copy that starts as the host's value. glslang makes
// every such global a uniform and refuses. Names of `globals` that the function body
// [body, end) assigns (`g = ...`, `g.x += ...`, `g[i]++`) are added to `written`, unless the
// body declares its own variable of that name.
void findAssignedGlobals(const std::vector<Token>& tokens, size_t body, size_t end,
                         const std::set<std::string>& globals, std::set<std::string>& written);

// Such a global's uniform is renamed with HlslSource::kUniformCopySuffix (model/effect_desc.h).

// HLSL's `unsigned int` (the DXSDK's NBodyGravity: `for (unsigned int i = 0; ...)`) is a
// reserved word to glslang: every `unsigned int` in `tokens` becomes one `uint` token, at the
// position of `unsigned`.
void spellUnsignedIntAsUint(std::vector<Token>& tokens);

}  // namespace fxrt
