// libFuzzer target: the JSON effect loader, and the writer's promise that what it writes
// loads back to the same text (write(load(write(e))) == write(e)).
//
// Files come from a MemoryFileSystem (no disk access, no writes); a crash, a sanitizer
// report or a broken round trip aborts and libFuzzer keeps the input.
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "fxrt/core/file_system.h"
#include "fxrt/parse/json_effect.h"

namespace {

fxrt::LoadOptions fuzzOptions(fxrt::MemoryFileSystem& fs) {
    fxrt::LoadOptions options;
    options.fileSystem = &fs;
    options.includeDirs = {"fuzz/include"};
    // Small limits keep each run fast; the limit checks themselves are exercised too.
    options.limits.maxFileBytes = 1u << 20;
    options.limits.maxNestingDepth = 64;
    options.limits.maxRenderTargetBytes = 64u << 20;
    options.limits.maxMacroExpansionTokens = 1u << 14;  // the JSON's HLSL goes through Boost.Wave too
    options.limits.maxMacroExpansionWork = 1u << 16;
    return options;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    static fxrt::MemoryFileSystem fs = [] {
        fxrt::MemoryFileSystem m;
        m.set("fuzz/code.hlsl", "float4 PS() : COLOR { return 1; }\n");
        m.set("fuzz/include/common.hlsl", "float4x4 WVP : WorldViewProjection;\n");
        return m;
    }();
    static const fxrt::LoadOptions options = fuzzOptions(fs);

    std::string_view text(reinterpret_cast<const char*>(data), size);
    auto loaded = fxrt::parseJsonEffect(text, "fuzz/input.json", options);
    if (!loaded.effect) {
        if (!loaded.diagnostics.hasErrors()) {
            std::fprintf(stderr, "load failed without an error diagnostic\n");
            std::abort();
        }
        return 0;
    }
    std::string written = fxrt::writeJsonEffect(*loaded.effect);
    auto reloaded = fxrt::parseJsonEffect(written, "fuzz/input.json", options);
    if (!reloaded.effect) {
        std::fprintf(stderr, "written JSON does not load:\n%s\n", written.c_str());
        for (const auto& d : reloaded.diagnostics.items()) std::fprintf(stderr, "%s\n", fxrt::formatGcc(d).c_str());
        std::abort();
    }
    std::string rewritten = fxrt::writeJsonEffect(*reloaded.effect);
    if (rewritten != written) {
        std::fprintf(stderr, "write(load(write(e))) != write(e):\n--- first\n%s\n--- second\n%s\n", written.c_str(),
                     rewritten.c_str());
        std::abort();
    }
    return 0;
}
