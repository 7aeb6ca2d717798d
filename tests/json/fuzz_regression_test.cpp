// Regression fixtures for robustness (tests/fixtures/fuzz/): inputs found by the fuzzers
// (tools/fuzz.sh) or written to hit a limit. Each goes through what the fuzz targets run —
// .fx parser, JSON loader, compile — and must give a model or a positioned error, never a
// crash or a hang (CTest's timeout catches the latter).
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include <fmt/format.h>

#include "fxrt/compile/compiler.h"
#include "fxrt/parse/json_effect.h"
#include "fxrt/parse/load_effect.h"
#include "fxrt/parse/preprocessor.h"

using namespace fxrt;
namespace fs = std::filesystem;

namespace {

std::string readText(const fs::path& path) {
    std::ifstream in(path, std::ios::binary);
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
}

// The front ends' promise for any input.
void expectModelOrPositionedError(const LoadResult& r, const std::string& what) {
    if (r.effect) return;
    ASSERT_TRUE(r.diagnostics.hasErrors()) << what << ": no model and no error";
    for (const auto& d : r.diagnostics.items())
        if (d.severity == Severity::Error) EXPECT_FALSE(d.location.file.empty()) << what << ": " << d.message;
}

// The fuzz targets' limits: lower than the defaults so a macro bomb costs milliseconds.
LoadOptions fuzzOptions() {
    LoadOptions o;
    o.limits.maxMacroExpansionTokens = 1u << 14;
    o.limits.maxMacroExpansionWork = 1u << 16;
    return o;
}

// `#define A0 x x`, `#define A1 A0 A0` ... `#define A<depth> ...`, then `A<depth>` on the last line.
std::string macroChain(int depth) {
    std::string s = "#define A0 x x\n";
    for (int i = 1; i <= depth; ++i) s += "#define A" + std::to_string(i) + " A" + std::to_string(i - 1) + " A" + std::to_string(i - 1) + "\n";
    return s + "A" + std::to_string(depth) + "\n";
}

}  // namespace

TEST(FuzzRegression, EveryFixtureGivesAModelOrAPositionedError) {
    fs::path dir = fs::path(FXRT_SOURCE_DIR) / "tests/fixtures/fuzz";
    ASSERT_TRUE(fs::is_directory(dir)) << dir;
    size_t count = 0;
    for (const auto& entry : fs::recursive_directory_iterator(dir)) {
        if (!entry.is_regular_file()) continue;
        // pending/: open findings of another module, waiting for their fix.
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
            EXPECT_TRUE(reloaded.effect) << "written JSON does not load:\n" << formatGcc(reloaded.diagnostics);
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

// A chain of nested macros (2^40 tokens) used to take Boost.Wave minutes, because Wave
// expands a macro completely before the preprocessed-token limit sees its first token. The
// expansion hooks now count what Wave copies and stop it at maxMacroExpansionWork, with the
// error at the outermost macro use. Run with the default limits: the fixture must return.
TEST(FuzzRegression, MacroBombIsRefusedAtTheExpansionLimit) {
    fs::path path = fs::path(FXRT_SOURCE_DIR) / "tests/fixtures/fuzz/macro_bomb.fx";
    LoadOptions defaults;
    auto r = loadEffectFile(path.string(), defaults);
    EXPECT_FALSE(r.effect);
    ASSERT_TRUE(r.diagnostics.hasErrors());
    const auto& first = r.diagnostics.items()[0];
    EXPECT_EQ(first.location.file, path.string()) << formatGcc(first);
    EXPECT_EQ(first.location.line, 41u) << formatGcc(first);    // `float y = A39;`
    EXPECT_EQ(first.location.column, 11u) << formatGcc(first);  // the A39
    EXPECT_NE(first.message.find("'A39'"), std::string::npos) << formatGcc(first);
    EXPECT_NE(first.message.find(fmt::format("more than {} tokens", defaults.limits.maxMacroExpansionWork)),
              std::string::npos) << formatGcc(first);
    EXPECT_NE(first.message.find("maxMacroExpansionWork"), std::string::npos) << formatGcc(first);
}

// The same shape, small: the limit counts every nesting level, so a chain whose output fits
// is refused when its expansion work does not, and expands in full when it does.
TEST(FuzzRegression, MacroExpansionWorkCountsEveryNestingLevel) {
    const std::string text = macroChain(9);  // 2^10 tokens of output
    LoadOptions options;
    Diagnostics fits;
    auto full = preprocess(text, "chain.fx", options, fits);
    EXPECT_FALSE(fits.hasErrors()) << formatGcc(fits);
    EXPECT_EQ(full.tokens.size(), 1024u);

    options.limits.maxMacroExpansionWork = 1024;  // the output alone, without the levels above it
    Diagnostics refused;
    preprocess(text, "chain.fx", options, refused);
    ASSERT_TRUE(refused.hasErrors());
    EXPECT_EQ(formatGcc(refused.items()[0]),
              "chain.fx:11:1: error: expanding macro 'A9' copies more than 1024 tokens, counted at every nesting "
              "level (limit maxMacroExpansionWork)");
}
