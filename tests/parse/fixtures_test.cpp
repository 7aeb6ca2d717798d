// tests/fixtures/parse/*.fx each come with a *.expected file holding the exact diagnostics
// (GCC format, one a line) that loading the effect must produce; empty = loads cleanly.
#include <filesystem>
#include <fstream>
#include <sstream>

#include "parse_test_util.h"

namespace fxrt {
namespace {

TEST(Fixtures, DiagnosticsMatchExpectedFiles) {
    namespace fs = std::filesystem;
    fs::path dir = fs::path(FXRT_SOURCE_DIR) / "tests" / "fixtures" / "parse";
    ASSERT_TRUE(fs::is_directory(dir)) << dir;
    std::vector<fs::path> effects;
    for (const auto& entry : fs::directory_iterator(dir))
        if (entry.path().extension() == ".fx") effects.push_back(entry.path());
    std::sort(effects.begin(), effects.end());
    ASSERT_FALSE(effects.empty());
    for (const auto& effect : effects) {
        fs::path expectedPath = effect;
        expectedPath.replace_extension(".expected");
        std::ifstream in(expectedPath);
        ASSERT_TRUE(in) << "missing " << expectedPath;
        std::stringstream expected;
        expected << in.rdbuf();
        // Diagnostics name the file as given: load it relative to the fixture folder.
        std::error_code ec;
        fs::path cwd = fs::current_path();
        fs::current_path(dir, ec);
        ASSERT_FALSE(ec);
        LoadResult r = loadEffectFile(effect.filename().string());
        fs::current_path(cwd);
        std::string actual;
        for (const auto& d : r.diagnostics.items()) actual += formatGcc(d) + "\n";
        EXPECT_EQ(actual, expected.str()) << "fixture " << effect.filename();
        EXPECT_EQ(r.effect.has_value(), !r.diagnostics.hasErrors()) << effect.filename();
    }
}

}  // namespace
}  // namespace fxrt
