// fxrt compile (internal): a light lexical scan of the cleaned HLSL unit.
//
// The compiler needs a few facts before glslang runs: which functions exist (entry points,
// did-you-mean, uniform-parameter wrappers), how each D3D9 sampler is used (tex2D vs texCUBE
// picks its declaration) and which D3D10 texture/SamplerState pairs the code samples (texture
// units are fixed per effect before any stage compiles, so every stage of a pass agrees).
// It is a tokenizer, not a parser: comments, strings and preprocessor lines are skipped,
// braces are counted. Anything it misses is caught later by glslang or SPIRV-Cross.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "fxrt/model/enums.h"

namespace fxrt::detail {

struct HlslParameter {
    std::string text;  // as declared, without a default value ("in float4 p : POSITION")
    std::string name;
    std::string defaultValue;  // "" when none
    bool isUniform = false;
};

struct HlslFunction {
    std::string name;
    std::string attributes;  // "[maxvertexcount(3)]" etc. written before the return type
    std::string returnType;  // "float4", "VSOut", "void"
    std::string semantic;    // return semantic without ':' ("" when none)
    std::vector<HlslParameter> parameters;
    uint32_t line = 0;       // line of the name in the unit (1-based, raw unit numbering)
    // The definition's bytes in the scanned text, attributes and return type to the closing
    // brace, and the names it calls (`name(` in its body: user functions and intrinsics).
    size_t begin = 0, end = 0;
    std::vector<std::string> calls;
};

struct HlslScan {
    std::vector<HlslFunction> functions;             // definitions only, in order
    std::vector<std::string> cbuffers;               // cbuffer/tbuffer names in order
    // (object, sampler) names of `obj.Sample*(s, ...)`/`obj.Gather*(s, ...)`, first use order.
    std::vector<std::pair<std::string, std::string>> samplePairs;
    // How D3D9 intrinsics use each sampler name: tex1D/tex2D/tex3D/texCUBE(name, ...).
    std::vector<std::pair<std::string, TextureKind>> samplerUses;
    // Structs with an array member (`float3 n[6] : SIXNORMS;`): glslang 12 crashes appending one
    // to a geometry shader stream, so the compiler must not hand such a shader to it.
    std::vector<std::string> structsWithArrays;
    // Structs with an SV_ClipDistance/SV_CullDistance member: glslang 12 crashes (SIGSEGV)
    // compiling a geometry shader that takes one as its input.
    std::vector<std::string> structsWithClipDistances;

    // Names called outside any function body (global initialisers, struct methods, prototypes).
    std::vector<std::string> topLevelCalls;

    const HlslFunction* findFunction(std::string_view name) const;
    TextureKind usedKind(std::string_view sampler) const;  // Unspecified when unused
};

HlslScan scanHlsl(std::string_view text);

// `text` with the body of every function that `entryPoint` cannot reach blanked out: a
// conservative call graph by name (overloads stay together; top-level calls are roots).
// Newlines and preprocessor lines (#line) stay, so every kept token keeps its line and
// column. glslang then parses what the shader can use, not the whole effect; the result
// is also what the shader's output depends on (the cache key).
std::string keepReachable(std::string_view text, const HlslScan& scan, std::string_view entryPoint);

// A global `static` variable initialised by a call to a user function (`static const float K
// = Helper(0.5);`) crashes glslang 12 (SIGSEGV) once an entry point reads it. D3D runs such
// initializers before the entry point, so the compiler does exactly that: the initializer is
// blanked out of `code` (same length, columns kept, `const` dropped) and returned as an
// assignment for every entry point's wrapper to run first, in declaration order.
struct DeferredInitializer {
    std::string assignment;  // "K = Helper(0.5);"
    std::string file;        // where the initializer was written (from the #line directives)
    uint32_t line = 0, column = 0;
};
std::vector<DeferredInitializer> deferCallingInitializers(std::string& code, const HlslScan& scan);

// `text` with the `uniform` qualifier of every function parameter replaced by spaces. fxc
// lets a function assign its uniform parameter (a copy, as every parameter is), glslang
// refuses; the compiler passes uniform arguments through a wrapper anyway. Same length, so
// every offset of `scan` and every column stays.
std::string withoutUniformParameterQualifiers(std::string_view text, const HlslScan& scan);

}  // namespace fxrt::detail
