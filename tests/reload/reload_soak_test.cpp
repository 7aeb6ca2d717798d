// Soak: a long run of edits (valid, invalid, truncated, binary garbage, deleted, renamed,
// an include removed, saved in every editor pattern) against a running Reloader. After
// every edit the reloader must have built the files as they are on disk, report a
// failure for every broken state, and serve the last good effect. At the end the heap
// and the process's file descriptors must be back to their baseline.
//
// FXRT_SOAK_EDITS overrides the number of edits (default 1000).
#include <malloc.h>

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <random>

#include "fake_builder.h"
#include "fxrt/reload/reloader.h"
#include "save_patterns.h"

namespace fxrt {
namespace {

using namespace std::chrono_literals;
using test::FakeBuilder;
using test::SavePattern;
using test::TempDir;

size_t openDescriptors() {
    size_t n = 0;
    for ([[maybe_unused]] const auto& e : std::filesystem::directory_iterator("/proc/self/fd")) ++n;
    return n;
}

size_t heapInUse() { return mallinfo2().uordblks; }

enum class Edit { Valid, ValidWithInclude, Invalid, Truncated, Garbage, Deleted, Renamed, IncludeRemoved, Count };

const char* toString(Edit e) {
    switch (e) {
        case Edit::Valid: return "valid";
        case Edit::ValidWithInclude: return "valid+include";
        case Edit::Invalid: return "invalid";
        case Edit::Truncated: return "truncated";
        case Edit::Garbage: return "garbage";
        case Edit::Deleted: return "deleted";
        case Edit::Renamed: return "renamed";
        case Edit::IncludeRemoved: return "include removed";
        case Edit::Count: break;
    }
    return "?";
}

struct SoakResult {
    int edits = 0;
    int failuresExpected = 0;
};

void runSoak(int edits, SoakResult& result) {
    TempDir dir;
    std::string fx = dir.file("soak.fx"), inc = dir.file("soak_inc.fxh");
    ASSERT_TRUE(test::writeFile(fx, "colour start\nend\n"));
    FakeBuilder builder;

    // Every attempt, as published: a failure must never move the generation or change
    // the served effect.
    std::mutex m;
    std::vector<std::string> problems;
    uint64_t lastGeneration = 0;
    ReloadOptions options;
    options.timing.settle = 1ms;
    options.timing.debounce = 8ms;
    options.onAttempt = [&](const ReloadAttempt& a) {
        std::lock_guard lock(m);
        if (!a.succeeded && a.generation != lastGeneration)
            problems.push_back("attempt " + std::to_string(a.number) + " failed but moved the generation");
        if (!a.succeeded && !a.diagnostics.hasErrors())
            problems.push_back("attempt " + std::to_string(a.number) + " failed without an error");
        if (a.succeeded && a.generation != lastGeneration + 1)
            problems.push_back("attempt " + std::to_string(a.number) + " succeeded without a new generation");
        lastGeneration = a.generation;
    };
    Reloader reloader(fx, builder.function(), options);
    reloader.start();
    ASSERT_TRUE(reloader.waitForAttempts(1, 3000ms));

    std::mt19937 rng(1234);
    std::string lastGoodTag = "start";
    const SavePattern patterns[] = {SavePattern::InPlace, SavePattern::TruncateThenWrite,
                                    SavePattern::TempThenRename, SavePattern::DeleteThenCreate};
    for (int i = 0; i < edits; ++i) {
        Edit edit = static_cast<Edit>(rng() % static_cast<unsigned>(Edit::Count));
        SavePattern pattern = patterns[rng() % 4];
        std::string tag = "c" + std::to_string(i);
        std::string valid = "colour " + tag + "\nend\n";
        bool expectSuccess = false;
        uint32_t expectLine = 0;  // 0: any
        uint64_t before = reloader.attempts();
        switch (edit) {
            case Edit::Valid:
                ASSERT_TRUE(test::save(pattern, fx, valid, 1ms));
                expectSuccess = true;
                break;
            case Edit::ValidWithInclude:
                ASSERT_TRUE(test::writeFile(inc, "ok " + tag + "\n"));
                ASSERT_TRUE(test::save(pattern, fx, "colour " + tag + "\n#include \"soak_inc.fxh\"\nend\n", 1ms));
                expectSuccess = true;
                break;
            case Edit::Invalid: {
                uint32_t blank = rng() % 5;
                std::string text = "colour " + tag + "\n" + std::string(blank, '\n') + "error\nend\n";
                ASSERT_TRUE(test::save(pattern, fx, text, 1ms));
                expectLine = 2 + blank;
                break;
            }
            case Edit::Truncated:
                ASSERT_TRUE(test::save(pattern, fx, valid.substr(0, 1 + rng() % (valid.size() - 5)), 1ms));
                break;
            case Edit::Garbage: {
                std::string bytes(16 + rng() % 200, '\0');
                for (char& c : bytes) c = static_cast<char>(rng() & 0xff);
                bytes[rng() % bytes.size()] = '\x01';  // at least one invalid byte
                ASSERT_TRUE(test::save(pattern, fx, bytes, 1ms));
                break;
            }
            case Edit::Deleted:
                // Always a change on disk: bring the file back first when it is gone.
                // (as a broken file, so no valid state flickers past the test's model).
                if (!std::filesystem::exists(fx)) ASSERT_TRUE(test::writeFile(fx, "error\n"));
                std::filesystem::remove(fx);
                break;
            case Edit::Renamed:
                if (!std::filesystem::exists(fx)) ASSERT_TRUE(test::writeFile(fx, "error\n"));
                std::filesystem::rename(fx, fx + ".moved");
                break;
            case Edit::IncludeRemoved:
                // Include first, so the new main file is never built with it present.
                std::filesystem::remove(inc);
                ASSERT_TRUE(test::save(pattern, fx, "colour " + tag + "\n#include \"soak_inc.fxh\"\nend\n", 1ms));
                expectLine = 2;
                break;
            case Edit::Count: break;
        }
        if (!expectSuccess) ++result.failuresExpected;

        // Wait until the reloader has built exactly what is on disk now.
        const std::string want = FakeBuilder::signatureNow(fx);
        bool caughtUp = test::eventually([&] {
            if (reloader.attempts() <= before) return false;
            auto attempts = builder.attempts();
            return !attempts.empty() && attempts.back().signature == want &&
                   reloader.attempts() == attempts.size();
        });
        ASSERT_TRUE(caughtUp) << "edit " << i << " (" << toString(edit) << ", " << test::toString(pattern)
                              << ") was never rebuilt";
        ReloadSnapshot s = reloader.snapshot();
        ASSERT_EQ(s.last.succeeded, expectSuccess) << "edit " << i << " (" << toString(edit) << ")";
        if (expectSuccess) {
            lastGoodTag = tag;
            EXPECT_TRUE(s.last.diagnostics.empty());
        } else {
            ASSERT_TRUE(s.last.diagnostics.hasErrors()) << "edit " << i << " failed silently";
            if (expectLine) EXPECT_EQ(s.last.diagnostics.items()[0].location.line, expectLine) << "edit " << i;
        }
        ASSERT_TRUE(s.effect) << "edit " << i;
        ASSERT_EQ(s.effect->desc.hlsl.text, lastGoodTag)
            << "edit " << i << " (" << toString(edit) << "): not serving the last good effect";
        ++result.edits;
    }
    reloader.stop();
    std::lock_guard lock(m);
    for (const std::string& p : problems) ADD_FAILURE() << p;
}

TEST(ReloadSoak, ThousandEditsNeverLoseTheLastGoodEffect) {
    int edits = 1000;
    if (const char* env = std::getenv("FXRT_SOAK_EDITS")) edits = std::max(1, std::atoi(env));

    // Warm up once so lazily allocated runtime state (locale, thread bookkeeping) is in
    // the baseline, then measure.
    {
        SoakResult warm;
        runSoak(5, warm);
    }
    malloc_trim(0);
    const size_t heapBefore = heapInUse();
    const size_t fdsBefore = openDescriptors();

    SoakResult result;
    runSoak(edits, result);
    ASSERT_EQ(result.edits, edits);
    EXPECT_GT(result.failuresExpected, edits / 3) << "the soak must exercise failures";

    malloc_trim(0);
    EXPECT_EQ(openDescriptors(), fdsBefore) << "inotify/eventfd descriptors leaked";
    const size_t heapAfter = heapInUse();
    EXPECT_LT(heapAfter, heapBefore + 256 * 1024)
        << "heap grew from " << heapBefore << " to " << heapAfter << " bytes over " << edits << " edits";
}

}  // namespace
}  // namespace fxrt
