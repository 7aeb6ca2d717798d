// Helpers for the parse tests: load effect text from a MemoryFileSystem and describe
// diagnostics in failure messages.
#pragma once

#include <string>

#include <gtest/gtest.h>

#include "fxrt/parse/load_effect.h"

namespace fxrt::test {

// Parses `text` as "fx/test.fx" with `fs` serving includes.
inline LoadResult parseFx(const std::string& text, MemoryFileSystem* fs = nullptr, LoadOptions options = {}) {
    static MemoryFileSystem empty;
    options.fileSystem = fs ? fs : &empty;
    return parseFxEffect(text, "fx/test.fx", options);
}

// Parses and requires success; the effect is returned (empty EffectDesc on failure).
inline EffectDesc parseOk(const std::string& text, MemoryFileSystem* fs = nullptr, LoadOptions options = {}) {
    LoadResult r = parseFx(text, fs, options);
    EXPECT_TRUE(r.effect.has_value()) << formatGcc(r.diagnostics);
    EXPECT_FALSE(r.diagnostics.hasErrors()) << formatGcc(r.diagnostics);
    return r.effect ? *r.effect : EffectDesc{};
}

// The first error message, formatted GCC style ("" when there is none).
inline std::string firstError(const LoadResult& r) {
    for (const auto& d : r.diagnostics.items())
        if (d.severity == Severity::Error) return formatGcc(d);
    return "";
}

}  // namespace fxrt::test
