// `fxrt render` with default settings over every .fx of the shared corpus of real-world
// effects: of those with a runnable technique, how many come out as a picture (a
// non-uniform image) rather than the clear colour or one flat colour. A D3D author's
// unmodified file, drawn the way a SAS host would (host semantics and names, preview
// values for what the application would set, the built-in sphere, missing texture files
// as the error texture). The share is printed and only ever goes up; the corpus is
// optional (skipped when it is not beside the tree).
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

#include "../corpus_host_defines.h"
#include "../support/image_checks.h"
#include "fxrt/image/image_io.h"
#include "run_process.h"

namespace fs = std::filesystem;

namespace {

// Measured 93.2% (82 of 88 at 64x64, `ctest -R CliCorpusRender -V`); the target is 90%.
constexpr double kMinimumShare = 93.0;

bool uniform(const fxrt::Image& image) { return fxrt::test::isUniform(image); }

bool anyRunnableTechnique(const std::vector<std::string>& loadArgs, const std::string& file) {
    std::vector<std::string> args = {"reflect", file, "--json"};
    args.insert(args.end(), loadArgs.begin(), loadArgs.end());
    ProcessResult r = runFxrt(args);
    if (r.exitCode != 0) return false;
    const auto j = nlohmann::json::parse(r.out, nullptr, false);
    if (j.is_discarded()) return false;
    for (const auto& t : j["techniques"])
        if (t["runnable"] == true) return true;
    return false;
}

}  // namespace

TEST(CliCorpusRender, MostRunnableRealEffectsDrawAPicture) {
    const fs::path corpus = corpusDir();
    if (!fs::is_directory(corpus)) GTEST_SKIP() << "corpus not present at " << corpus;
    std::vector<fs::path> files;
    for (const auto& e : fs::recursive_directory_iterator(corpus))
        if (e.is_regular_file() && e.path().extension() == ".fx") files.push_back(e.path());
    std::sort(files.begin(), files.end());
    ASSERT_FALSE(files.empty());

    const fs::path out = fs::path(FXRT_BINARY_DIR) / "test-output" / "corpus-render";
    fs::remove_all(out);
    fs::create_directories(out);
    size_t runnable = 0, pictures = 0, index = 0;
    for (const auto& f : files) {
        const std::string name = fs::relative(f, corpus).generic_string();
        std::vector<std::string> loadArgs = {"--root", corpus.string()};
        if (auto d = corpusHostDefines().find(name); d != corpusHostDefines().end())
            for (const auto& define : d->second) loadArgs.push_back("-D" + define);
        const fs::path png = out / (std::to_string(index++) + ".png");
        std::vector<std::string> args = {"render", f.string(), "--size", "64x64", "--timed-frames", "0", "--allow-missing-textures",
                                         "-o", png.string()};
        args.insert(args.end(), loadArgs.begin(), loadArgs.end());
        ProcessResult r = runFxrt(args);
        ASSERT_TRUE(r.exitCode == 0 || r.exitCode == 1) << name << ": exit " << r.exitCode << " (a crash)\n" << r.err;
        if (r.exitCode != 0 && !anyRunnableTechnique(loadArgs, f.string())) {
            std::printf("  no runnable technique  %s\n", name.c_str());
            continue;
        }
        ++runnable;
        auto image = r.exitCode == 0 ? fxrt::readImageFile(png.string()) : fxrt::ImageReadResult{};
        if (!image.image) {
            const std::string first = r.err.substr(0, r.err.find('\n'));
            std::printf("  NOT DRAWN   %s: %s\n", name.c_str(), first.c_str());
        } else if (uniform(*image.image)) {
            std::printf("  UNIFORM     %s (%s)\n", name.c_str(), png.filename().c_str());
        } else {
            ++pictures;
            std::printf("  picture     %s\n", name.c_str());
        }
    }
    const double share = runnable ? 100.0 * double(pictures) / double(runnable) : 0.0;
    std::printf("corpus: %zu of %zu effects with a runnable technique render a picture with default settings (%.1f%%)\n",
                pictures, runnable, share);
    RecordProperty("pictureShare", std::to_string(share));
    EXPECT_GE(share, kMinimumShare) << pictures << " of " << runnable;
}
