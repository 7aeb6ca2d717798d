// Soak with the real pipeline (parse + compile, reload/effect_builder.h): a run of edits
// — valid, invalid HLSL, truncated, binary garbage, deleted, include removed — through the
// actual parser and compiler. The reloader must report every failure at the right line,
// keep serving the last good effect, and leave no descriptors behind.
// FXRT_REAL_SOAK_EDITS overrides the number of edits (default 150).
#include <gtest/gtest.h>

#include <filesystem>
#include <random>

#include "fxrt/compile/compiler.h"
#include "fxrt/parse/load_effect.h"
#include "fxrt/reload/effect_builder.h"
#include "save_patterns.h"

namespace fxrt {
namespace {

using namespace std::chrono_literals;
using test::TempDir;

size_t openDescriptors() {
    size_t n = 0;
    for ([[maybe_unused]] const auto& e : std::filesystem::directory_iterator("/proc/self/fd")) ++n;
    return n;
}

double colourOf(const ReloadSnapshot& s) {
    if (!s.effect) return -1;
    uint32_t i = s.effect->desc.findParameter("Colour");
    if (i == kNoIndex || !s.effect->desc.parameters[i].defaultValue) return -2;
    return s.effect->desc.parameters[i].defaultValue->numbers.at(0);
}

TEST(ReloadSoakReal, EditsThroughTheRealParserAndCompiler) {
    int edits = 150;
    if (const char* env = std::getenv("FXRT_REAL_SOAK_EDITS")) edits = std::max(1, std::atoi(env));
    // glslang's worker process and its socket are kept for the process's life (one per
    // concurrent compile): started here, before the count, so the count sees only the soak's.
    {
        LoadResult warm = parseFxEffect(test::soakEffectText(0, false, false), "warm.fx");
        ASSERT_TRUE(warm.effect);
        ASSERT_FALSE(compileEffect(*warm.effect).diagnostics.hasErrors());
    }
    const size_t fdsBefore = openDescriptors();
    {
        TempDir dir;
        const std::string fx = dir.file("soak.fx"), inc = dir.file("inc.fxh");
        ASSERT_TRUE(test::writeFile(inc, "float IncludedValue = 1;\n"));
        ASSERT_TRUE(test::writeFile(fx, test::soakEffectText(0, false, false)));
        ReloadOptions options;
        options.timing.settle = 1ms;
        options.timing.debounce = 8ms;
        Reloader reloader(fx, makeEffectBuilder(), options);
        reloader.start();
        ASSERT_TRUE(reloader.waitForAttempts(1, 30s));
        ASSERT_TRUE(reloader.snapshot().last.succeeded);

        std::mt19937 rng(99);
        double lastGood = 0;
        for (int i = 1; i <= edits; ++i) {
            const int kind = int(rng() % 6);
            const uint64_t before = reloader.attempts();
            bool expectOk = false;
            uint32_t expectLine = 0;
            switch (kind) {
                case 0:  // valid, with or without the include
                    ASSERT_TRUE(test::writeFile(inc, "float IncludedValue = 1;\n"));
                    ASSERT_TRUE(test::save(test::SavePattern::TempThenRename, fx, test::soakEffectText(i, false, rng() % 2), 1ms));
                    expectOk = true;
                    break;
                case 1:  // invalid HLSL
                    ASSERT_TRUE(test::save(test::SavePattern::InPlace, fx, test::soakEffectText(i, true, false), 1ms));
                    expectLine = 8;
                    break;
                case 2: {  // truncated inside the pixel shader's body (a half-written save)
                    std::string t = test::soakEffectText(i, false, false);
                    const size_t open = t.find("{\n    return"), close = t.find("}\n", open);
                    ASSERT_TRUE(test::writeFile(fx, t.substr(0, open + 1 + rng() % (close - open - 1))));
                    break;
                }
                case 3: {  // binary garbage
                    std::string bytes(64 + rng() % 256, '\0');
                    for (char& c : bytes) c = char(rng() & 0xff);
                    ASSERT_TRUE(test::writeFile(fx, bytes));
                    break;
                }
                case 4:  // deleted
                    if (!std::filesystem::exists(fx)) ASSERT_TRUE(test::writeFile(fx, "garbage that fails {"));
                    std::filesystem::remove(fx);
                    break;
                case 5:  // the include removed
                    std::filesystem::remove(inc);
                    ASSERT_TRUE(test::save(test::SavePattern::TempThenRename, fx, test::soakEffectText(i, false, true), 1ms));
                    expectLine = 1;
                    break;
            }
            // Wait for a rebuild, then for quiet (no further attempt within 40 ms).
            ASSERT_TRUE(reloader.waitForAttempts(before + 1, 30s)) << "edit " << i << " was never rebuilt";
            for (uint64_t seen = reloader.attempts();;) {
                std::this_thread::sleep_for(40ms);
                if (reloader.attempts() == seen) break;
                seen = reloader.attempts();
            }
            ReloadSnapshot s = reloader.snapshot();
            ASSERT_EQ(s.last.succeeded, expectOk) << "edit " << i << " kind " << kind;
            if (expectOk) {
                lastGood = i;
            } else {
                ASSERT_TRUE(s.last.diagnostics.hasErrors()) << "edit " << i << " kind " << kind << " failed silently";
                if (expectLine) {
                    bool found = false;
                    for (const Diagnostic& d : s.last.diagnostics.items())
                        found = found || (d.severity == Severity::Error && d.location.line == expectLine);
                    EXPECT_TRUE(found) << "edit " << i << " kind " << kind << ": no error at line " << expectLine << ": "
                                       << formatGcc(s.last.diagnostics.items()[0]);
                }
            }
            ASSERT_EQ(colourOf(s), lastGood) << "edit " << i << ": not serving the last good effect";
        }
        reloader.stop();
    }
    EXPECT_EQ(openDescriptors(), fdsBefore) << "descriptors leaked";
}

}  // namespace
}  // namespace fxrt
