// Loads and compiles a tiny effect through the installed fxrt package, and prints what it got.
// Exit 0 only when the effect loaded, compiled without errors and produced GLSL for both stages.
#include <cstdio>

#include <fxrt/compile/compiler.h>
#include <fxrt/parse/load_effect.h>

static const char* kEffect = R"(
float4x4 WorldViewProjection : WORLDVIEWPROJECTION;
float4 Tint = {1, 0, 0, 1};
float4 VS(float3 p : POSITION) : POSITION { return mul(float4(p, 1), WorldViewProjection); }
float4 PS() : COLOR0 { return Tint; }
technique Main { pass P0 { VertexShader = compile vs_3_0 VS(); PixelShader = compile ps_3_0 PS(); } }
)";

int main() {
    fxrt::LoadResult loaded = fxrt::parseFxEffect(kEffect, "consumer.fx");
    for (const auto& d : loaded.diagnostics.items()) std::fprintf(stderr, "%s\n", fxrt::formatGcc(d).c_str());
    if (!loaded.effect || loaded.diagnostics.hasErrors()) return 1;
    fxrt::CompileResult compiled = fxrt::compileEffect(*loaded.effect);
    for (const auto& d : compiled.diagnostics.items()) std::fprintf(stderr, "%s\n", fxrt::formatGcc(d).c_str());
    if (!compiled.effect || compiled.diagnostics.hasErrors()) return 1;
    size_t glslShaders = 0;
    for (const auto& s : compiled.effect->shaders) glslShaders += s.glsl.empty() ? 0 : 1;
    std::printf("consumer: %zu technique(s), %zu shader(s) with GLSL (%s)\n", compiled.effect->techniques.size(),
                glslShaders, fxrt::compilerVersionString().c_str());
    return glslShaders >= 2 && compiled.effect->techniques.size() == 1 && compiled.effect->techniques[0].runnable ? 0 : 1;
}
