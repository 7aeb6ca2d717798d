// The fixture of the CLI tests that render (label gl): a clean output folder per test
// (build/test-output/<outputFolder()>/<test name>), effects written into it, `fxrt render` run
// as a child process and its image read back. The images stay where a person can look.
#pragma once

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "fxrt/image/image_io.h"
#include "run_process.h"

inline std::string describe(const ProcessResult& r) {
    return "exit " + std::to_string(r.exitCode) + " signal " + std::to_string(r.signal) + "\nstdout:\n" + r.out +
           "\nstderr:\n" + r.err;
}

class RenderFixture : public ::testing::Test {
protected:
    // The folder under build/test-output that holds this suite's tests' folders.
    virtual const char* outputFolder() const = 0;

    void SetUp() override {
        const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
        m_dir = std::filesystem::path(FXRT_BINARY_DIR) / "test-output" / outputFolder() / info->name();
        std::filesystem::remove_all(m_dir);
        std::filesystem::create_directories(m_dir);
    }
    // Writes `text` as `name` in the test's folder; returns its path.
    std::string writeEffect(const std::string& name, const std::string& text) const {
        const std::filesystem::path path = m_dir / name;
        std::ofstream(path) << text;
        return path.string();
    }
    // `fxrt render ARGS... --timed-frames 0 -o <folder>/<png>`, expected to succeed; the image
    // (a 1x1 one and a failure when there is none).
    fxrt::Image renderImage(std::vector<std::string> args, const std::string& png, ProcessResult* result = nullptr) const {
        const std::string out = (m_dir / png).string();
        args.insert(args.begin(), "render");
        args.insert(args.end(), {"--timed-frames", "0", "-o", out});
        ProcessResult r = runFxrt(args);
        if (result) *result = r;
        EXPECT_EQ(r.exitCode, 0) << describe(r);
        fxrt::ImageReadResult image = fxrt::readImageFile(out);
        if (!image.image) {
            ADD_FAILURE() << "no image at " << out << "\n" << describe(r);
            return fxrt::Image(1, 1);
        }
        return *image.image;
    }

    std::filesystem::path m_dir;
};
