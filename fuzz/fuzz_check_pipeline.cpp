// libFuzzer target: what `fxrt check` runs — load (.fx, or JSON when the input starts with
// '{'), then the HLSL rewrite and glslang -> SPIR-V -> SPIRV-Cross compile of every pass.
//
// No disk cache, no files written: the compiler runs with an empty CompileOptions::cacheDir
// and the loader reads includes from a MemoryFileSystem.
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "fxrt/compile/compiler.h"
#include "fxrt/core/file_system.h"
#include "fxrt/parse/json_effect.h"
#include "fxrt/parse/load_effect.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    static fxrt::MemoryFileSystem fs = [] {
        fxrt::MemoryFileSystem m;
        m.set("fuzz/common.fxh", "float4x4 WVP : WorldViewProjection;\n");
        m.set("fuzz/code.hlsl", "float4 PS() : COLOR { return 1; }\n");
        return m;
    }();
    static const fxrt::LoadOptions options = [] {
        fxrt::LoadOptions o;
        o.fileSystem = &fs;
        o.limits.maxFileBytes = 256u << 10;
        o.limits.maxMacroExpansionTokens = 1u << 14;
        o.limits.maxMacroExpansionWork = 1u << 16;
        o.limits.maxTechniques = 16;
        o.limits.maxPassesPerTechnique = 8;
        o.limits.maxRenderTargetBytes = 64u << 20;
        return o;
    }();

    std::string_view text(reinterpret_cast<const char*>(data), size);
    size_t first = text.find_first_not_of(" \t\r\n");
    bool json = first != std::string_view::npos && text[first] == '{';
    auto loaded = json ? fxrt::parseJsonEffect(text, "fuzz/input.json", options)
                       : fxrt::parseFxEffect(text, "fuzz/input.fx", options);
    if (!loaded.effect) return 0;
    fxrt::CompileOptions compileOptions;  // no cacheDir: nothing touches the disk
    auto compiled = fxrt::compileEffect(*loaded.effect, compileOptions);
    if (!compiled.effect && !compiled.diagnostics.hasErrors()) {
        std::fprintf(stderr, "compile failed without an error diagnostic\n");
        std::abort();
    }
    return 0;
}
