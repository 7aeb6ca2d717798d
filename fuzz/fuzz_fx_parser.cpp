// libFuzzer target: the .fx front end (Boost.Wave preprocessing, effect parser, HLSL writer).
//
// Includes resolve in a MemoryFileSystem that holds one real include and one that includes
// itself, so #include paths, guards and recursion limits are reached without disk access.
// The contract checked: a failed load always carries an error diagnostic; never a crash.
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "fxrt/core/file_system.h"
#include "fxrt/parse/load_effect.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    static fxrt::MemoryFileSystem fs = [] {
        fxrt::MemoryFileSystem m;
        m.set("fuzz/common.fxh", "#ifndef COMMON\n#define COMMON\nfloat4x4 WVP : WorldViewProjection;\n"
                                 "#define SCALE(x) ((x) * 2)\n#endif\n");
        m.set("fuzz/self.fxh", "#include \"self.fxh\"\n");
        m.set("fuzz/include/lib.fxh", "float LibValue = 1;\n");
        return m;
    }();
    static const fxrt::LoadOptions options = [] {
        fxrt::LoadOptions o;
        o.fileSystem = &fs;
        o.includeDirs = {"fuzz/include"};
        o.defines = {"FUZZ=1"};
        o.limits.maxFileBytes = 1u << 20;
        // Below the defaults so a macro bomb the fuzzer builds costs milliseconds, not 0.3 s.
        o.limits.maxMacroExpansionTokens = 1u << 14;
        o.limits.maxMacroExpansionWork = 1u << 16;
        o.limits.maxRenderTargetBytes = 64u << 20;
        return o;
    }();

    std::string_view text(reinterpret_cast<const char*>(data), size);
    auto loaded = fxrt::parseFxEffect(text, "fuzz/input.fx", options);
    if (!loaded.effect && !loaded.diagnostics.hasErrors()) {
        std::fprintf(stderr, "load failed without an error diagnostic\n");
        std::abort();
    }
    for (const auto& d : loaded.diagnostics.items())
        if (d.severity == fxrt::Severity::Error && d.location.file.empty()) {
            std::fprintf(stderr, "error without a file: %s\n", d.message.c_str());
            std::abort();
        }
    return 0;
}
