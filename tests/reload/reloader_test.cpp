// Reloader with an injected build function (tests/reload/fake_builder.h): one rebuild per
// save, last good effect kept on failure, the watch set follows includes.
#include "fxrt/reload/reloader.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <stdexcept>
#include <thread>

#include "fake_builder.h"
#include "save_patterns.h"

namespace fxrt {
namespace {

using namespace std::chrono_literals;
using test::FakeBuilder;
using test::SavePattern;
using test::TempDir;

ReloadOptions testOptions() {
    ReloadOptions options;
    options.timing.settle = 5ms;
    options.timing.debounce = 40ms;
    return options;
}

std::string tagOf(const ReloadSnapshot& s) { return s.effect ? s.effect->desc.hlsl.text : "<none>"; }

bool watches(const ReloadSnapshot& s, const std::string& file) {
    return std::count(s.watchedFiles.begin(), s.watchedFiles.end(), FileWatcher::normalize(file)) == 1;
}

TEST(Reloader, InitialBuildPublishes) {
    TempDir dir;
    std::string fx = dir.file("a.fx");
    ASSERT_TRUE(test::writeFile(fx, "colour red\nend\n"));
    FakeBuilder builder;
    Reloader reloader(fx, builder.function(), testOptions());
    reloader.start();
    ASSERT_TRUE(reloader.waitForAttempts(1, 3000ms));
    ReloadSnapshot s = reloader.snapshot();
    EXPECT_EQ(s.generation, 1u);
    EXPECT_EQ(tagOf(s), "red");
    EXPECT_TRUE(s.last.succeeded);
    EXPECT_TRUE(s.last.forced);
    EXPECT_TRUE(watches(s, fx));
    EXPECT_TRUE(reloader.watcherDiagnostics().empty());
}

class ReloadPerSave : public ::testing::TestWithParam<SavePattern> {};

TEST_P(ReloadPerSave, ExactlyOneReloadAfterDebounce) {
    TempDir dir;
    std::string fx = dir.file("a.fx");
    ASSERT_TRUE(test::writeFile(fx, "colour red\nend\n"));
    FakeBuilder builder;
    Reloader reloader(fx, builder.function(), testOptions());
    reloader.start();
    ASSERT_TRUE(reloader.waitForAttempts(1, 3000ms));

    ASSERT_TRUE(test::save(GetParam(), fx, "colour green\nend\n"));
    ASSERT_TRUE(reloader.waitForAttempts(2, 3000ms)) << "no reload after " << test::toString(GetParam());
    std::this_thread::sleep_for(250ms);  // several debounce periods: nothing else may come
    EXPECT_EQ(reloader.attempts(), 2u) << test::toString(GetParam()) << " must reload exactly once";
    ReloadSnapshot s = reloader.snapshot();
    EXPECT_EQ(tagOf(s), "green");
    EXPECT_EQ(s.generation, 2u);
    EXPECT_FALSE(s.last.forced);
    EXPECT_EQ(s.last.changedFiles, std::vector<std::string>{FileWatcher::normalize(fx)});
    EXPECT_GE(s.last.detectMilliseconds(), 0.0);
}

INSTANTIATE_TEST_SUITE_P(EditorSaves, ReloadPerSave,
                         ::testing::Values(SavePattern::InPlace, SavePattern::TruncateThenWrite,
                                           SavePattern::TempThenRename, SavePattern::DeleteThenCreate),
                         [](const auto& info) { return std::string(test::toString(info.param)); });

TEST(Reloader, FailureKeepsLastGoodAndFixRecovers) {
    TempDir dir;
    std::string fx = dir.file("a.fx");
    ASSERT_TRUE(test::writeFile(fx, "colour red\nend\n"));
    FakeBuilder builder;
    Reloader reloader(fx, builder.function(), testOptions());
    reloader.start();
    ASSERT_TRUE(reloader.waitForAttempts(1, 3000ms));
    const CompiledEffect* good = reloader.snapshot().effect.get();

    ASSERT_TRUE(test::writeFile(fx, "colour blue\n\nerror\nend\n"));
    ASSERT_TRUE(reloader.waitForAttempts(2, 3000ms));
    ReloadSnapshot broken = reloader.snapshot();
    EXPECT_FALSE(broken.last.succeeded);
    EXPECT_EQ(broken.effect.get(), good) << "a failed build must not replace the last good effect";
    EXPECT_EQ(broken.generation, 1u);
    EXPECT_EQ(broken.failures, 1u);
    ASSERT_TRUE(broken.last.diagnostics.hasErrors());
    const Diagnostic& d = broken.last.diagnostics.items().front();
    EXPECT_EQ(d.location.line, 3u);
    EXPECT_EQ(d.location.column, 1u);
    EXPECT_EQ(d.location.file, fx);

    ASSERT_TRUE(test::writeFile(fx, "colour blue\nend\n"));
    ASSERT_TRUE(reloader.waitForAttempts(3, 3000ms));
    ReloadSnapshot fixed = reloader.snapshot();
    EXPECT_TRUE(fixed.last.succeeded);
    EXPECT_TRUE(fixed.last.diagnostics.empty()) << "fixing the file clears the diagnostics";
    EXPECT_EQ(tagOf(fixed), "blue");
    EXPECT_EQ(fixed.generation, 2u);
}

TEST(Reloader, IncludeAddedAndRemovedChangesWatchSet) {
    TempDir dir;
    std::filesystem::create_directories(dir.file("inc"));
    std::string fx = dir.file("a.fx"), inc = dir.file("inc/common.fxh");
    ASSERT_TRUE(test::writeFile(fx, "colour red\nend\n"));
    ASSERT_TRUE(test::writeFile(inc, "ok\n"));
    FakeBuilder builder;
    Reloader reloader(fx, builder.function(), testOptions());
    reloader.start();
    ASSERT_TRUE(reloader.waitForAttempts(1, 3000ms));
    EXPECT_FALSE(watches(reloader.snapshot(), inc));

    ASSERT_TRUE(test::writeFile(fx, "colour red\n#include \"inc/common.fxh\"\nend\n"));
    ASSERT_TRUE(reloader.waitForAttempts(2, 3000ms));
    EXPECT_TRUE(watches(reloader.snapshot(), inc)) << "an include added by the edit must be watched";

    ASSERT_TRUE(test::writeFile(inc, "not good\n"));
    ASSERT_TRUE(reloader.waitForAttempts(3, 3000ms)) << "editing the include must reload the effect";
    ReloadSnapshot s = reloader.snapshot();
    EXPECT_FALSE(s.last.succeeded);
    ASSERT_TRUE(s.last.diagnostics.hasErrors());
    EXPECT_EQ(s.last.diagnostics.items()[0].location.file, inc);

    ASSERT_TRUE(test::writeFile(fx, "colour red\nend\n"));
    ASSERT_TRUE(reloader.waitForAttempts(4, 3000ms));
    EXPECT_TRUE(reloader.snapshot().last.succeeded);
    EXPECT_FALSE(watches(reloader.snapshot(), inc)) << "an include removed by the edit must be unwatched";
    ASSERT_TRUE(test::writeFile(inc, "ok again\n"));
    std::this_thread::sleep_for(200ms);
    EXPECT_EQ(reloader.attempts(), 4u) << "an unwatched include must not trigger a reload";
}

TEST(Reloader, MissingIncludeIsWatchedUntilItIsCreated) {
    TempDir dir;
    std::string fx = dir.file("a.fx"), inc = dir.file("sub/later.fxh");
    ASSERT_TRUE(test::writeFile(fx, "colour red\n#include \"sub/later.fxh\"\nend\n"));
    FakeBuilder builder;
    Reloader reloader(fx, builder.function(), testOptions());
    reloader.start();
    ASSERT_TRUE(reloader.waitForAttempts(1, 3000ms));
    ReloadSnapshot s = reloader.snapshot();
    EXPECT_FALSE(s.last.succeeded);
    EXPECT_EQ(s.effect, nullptr);
    ASSERT_TRUE(s.last.diagnostics.hasErrors());
    EXPECT_EQ(s.last.diagnostics.items()[0].location.line, 2u);
    EXPECT_TRUE(watches(s, inc)) << "a missing include must be watched so creating it reloads";

    std::filesystem::create_directories(dir.file("sub"));
    ASSERT_TRUE(test::writeFile(inc, "ok\n"));
    ASSERT_TRUE(test::eventually([&] { return reloader.snapshot().generation == 1; }));
    EXPECT_EQ(tagOf(reloader.snapshot()), "red");
}

TEST(Reloader, EditRacingTheBuildIsNotLost) {
    // The build reads a newly included file, then the file changes before the reloader
    // could watch it: the reloader must notice and build again.
    TempDir dir;
    std::string fx = dir.file("a.fx"), inc = dir.file("new.fxh");
    ASSERT_TRUE(test::writeFile(fx, "colour red\n#include \"new.fxh\"\nend\n"));
    ASSERT_TRUE(test::writeFile(inc, "not yet\n"));
    FakeBuilder builder;
    bool first = true;
    BuildFunction racing = [&](const std::string& path) {
        BuildOutput out = builder.build(path);
        if (first) {
            first = false;
            test::writeFile(inc, "ok now\n");
        }
        return out;
    };
    Reloader reloader(fx, racing, testOptions());
    reloader.start();
    ASSERT_TRUE(reloader.waitForAttempts(2, 3000ms)) << "the raced edit was lost";
    ReloadSnapshot s = reloader.snapshot();
    EXPECT_TRUE(s.last.succeeded);
    EXPECT_EQ(s.last.number, 2u);
    EXPECT_TRUE(s.last.forced);
}

TEST(Reloader, ThrowingBuildIsAReportedFailure) {
    TempDir dir;
    std::string fx = dir.file("a.fx");
    ASSERT_TRUE(test::writeFile(fx, "x"));
    Reloader reloader(fx, [](const std::string&) -> BuildOutput { throw std::runtime_error("boom"); }, testOptions());
    reloader.start();
    ASSERT_TRUE(reloader.waitForAttempts(1, 3000ms));
    ReloadSnapshot s = reloader.snapshot();
    EXPECT_FALSE(s.last.succeeded);
    ASSERT_TRUE(s.last.diagnostics.hasErrors());
    EXPECT_NE(s.last.diagnostics.items()[0].message.find("boom"), std::string::npos);
}

// What a build attaches (BuildOutput::prepared) is published with its effect only, a failed
// build's is dropped, and onWorkerExit runs on the worker thread (where a build's GL context
// is current) when it stops.
TEST(Reloader, PreparedTravelsWithItsEffectAndWorkerExitRunsOnTheWorker) {
    TempDir dir;
    std::string fx = dir.file("a.fx");
    ASSERT_TRUE(test::writeFile(fx, "colour red\nend\n"));
    FakeBuilder builder;
    std::thread::id buildThread, exitThread;
    int exits = 0;
    BuildFunction inner = builder.function();
    ReloadOptions options = testOptions();
    options.onWorkerExit = [&] {
        exitThread = std::this_thread::get_id();
        ++exits;
    };
    Reloader reloader(
        fx,
        [&](const std::string& path) {
            buildThread = std::this_thread::get_id();
            BuildOutput out = inner(path);
            out.prepared = std::make_shared<std::string>(out.effect ? "ready" : "from a failed build");
            out.warmupMilliseconds = 1.5;
            out.programsWarmed = 2;
            return out;
        },
        options);
    reloader.start();
    ASSERT_TRUE(reloader.waitForAttempts(1, 3000ms));
    ReloadSnapshot s = reloader.snapshot();
    ASSERT_TRUE(s.prepared);
    EXPECT_EQ(*static_cast<const std::string*>(s.prepared.get()), "ready");
    EXPECT_EQ(s.last.warmupMilliseconds, 1.5);
    EXPECT_EQ(s.last.programsWarmed, 2u);
    std::weak_ptr<void> first = s.prepared;
    s = {};

    ASSERT_TRUE(test::writeFile(fx, "broken\n"));
    ASSERT_TRUE(reloader.waitForAttempts(2, 3000ms));
    s = reloader.snapshot();
    EXPECT_FALSE(s.last.succeeded);
    ASSERT_TRUE(s.prepared) << "the last good build's is kept";
    EXPECT_EQ(*static_cast<const std::string*>(s.prepared.get()), "ready");
    s = {};

    ASSERT_TRUE(test::writeFile(fx, "colour blue\nend\n"));
    ASSERT_TRUE(reloader.waitForAttempts(3, 3000ms));
    EXPECT_TRUE(first.expired()) << "a superseded build's is released";
    EXPECT_EQ(exits, 0);
    reloader.stop();
    EXPECT_EQ(exits, 1);
    EXPECT_EQ(exitThread, buildThread);
    EXPECT_NE(exitThread, std::this_thread::get_id());
}

TEST(Reloader, SilentFailureGetsADiagnostic) {
    TempDir dir;
    std::string fx = dir.file("a.fx");
    ASSERT_TRUE(test::writeFile(fx, "x"));
    Reloader reloader(fx, [](const std::string&) { return BuildOutput{}; }, testOptions());
    reloader.start();
    ASSERT_TRUE(reloader.waitForAttempts(1, 3000ms));
    EXPECT_TRUE(reloader.snapshot().last.diagnostics.hasErrors());
}

TEST(Reloader, RequestReloadRebuildsWithoutAChange) {
    TempDir dir;
    std::string fx = dir.file("a.fx");
    ASSERT_TRUE(test::writeFile(fx, "colour red\nend\n"));
    FakeBuilder builder;
    std::vector<uint64_t> reported;
    std::mutex m;
    ReloadOptions options = testOptions();
    options.onAttempt = [&](const ReloadAttempt& a) {
        std::lock_guard lock(m);
        reported.push_back(a.number);
    };
    Reloader reloader(fx, builder.function(), options);
    reloader.start();
    ASSERT_TRUE(reloader.waitForAttempts(1, 3000ms));
    reloader.requestReload();
    ASSERT_TRUE(reloader.waitForAttempts(2, 3000ms));
    EXPECT_TRUE(reloader.snapshot().last.forced);
    reloader.stop();
    std::lock_guard lock(m);
    EXPECT_EQ(reported, (std::vector<uint64_t>{1, 2})) << "onAttempt must see every attempt in order";
}

TEST(Reloader, StopIsPromptAndSnapshotSurvives) {
    TempDir dir;
    std::string fx = dir.file("a.fx");
    ASSERT_TRUE(test::writeFile(fx, "colour red\nend\n"));
    FakeBuilder builder;
    Reloader reloader(fx, builder.function(), testOptions());
    reloader.start();
    ASSERT_TRUE(reloader.waitForAttempts(1, 3000ms));
    auto start = std::chrono::steady_clock::now();
    reloader.stop();
    EXPECT_LT(std::chrono::steady_clock::now() - start, 1000ms);
    EXPECT_EQ(tagOf(reloader.snapshot()), "red");
    ASSERT_TRUE(test::writeFile(fx, "colour blue\nend\n"));
    std::this_thread::sleep_for(100ms);
    EXPECT_EQ(reloader.attempts(), 1u) << "a stopped reloader must not build";
}

}  // namespace
}  // namespace fxrt
