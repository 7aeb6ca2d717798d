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
#include "fx_fuzz_inputs.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    static fxrt::MemoryFileSystem fs = [] {
        fxrt::MemoryFileSystem m;
        fxrt::fuzz::addFxIncludes(m);
        m.set("fuzz/self.fxh", "#include \"self.fxh\"\n");
        return m;
    }();
    static const fxrt::LoadOptions options = [] {
        fxrt::LoadOptions o = fxrt::fuzz::fxLoadOptions(fs);
        o.limits.maxFileBytes = 1u << 20;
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
