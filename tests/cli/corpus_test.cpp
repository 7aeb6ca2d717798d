// `fxrt check` over every .fx of the shared corpus of real-world effect files: it must never
// crash, must explain every failure with a positioned diagnostic, and must pass >= 97%
// (measured 98.9%: 90 of 91; the rate only ever goes up). A file that loads but has no
// runnable technique is a failure too (nothing of it can draw), unless
// corpusNoRunnableTechniques() in tests/corpus_host_defines.h says why GL cannot run it. The corpus root is the sandbox
// root (`--root`), as a user checking files of the project they are in has it.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <regex>
#include <string>
#include <vector>

#include "../corpus_host_defines.h"
#include "run_process.h"

namespace fs = std::filesystem;

TEST(CliCorpus, CheckPassesMostRealEffectsAndExplainsTheRest) {
    const fs::path corpus = corpusDir();
    if (!fs::is_directory(corpus)) GTEST_SKIP() << "corpus not present at " << corpus;
    std::vector<fs::path> files;
    for (const auto& e : fs::recursive_directory_iterator(corpus))
        if (e.is_regular_file() && e.path().extension() == ".fx") files.push_back(e.path());
    std::sort(files.begin(), files.end());
    ASSERT_FALSE(files.empty());

    const std::regex positioned(R"((^|\n)[^\n:]+:[0-9]+:[0-9]+: error: )");
    size_t passed = 0, excusedNoneRunnable = 0;
    std::vector<std::string> noneRunnableFiles;
    for (const auto& f : files) {
        const std::string name = fs::relative(f, corpus).generic_string();
        std::vector<std::string> args = {"check", f.string(), "--root", corpus.string()};
        if (auto d = corpusHostDefines().find(name); d != corpusHostDefines().end())
            for (const auto& define : d->second) args.push_back("-D" + define);
        ProcessResult r = runFxrt(args);
        ASSERT_TRUE(r.exitCode == 0 || r.exitCode == 1)
            << name << ": exit " << r.exitCode << " signal " << r.signal << " (a crash)\n" << r.err;
        // "OK   FILE (N techniques, M runnable...": M is the number of techniques GL can run.
        std::smatch counts;
        const bool counted = std::regex_search(r.out, counts, std::regex(R"(\(([0-9]+) techniques?, ([0-9]+) runnable)"));
        const bool noneRunnable = r.exitCode == 0 && counted && counts[2] == "0";
        const auto excused = corpusNoRunnableTechniques().find(name);
        if (noneRunnable) noneRunnableFiles.push_back(name);
        if (r.exitCode == 0) EXPECT_TRUE(counted) << name << ": no technique count in fxrt check's output\n" << r.out;
        if (noneRunnable && excused == corpusNoRunnableTechniques().end()) {
            ADD_FAILURE() << name << ": loads, but none of its " << counts[1]
                          << " techniques is runnable (list it in corpusNoRunnableTechniques() with why GL cannot run it)\n"
                          << r.err;
            std::printf("  FAIL %s: 0 of %s techniques runnable\n", name.c_str(), counts[1].str().c_str());
        } else if (r.exitCode == 0) {
            ++passed;
            excusedNoneRunnable += noneRunnable ? 1 : 0;
            std::printf("  pass %s%s\n", name.c_str(), noneRunnable ? (" (0 runnable: " + excused->second + ")").c_str() : "");
        } else {
            EXPECT_TRUE(std::regex_search(r.err, positioned)) << name << ": failed without a positioned error\n" << r.err;
            const std::string first = r.err.substr(0, r.err.find('\n'));
            std::printf("  FAIL %s: %s\n", name.c_str(), first.c_str());
        }
    }
    const double rate = 100.0 * double(passed) / double(files.size());
    std::printf("corpus: %zu of %zu effects pass fxrt check (%.1f%%); %zu of them have no runnable technique, each "
                "listed in corpusNoRunnableTechniques() with why\n", passed, files.size(), rate, excusedNoneRunnable);
    // A listed file that gained a runnable technique (or left the corpus) must leave the list.
    for (const auto& [name, why] : corpusNoRunnableTechniques())
        EXPECT_NE(std::find(noneRunnableFiles.begin(), noneRunnableFiles.end(), name), noneRunnableFiles.end())
            << name << " is listed in corpusNoRunnableTechniques() (" << why << ") but now has a runnable technique "
            << "or is not in the corpus: remove it from the list";
    RecordProperty("passRate", std::to_string(rate));
    EXPECT_GE(rate, 97.0) << passed << " of " << files.size() << " corpus effects pass";
}
