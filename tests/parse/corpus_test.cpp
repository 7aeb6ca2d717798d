// Every real-world effect under ../shared/corpus/fx must parse, or fail with a positioned
// diagnostic (never a crash, never an error without file:line).
#include <filesystem>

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
        LoadResult r = loadEffectFile(entry.path().string());
        if (r.effect) {
            ++parsed;
            EXPECT_FALSE(r.effect->hlsl.text.empty()) << entry.path();
            EXPECT_FALSE(r.effect->techniques.empty()) << entry.path() << " parsed without techniques";
        } else {
            ASSERT_TRUE(r.diagnostics.hasErrors()) << entry.path() << " failed without an error";
            for (const auto& d : r.diagnostics.items())
                EXPECT_TRUE(d.location.known() && !d.location.file.empty())
                    << entry.path() << ": unpositioned diagnostic: " << formatGcc(d);
            ADD_FAILURE() << "corpus effect did not parse:\n" << test::describe(r.diagnostics);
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
        test::Pipeline p = test::runPipeline(*text, entry.path().string(), {});
        if (p.diagnostics.hasErrors()) continue;  // reported by the test above
        EXPECT_EQ(test::checkTokenPlacement(p.source, p.hlsl), "") << entry.path();
    }
}

}  // namespace
}  // namespace fxrt
