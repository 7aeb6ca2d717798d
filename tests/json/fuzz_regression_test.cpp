// Regression fixtures for robustness (tests/fixtures/fuzz/): inputs found by the fuzzers
// (tools/fuzz.sh) or written to hit a limit. Each goes through what the fuzz targets run —
// .fx parser, JSON loader, compile — and must give a model or a positioned error, never a
// crash or a hang (CTest's timeout catches the latter).
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include "fxrt/compile/compiler.h"
#include "fxrt/parse/json_effect.h"
#include "fxrt/parse/load_effect.h"

using namespace fxrt;
namespace fs = std::filesystem;

namespace {

std::string readText(const fs::path& path) {
    std::ifstream in(path, std::ios::binary);
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
}

std::string diagnosticsText(const Diagnostics& diagnostics) {
    std::string s;
    for (const auto& d : diagnostics.items()) s += formatGcc(d) + "\n";
    return s;
}

// The front ends' promise for any input.
void expectModelOrPositionedError(const LoadResult& r, const std::string& what) {
    if (r.effect) return;
    ASSERT_TRUE(r.diagnostics.hasErrors()) << what << ": no model and no error";
    for (const auto& d : r.diagnostics.items())
        if (d.severity == Severity::Error) EXPECT_FALSE(d.location.file.empty()) << what << ": " << d.message;
}

// The fuzz targets' limits. The macro-expansion limit is lower than the default because
// Wave expands nested macros at roughly 70 us a token here (2^21 tokens of a macro bomb
// took over a minute with the default 4M limit; reported to the parse module).
LoadOptions fuzzOptions() {
    LoadOptions o;
    o.limits.maxMacroExpansionTokens = 1u << 14;
    return o;
}

}  // namespace

TEST(FuzzRegression, EveryFixtureGivesAModelOrAPositionedError) {
    fs::path dir = fs::path(FXRT_SOURCE_DIR) / "tests/fixtures/fuzz";
    ASSERT_TRUE(fs::is_directory(dir)) << dir;
    size_t count = 0;
    for (const auto& entry : fs::recursive_directory_iterator(dir)) {
        if (!entry.is_regular_file()) continue;
        // pending/: open findings of another module, run by their own (disabled) test below.
        if (entry.path().parent_path().filename() == "pending") continue;
        ++count;
        const std::string path = entry.path().string();
        SCOPED_TRACE(path);
        std::string text = readText(entry.path());
        std::string ext = entry.path().extension().string();
        std::vector<LoadResult> results;
        // A fuzzer artifact has no extension: it may be either form.
        if (ext != ".json") results.push_back(parseFxEffect(text, path, fuzzOptions()));
        if (ext != ".fx") results.push_back(parseJsonEffect(text, path, fuzzOptions()));
        for (const auto& r : results) {
            expectModelOrPositionedError(r, path);
            if (!r.effect) continue;
            auto compiled = compileEffect(*r.effect);
            EXPECT_TRUE(compiled.effect || compiled.diagnostics.hasErrors()) << path;
            auto reloaded = parseJsonEffect(writeJsonEffect(*r.effect), path + ".json");
            EXPECT_TRUE(reloaded.effect) << "written JSON does not load:\n" << diagnosticsText(reloaded.diagnostics);
        }
    }
    EXPECT_GT(count, 0u);
}

TEST(FuzzRegression, HostileInputsHitTheirLimits) {
    // Hand-written fixtures that must fail, with the message that names the limit.
    const std::map<std::string, std::string> expected = {
        {"deep_nesting.json", "JSON nesting deeper than the limit of 256"},
        {"huge_number.json", "number 1e999999 is out of range"},
        {"unpaired_surrogate.json", "unpaired UTF-16 surrogate"},
        {"self_include.fx", ""},
        {"unterminated.fx", ""},
        {"huge_render_target.fx", ""},
    };
    for (const auto& [name, message] : expected) {
        fs::path path = fs::path(FXRT_SOURCE_DIR) / "tests/fixtures/fuzz" / name;
        SCOPED_TRACE(name);
        ASSERT_TRUE(fs::exists(path));
        auto r = loadEffectFile(path.string(), fuzzOptions());
        EXPECT_FALSE(r.effect) << "should be refused";
        ASSERT_TRUE(r.diagnostics.hasErrors());
        const auto& first = r.diagnostics.items()[0];
        EXPECT_EQ(first.location.file, path.string()) << formatGcc(first);
        if (!message.empty()) EXPECT_NE(first.message.find(message), std::string::npos) << formatGcc(first);
    }
}

// Open finding for the parse module (preprocessor.cpp): a nested macro chain whose expansion
// is 2^40 tokens never finishes, because Boost.Wave expands a macro completely before the
// token-count limit (maxMacroExpansionTokens) sees its first token. Found while seeding the
// fuzzers; enable once the limit is enforced inside Wave's expansion hooks.
TEST(FuzzRegression, DISABLED_MacroBombIsRefusedQuickly) {
    fs::path path = fs::path(FXRT_SOURCE_DIR) / "tests/fixtures/fuzz/pending/macro_bomb.fx";
    auto r = loadEffectFile(path.string(), fuzzOptions());
    EXPECT_FALSE(r.effect);
    ASSERT_TRUE(r.diagnostics.hasErrors());
    EXPECT_NE(r.diagnostics.items()[0].message.find("limit"), std::string::npos) << formatGcc(r.diagnostics.items()[0]);
}
