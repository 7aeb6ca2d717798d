// Every real-world effect under ../shared/corpus/fx must parse, or fail with a positioned
// diagnostic (never a crash, never an error without file:line).
#include <filesystem>

#include "../corpus_host_defines.h"
#include "hlsl_text_util.h"
#include "parse_test_util.h"

namespace fxrt {
namespace {

TEST(Corpus, EveryEffectParsesOrFailsWithAPosition) {
    namespace fs = std::filesystem;
    fs::path root = fs::path(FXRT_SOURCE_DIR) / ".." / "shared" / "corpus" / "fx";
    if (!fs::is_directory(root)) GTEST_SKIP() << "no corpus at " << root;
    int total = 0, parsed = 0;
    for (const auto& entry : fs::recursive_directory_iterator(root)) {
        if (!entry.is_regular_file() || entry.path().extension() != ".fx") continue;
        ++total;
        LoadOptions options;
        options.root = root.string();  // the corpus keeps each project's layout (`#include "../x.fxh"`)
        if (auto d = corpusHostDefines().find(fs::relative(entry.path(), root).generic_string());
            d != corpusHostDefines().end())
            options.defines = d->second;
        LoadResult r = loadEffectFile(entry.path().string(), options);
        if (r.effect) {
            ++parsed;
            EXPECT_FALSE(r.effect->hlsl.text.empty()) << entry.path();
            EXPECT_FALSE(r.effect->techniques.empty()) << entry.path() << " parsed without techniques";
        } else {
            ASSERT_TRUE(r.diagnostics.hasErrors()) << entry.path() << " failed without an error";
            for (const auto& d : r.diagnostics.items())
                EXPECT_TRUE(d.location.known() && !d.location.file.empty())
                    << entry.path() << ": unpositioned diagnostic: " << formatGcc(d);
            if (!corpusExpectedFailures().count(fs::relative(entry.path(), root).generic_string()))
                ADD_FAILURE() << "corpus effect did not parse:\n" << formatGcc(r.diagnostics);
        }
    }
    std::printf("[ corpus   ] %d of %d effects parsed\n", parsed, total);
    EXPECT_GT(total, 0);
}

}  // namespace
}  // namespace fxrt

namespace fxrt {
namespace {

TEST(Corpus, KeptTokensStayAtTheirPositionsInTheHlsl) {
    namespace fs = std::filesystem;
    fs::path root = fs::path(FXRT_SOURCE_DIR) / ".." / "shared" / "corpus" / "fx";
    if (!fs::is_directory(root)) GTEST_SKIP() << "no corpus at " << root;
    DiskFileSystem disk;
    for (const auto& entry : fs::recursive_directory_iterator(root)) {
        if (!entry.is_regular_file() || entry.path().extension() != ".fx") continue;
        auto text = disk.readFile(entry.path().string());
        ASSERT_TRUE(text);
        LoadOptions options;
        options.root = root.string();
        test::Pipeline p = test::runPipeline(*text, entry.path().string(), options);
        if (p.diagnostics.hasErrors()) continue;  // reported by the test above
        EXPECT_EQ(test::checkTokenPlacement(p.source, p.hlsl), "") << entry.path();
    }
}

}  // namespace
}  // namespace fxrt

#include <random>

namespace fxrt {
namespace {

// Broken input must never crash or throw, and every error must say where it is.
TEST(Corpus, TruncatedAndMutatedEffectsFailWithPositions) {
    namespace fs = std::filesystem;
    fs::path root = fs::path(FXRT_SOURCE_DIR) / ".." / "shared" / "corpus" / "fx";
    if (!fs::is_directory(root)) GTEST_SKIP() << "no corpus at " << root;
    DiskFileSystem disk;
    std::mt19937 random(1234);
    const std::string breakers = "{}()[]<>;=\"'#/\\*\n,.:";
    int variants = 0;
    for (const auto& entry : fs::recursive_directory_iterator(root)) {
        if (!entry.is_regular_file() || entry.path().extension() != ".fx") continue;
        auto text = disk.readFile(entry.path().string());
        ASSERT_TRUE(text);
        for (int i = 0; i < 24; ++i) {
            std::string broken = *text;
            if (i < 12) {
                broken.resize(broken.size() * size_t(i + 1) / 13);
            } else {
                for (int k = 0; k < 3; ++k)
                    broken[random() % broken.size()] = breakers[random() % breakers.size()];
            }
            ++variants;
            LoadResult r = parseFxEffect(broken, entry.path().string());
            EXPECT_EQ(r.effect.has_value(), !r.diagnostics.hasErrors());
            for (const auto& d : r.diagnostics.items())
                if (d.severity == Severity::Error)
                    EXPECT_TRUE(d.location.known()) << entry.path() << " variant " << i << ": " << formatGcc(d);
        }
    }
    EXPECT_GT(variants, 0);
}

}  // namespace
}  // namespace fxrt
