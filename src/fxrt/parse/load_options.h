// fxrt parse: what a front end may read, and the limits it enforces.
//
// Effect files are untrusted input (they are shared and downloaded): includes and texture
// paths resolve only inside the sandbox root and the configured folders unless
// allowPathsOutside is set, and every size that could exhaust memory has a limit that
// produces a diagnostic instead.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "fxrt/core/diagnostic.h"
#include "fxrt/core/file_system.h"
#include "fxrt/model/effect_desc.h"

namespace fxrt {

class PreprocessMemo;

struct LoadLimits {
    uint64_t maxFileBytes = 16u << 20;     // one source file
    uint32_t maxIncludeDepth = 32;
    // #include directives processed in one load (a file included again counts again), so a
    // fan-out (a file that includes the next 16 times, 7 levels deep) stops early.
    uint32_t maxIncludeOpenings = 20000;
    uint32_t maxNestingDepth = 256;        // braces/parentheses in effect syntax
    uint32_t maxTechniques = 1024;
    uint32_t maxPassesPerTechnique = 256;
    uint32_t maxParameters = 65536;
    uint32_t maxArraySize = 65536;
    uint32_t maxAnnotationsPerItem = 1024;
    uint32_t maxStringBytes = 1u << 20;     // one string literal / annotation
    uint32_t maxTextureDimension = 16384;   // render targets
    uint64_t maxRenderTargetBytes = 1ull << 30;  // all render targets together
    uint64_t maxMacroExpansionTokens = 4u << 20;  // tokens in the preprocessed effect
    // Tokens macro expansion copies, counted at every nesting level: Boost.Wave expands a
    // macro completely before any of it comes out, so a chain like `#define A1 A0 A0` ... is
    // stopped by this count while expanding (4M: ~0.3 s of Wave; shipped effects need < 2000).
    uint64_t maxMacroExpansionWork = 4u << 20;
};

struct LoadOptions {
    std::vector<std::string> includeDirs;  // searched after the including file's folder
    std::vector<std::string> assetDirs;    // where texture files may live, besides the effect's folder
    std::vector<std::string> defines;      // "NAME" or "NAME=VALUE"
    // The sandbox root: includes, code files and textures must end inside it (or the effect's
    // folder, includeDirs, assetDirs). Empty: the current directory when the effect lies
    // inside it, else the effect's folder (core/path_sandbox.h).
    std::string root;
    bool allowPathsOutside = false;        // permit absolute paths and escapes from the root
    LoadLimits limits;
    FileSystem* fileSystem = nullptr;      // nullptr: the disk
    // Hot reload: the previous preprocessing of this effect, so an edit of a few lines of
    // code is spliced in instead of re-running Wave over everything (parse/preprocess_memo.h).
    PreprocessMemo* preprocessMemo = nullptr;
};

struct LoadResult {
    std::optional<EffectDesc> effect;  // present when no error stopped loading
    Diagnostics diagnostics;
};

}  // namespace fxrt
