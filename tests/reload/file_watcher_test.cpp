// FileWatcher against a real temporary folder: every editor save pattern is seen as
// exactly one settled batch, unrelated files are ignored, folders can vanish and return.
#include "fxrt/reload/file_watcher.h"

#include <gtest/gtest.h>

#include <filesystem>

#include "save_patterns.h"

namespace fxrt {
namespace {

using namespace std::chrono_literals;
using test::SavePattern;
using test::TempDir;

WatchTiming testTiming() {
    WatchTiming t;
    t.settle = 5ms;
    t.debounce = 40ms;
    return t;
}

// Batches seen within `window` (stops early once `window` passes with nothing new).
std::vector<ChangeBatch> collect(FileWatcher& watcher, std::chrono::milliseconds window) {
    std::vector<ChangeBatch> batches;
    while (auto batch = watcher.wait(window)) batches.push_back(*batch);
    return batches;
}

class SavePatternTest : public ::testing::TestWithParam<SavePattern> {};

TEST_P(SavePatternTest, OneSaveIsOneBatch) {
    TempDir dir;
    std::string file = dir.file("effect.fx");
    ASSERT_TRUE(test::writeFile(file, "old contents\n"));
    FileWatcher watcher(testTiming());
    ASSERT_TRUE(watcher.valid());
    EXPECT_TRUE(watcher.setFiles({file}).empty());

    ASSERT_TRUE(test::save(GetParam(), file, "new contents, longer than before\n"));
    std::vector<ChangeBatch> batches = collect(watcher, 250ms);
    ASSERT_EQ(batches.size(), 1u) << "save pattern " << test::toString(GetParam())
                                   << " must give exactly one batch after debounce";
    EXPECT_EQ(batches[0].files, std::vector<std::string>{FileWatcher::normalize(file)});
    EXPECT_FALSE(batches[0].overflowed);
    EXPECT_LE(batches[0].firstEvent, batches[0].lastEvent);
}

INSTANTIATE_TEST_SUITE_P(EditorSaves, SavePatternTest,
                         ::testing::Values(SavePattern::InPlace, SavePattern::TruncateThenWrite,
                                           SavePattern::TempThenRename, SavePattern::DeleteThenCreate),
                         [](const auto& info) { return std::string(test::toString(info.param)); });

TEST(FileWatcher, CompletedSaveSettlesFasterThanBareDelete) {
    TempDir dir;
    std::string file = dir.file("a.fx");
    ASSERT_TRUE(test::writeFile(file, "x"));
    WatchTiming timing;
    timing.settle = 2ms;
    timing.debounce = 150ms;
    FileWatcher watcher(timing);
    watcher.setFiles({file});

    ASSERT_TRUE(test::writeFile(file, "y"));
    auto saved = watcher.wait(1000ms);
    ASSERT_TRUE(saved);
    double savedMs = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - saved->firstEvent).count();
    EXPECT_LT(savedMs, 100.0) << "a closed write must settle after `settle`, not `debounce`";

    std::filesystem::remove(file);
    auto deleted = watcher.wait(1000ms);
    ASSERT_TRUE(deleted);
    double deletedMs = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - deleted->firstEvent).count();
    EXPECT_GE(deletedMs, 140.0) << "a delete may be the first half of a save: it must wait for `debounce`";
}

TEST(FileWatcher, IgnoresOtherFilesInTheSameFolder) {
    TempDir dir;
    std::string file = dir.file("effect.fx");
    ASSERT_TRUE(test::writeFile(file, "x"));
    FileWatcher watcher(testTiming());
    watcher.setFiles({file});
    ASSERT_TRUE(test::writeFile(dir.file("unrelated.txt"), "noise"));
    ASSERT_TRUE(test::save(SavePattern::TempThenRename, dir.file("other.fx"), "noise"));
    EXPECT_TRUE(collect(watcher, 150ms).empty());
}

TEST(FileWatcher, OneBatchForSeveralFilesSavedTogether) {
    TempDir dir;
    std::filesystem::create_directories(dir.file("inc"));
    std::string a = dir.file("effect.fx"), b = dir.file("inc/common.fxh");
    ASSERT_TRUE(test::writeFile(a, "a"));
    ASSERT_TRUE(test::writeFile(b, "b"));
    FileWatcher watcher(testTiming());
    watcher.setFiles({a, b});
    EXPECT_EQ(watcher.directories().size(), 2u);
    ASSERT_TRUE(test::writeFile(b, "b2"));
    ASSERT_TRUE(test::writeFile(a, "a2"));
    std::vector<ChangeBatch> batches = collect(watcher, 200ms);
    std::vector<std::string> seen;
    for (const auto& batch : batches) seen.insert(seen.end(), batch.files.begin(), batch.files.end());
    std::sort(seen.begin(), seen.end());
    EXPECT_EQ(seen, (std::vector<std::string>{FileWatcher::normalize(a), FileWatcher::normalize(b)}));
}

TEST(FileWatcher, SetFilesAddsAndDropsDirectories) {
    TempDir dir;
    std::filesystem::create_directories(dir.file("inc"));
    std::string a = dir.file("effect.fx"), b = dir.file("inc/common.fxh");
    ASSERT_TRUE(test::writeFile(a, "a"));
    ASSERT_TRUE(test::writeFile(b, "b"));
    FileWatcher watcher(testTiming());
    watcher.setFiles({a, b});
    ASSERT_EQ(watcher.files().size(), 2u);

    watcher.setFiles({a});
    EXPECT_EQ(watcher.files(), std::vector<std::string>{FileWatcher::normalize(a)});
    EXPECT_EQ(watcher.directories(), std::vector<std::string>{FileWatcher::normalize(dir.path())});
    ASSERT_TRUE(test::writeFile(b, "edited after it was unwatched"));
    EXPECT_TRUE(collect(watcher, 150ms).empty()) << "an unwatched include must not trigger";

    watcher.setFiles({a, b});
    ASSERT_TRUE(test::writeFile(b, "edited after it was watched again"));
    std::vector<ChangeBatch> batches = collect(watcher, 150ms);
    ASSERT_EQ(batches.size(), 1u);
    EXPECT_EQ(batches[0].files, std::vector<std::string>{FileWatcher::normalize(b)});
}

TEST(FileWatcher, MissingFolderIsWatchedWhenItAppears) {
    TempDir dir;
    std::string missing = dir.file("later/inc.fxh");
    FileWatcher watcher(testTiming());
    EXPECT_TRUE(watcher.setFiles({missing}).empty()) << "a folder that does not exist yet is not an error";
    EXPECT_EQ(watcher.pendingDirectoryCount(), 1u);
    std::filesystem::create_directories(dir.file("later"));
    ASSERT_TRUE(test::writeFile(missing, "now it exists"));
    auto batch = watcher.wait(2000ms);
    ASSERT_TRUE(batch) << "creating the folder and file must be noticed";
    EXPECT_EQ(batch->files, std::vector<std::string>{FileWatcher::normalize(missing)});
    EXPECT_EQ(watcher.pendingDirectoryCount(), 0u);
}

TEST(FileWatcher, FolderRemovedAndRecreated) {
    TempDir dir;
    std::filesystem::create_directories(dir.file("inc"));
    std::string file = dir.file("inc/a.fxh");
    ASSERT_TRUE(test::writeFile(file, "1"));
    FileWatcher watcher(testTiming());
    watcher.setFiles({file});
    std::filesystem::remove_all(dir.file("inc"));
    auto gone = watcher.wait(2000ms);
    ASSERT_TRUE(gone) << "deleting the folder deletes the file: that is a change";
    EXPECT_EQ(gone->files, std::vector<std::string>{FileWatcher::normalize(file)});
    EXPECT_EQ(watcher.pendingDirectoryCount(), 1u);

    std::filesystem::create_directories(dir.file("inc"));
    ASSERT_TRUE(test::writeFile(file, "2"));
    auto back = watcher.wait(2000ms);
    ASSERT_TRUE(back);
    EXPECT_EQ(back->files, std::vector<std::string>{FileWatcher::normalize(file)});
    ASSERT_TRUE(test::writeFile(file, "3"));
    EXPECT_TRUE(watcher.wait(2000ms)) << "the re-created folder must be watched again";
}

TEST(FileWatcher, FolderRenamedAwayIsNoLongerFollowed) {
    TempDir dir;
    std::filesystem::create_directories(dir.file("inc"));
    std::string file = dir.file("inc/a.fxh");
    ASSERT_TRUE(test::writeFile(file, "1"));
    FileWatcher watcher(testTiming());
    watcher.setFiles({file});
    std::filesystem::rename(dir.file("inc"), dir.file("moved"));
    ASSERT_TRUE(watcher.wait(2000ms));
    ASSERT_TRUE(test::writeFile(dir.file("moved/a.fxh"), "edit in the moved folder"));
    EXPECT_TRUE(collect(watcher, 150ms).empty()) << "the watch must not follow the folder's inode";
}

TEST(FileWatcher, WakeReturnsEarly) {
    TempDir dir;
    FileWatcher watcher(testTiming());
    watcher.setFiles({dir.file("a.fx")});
    auto start = std::chrono::steady_clock::now();
    std::thread waker([&] {
        std::this_thread::sleep_for(20ms);
        watcher.wake();
    });
    EXPECT_FALSE(watcher.wait(5000ms));
    waker.join();
    EXPECT_LT(std::chrono::steady_clock::now() - start, 2000ms);
}

TEST(FileWatcher, TimeoutWithoutEvents) {
    TempDir dir;
    FileWatcher watcher(testTiming());
    watcher.setFiles({dir.file("a.fx")});
    auto start = std::chrono::steady_clock::now();
    EXPECT_FALSE(watcher.wait(30ms));
    EXPECT_GE(std::chrono::steady_clock::now() - start, 30ms);
}

}  // namespace
}  // namespace fxrt
