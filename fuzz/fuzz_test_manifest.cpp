// libFuzzer target: `fxrt test` manifests (untrusted JSON naming effects, goldens and
// textures). Parsing must never crash and every path it accepts must pass the sandbox
// rules (effects and textures inside the root, goldens inside the manifest's folder).
#include <cstddef>
#include <cstdint>
#include <string>

#include "fxrt/core/path_sandbox.h"
#include "test_manifest.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    const std::string text(reinterpret_cast<const char*>(data), size);
    // A path that does not exist: nothing is read, and resolving stays lexical.
    const std::string manifest = "/nonexistent-fxrt-fuzz/suite/manifest.json";
    fxrt::cli::TestManifest m = fxrt::cli::parseTestManifest(text, manifest);
    const fxrt::PathSandbox goldens(manifest, "/nonexistent-fxrt-fuzz/suite", {}, false);
    for (const auto& c : m.cases)
        if (!goldens.allows(c.goldenPath)) __builtin_trap();  // a golden outside was accepted
    return 0;
}
