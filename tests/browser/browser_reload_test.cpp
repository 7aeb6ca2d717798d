// The sample browser under Xvfb, driven by its script mode: hot reload seen in pixels.
//
// A copy of effects/basic_lit.fx (and its include) in a temporary folder is edited on disk
// while fxrt-browser draws it: a colour constant changes (the next screenshot must show
// it), a broken version (the last good image must still be drawn and the error reported
// at the right line), a fix (it must recover). A longer run of edits (valid, invalid,
// half-written, deleted) must never crash it and must end with the GL object count it
// started with. Each test skips only when fxrt-browser was not built; a missing xvfb-run, an
// X server that does not start or a browser that cannot print its --help is a failure.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <array>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <nlohmann/json.hpp>

#include "fxrt/image/image.h"
#include "fxrt/image/image_io.h"
#include "fxrt/image/test_card.h"

namespace fxrt {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

std::string readText(const fs::path& p) {
    std::ifstream in(p, std::ios::binary);
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
}

void writeText(const fs::path& p, const std::string& text) {
    fs::create_directories(p.parent_path());
    std::ofstream out(p, std::ios::binary | std::ios::trunc);
    out << text;
}

bool onPath(const std::string& program) {
    const char* path = std::getenv("PATH");
    std::stringstream dirs(path ? path : "");
    std::string dir;
    while (std::getline(dirs, dir, ':'))
        if (!dir.empty() && access((fs::path(dir) / program).c_str(), X_OK) == 0) return true;
    return false;
}

struct BrowserExit {
    int exitCode = -1;
    std::string log;
};

// Runs the browser under its own Xvfb; output (stdout + stderr) goes to `log`.
BrowserExit runBrowser(const std::string& args, const fs::path& log) {
    std::string cmd = "xvfb-run -a -s '-screen 0 1024x768x24' '" FXRT_BROWSER_EXE "' " + args + " > '" +
                      log.string() + "' 2>&1";
    int status = std::system(cmd.c_str());
    BrowserExit r;
    r.exitCode = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    r.log = readText(log);
    return r;
}

// Whether the browser can run here: false with `why` when it cannot; `notBuilt` is set when
// the reason is that the binary does not exist (the one reason to skip).
bool browserRuns(const fs::path& dir, std::string& why, bool& notBuilt) {
    notBuilt = !fs::exists(FXRT_BROWSER_EXE);
    if (notBuilt) {
        why = "fxrt-browser is not built (" FXRT_BROWSER_EXE ")";
        return false;
    }
    if (!onPath("xvfb-run")) {
        why = "xvfb-run not found (apt-get install xvfb xauth; tools/deps.sh installs it): the browser tests need an X server";
        return false;
    }
    BrowserExit probe = runBrowser("--help", dir / "probe.log");
    if (probe.exitCode != 0) {
        why = "fxrt-browser --help under xvfb-run exited " + std::to_string(probe.exitCode) + ": " + probe.log;
        return false;
    }
    return true;
}

// A temporary folder with an editable copy of basic_lit.fx and a sample for it.
class BrowserReload : public ::testing::Test {
protected:
    void SetUp() override {
        std::string pattern = (fs::temp_directory_path() / "fxrt-browser-XXXXXX").string();
        ASSERT_NE(mkdtemp(pattern.data()), nullptr);
        m_dir = pattern;
        std::string why;
        bool notBuilt = false;
        if (!browserRuns(m_dir, why, notBuilt)) {
            if (notBuilt) GTEST_SKIP() << why;
            FAIL() << why;
        }

        const fs::path src = fs::path(FXRT_SOURCE_DIR) / "effects";
        m_original = readText(src / "basic_lit.fx");
        ASSERT_FALSE(m_original.empty());
        writeText(m_dir / "fx/include/fxrt_common.fxh", readText(src / "include/fxrt_common.fxh"));
        m_effect = m_dir / "fx/basic_lit.fx";
        writeText(m_effect, m_original);
        json sample = {{"name", "reload test"},
                       {"scene", "mesh"},
                       {"mesh", "sphere"},
                       {"effect", {{"file", "fx/basic_lit.fx"}, {"technique", "Main"}}},
                       {"camera", {{"distance", 2.2}}}};
        writeText(m_dir / "sample.json", sample.dump(2));

        // The pixel shader's return line: the colour constant the tests edit.
        const std::string ret = "return float4(shaded.rgb + LightColor * specular, shaded.a);";
        size_t at = m_original.find(ret);
        ASSERT_NE(at, std::string::npos) << "basic_lit.fx changed: update this test's edit";
        m_returnLine = 1 + uint32_t(std::count(m_original.begin(), m_original.begin() + long(at), '\n'));
        auto variant = [&](const std::string& replacement) {
            std::string s = m_original;
            s.replace(at, ret.size(), replacement);
            return s;
        };
        writeText(m_dir / "v/green.fx", variant("return float4(0.0, 1.0, 0.0, 1.0);"));
        writeText(m_dir / "v/blue.fx", variant("return float4(0.0, 0.0, 1.0, 1.0);"));
        writeText(m_dir / "v/broken.fx", variant("return float4(0.0, 0.0, 1.0, 1.0) * notDeclaredAnywhere;"));
        std::string green = readText(m_dir / "v/green.fx");
        writeText(m_dir / "v/half.fx", green.substr(0, green.size() / 2));
        writeText(m_dir / "v/original.fx", m_original);
    }
    void TearDown() override {
        if (HasFailure()) {
            std::printf("browser test files kept in %s\n", m_dir.c_str());
        } else {
            std::error_code ec;
            fs::remove_all(m_dir, ec);
        }
    }

    BrowserExit run(const std::string& script) {
        writeText(m_dir / "script.txt", script);
        return runBrowser("'" + (m_dir / "sample.json").string() + "' --size 480x360 --script '" +
                              (m_dir / "script.txt").string() + "'",
                          m_dir / "browser.log");
    }
    std::string p(const std::string& name) const { return (m_dir / name).string(); }
    json status(const std::string& name) const { return json::parse(readText(m_dir / name)); }

    Image image(const std::string& name) {
        ImageReadResult r = readImageFile(p(name));
        EXPECT_TRUE(r.image) << "cannot read " << name;
        return r.image ? *r.image : Image();
    }

    fs::path m_dir, m_effect;
    std::string m_original;
    uint32_t m_returnLine = 0;
};

std::array<float, 4> centre(const Image& im) { return im.pixel(im.width() / 2, im.height() / 2); }

double meanAbsDifference(const Image& a, const Image& b) {
    if (a.width() != b.width() || a.height() != b.height()) return 1e9;
    double sum = 0;
    for (size_t i = 0; i < a.bytes().size(); ++i) sum += std::abs(int(a.bytes()[i]) - int(b.bytes()[i]));
    return sum / double(a.bytes().size());
}

TEST_F(BrowserReload, EditBreakAndFixShowUpInTheNextFrame) {
    const std::string fx = m_effect.string();
    BrowserExit r = run("frames 3\nscreenshot " + p("0.png") + "\nstatus " + p("0.json") +
                "\ncopy " + p("v/green.fx") + " " + fx + "\nwait-reload 30000\nframes 2\nscreenshot " + p("1.png") +
                "\nstatus " + p("1.json") +
                "\nwrite " + p("v/broken.fx") + " " + fx + "\nwait-reload 30000\nframes 2\nscreenshot " + p("2.png") +
                "\nstatus " + p("2.json") +
                "\ncopy " + p("v/blue.fx") + " " + fx + "\nwait-reload 30000\nframes 2\nscreenshot " + p("3.png") +
                "\nstatus " + p("3.json") + "\nquit\n");
    ASSERT_EQ(r.exitCode, 0) << r.log;

    // 0: the original lit sphere (not the green the edit writes).
    Image original = image("0.png");
    auto c0 = centre(original);
    EXPECT_LT(c0[1], 0.9f) << "the original must not already be the edit's green";
    json s0 = status("0.json");
    EXPECT_FALSE(s0["failing"].get<bool>());
    EXPECT_EQ(s0["swaps"].get<int>(), 1);

    // 1: the colour constant became green.
    auto c1 = centre(image("1.png"));
    EXPECT_GT(c1[1], 0.9f);
    EXPECT_LT(c1[0], 0.1f);
    EXPECT_LT(c1[2], 0.1f);
    json s1 = status("1.json");
    EXPECT_EQ(s1["swaps"].get<int>(), 2) << s1.dump(2);
    EXPECT_FALSE(s1["failing"].get<bool>());
    EXPECT_TRUE(s1["lastSwap"]["frameDrawn"].get<bool>());
    EXPECT_GT(s1["lastSwap"]["saveToFrameMs"].get<double>(), 0.0);
    // The new program was linked on the reloader's shared context (a hidden window); the
    // render context adopted it and linked nothing. llvmpipe: "auto" links only when Mesa's
    // shader cache is off (the browser inherits this environment).
    const char* cacheOff = std::getenv("MESA_SHADER_CACHE_DISABLE");
    const bool linkOnly = cacheOff && (std::string(cacheOff) == "true" || std::string(cacheOff) == "1" ||
                                       std::string(cacheOff) == "yes");
    EXPECT_EQ(s1["warmup"]["mode"], linkOnly ? "link" : "draw") << s1.dump(2);
    EXPECT_TRUE(s1["warmup"]["active"].get<bool>()) << s1.dump(2);
    EXPECT_EQ(s1["warmup"]["unavailable"], "") << s1.dump(2);
    EXPECT_EQ(s1["lastSwap"]["programsWarmed"].get<int>(), 1) << s1.dump(2);
    EXPECT_EQ(s1["lastSwap"]["programsLinked"].get<int>(), 0) << s1.dump(2);
    EXPECT_GT(s1["lastSwap"]["warmupMs"].get<double>(), 0.0) << s1.dump(2);

    // 2: broken: the last good (green) image is still drawn, the error is at the edit.
    EXPECT_LT(meanAbsDifference(image("2.png"), image("1.png")), 0.5) << "the last good effect must keep drawing";
    json s2 = status("2.json");
    EXPECT_TRUE(s2["failing"].get<bool>()) << s2.dump(2);
    EXPECT_EQ(s2["swaps"].get<int>(), 2);
    bool atLine = false;
    for (const json& d : s2["diagnostics"]) {
        if (d["severity"] != "error") continue;
        EXPECT_NE(d["file"].get<std::string>().find("basic_lit.fx"), std::string::npos) << d.dump();
        if (d["line"].get<uint32_t>() == m_returnLine) atLine = true;
    }
    EXPECT_TRUE(atLine) << "no error at basic_lit.fx:" << m_returnLine << " in " << s2["diagnostics"].dump(2);

    // 3: fixed (now blue): recovered, diagnostics cleared.
    auto c3 = centre(image("3.png"));
    EXPECT_GT(c3[2], 0.9f);
    EXPECT_LT(c3[1], 0.1f);
    json s3 = status("3.json");
    EXPECT_FALSE(s3["failing"].get<bool>());
    EXPECT_EQ(s3["swaps"].get<int>(), 3);
    for (const json& d : s3["diagnostics"]) EXPECT_NE(d["severity"], "error") << d.dump();

    // Same effect structure each time: the GL object count must not move.
    for (const json* s : {&s1, &s2, &s3})
        EXPECT_EQ((*s)["glObjects"]["total"], s0["glObjects"]["total"]) << "GL objects leaked across reloads";
}

// A reload compiles only the technique drawn; picking another compiles it on demand.
TEST_F(BrowserReload, PickingATechniqueCompilesItOnDemand) {
    writeText(m_effect, m_original + "\nfloat4 FlatPS() : COLOR0 { return float4(1.0, 0.0, 1.0, 1.0); }\n"
                                     "technique Flat { pass P0 { VertexShader = compile vs_3_0 BasicVS(); "
                                     "PixelShader = compile ps_3_0 FlatPS(); CullMode = None; } }\n");
    BrowserExit r = run("frames 3\nstatus " + p("0.json") + "\ntechnique Flat\nframes 2\nscreenshot " + p("1.png") +
                        "\nstatus " + p("1.json") + "\nquit\n");
    ASSERT_EQ(r.exitCode, 0) << r.log;
    auto compiled = [](const json& status, const std::string& name) {
        for (const json& t : status["techniques"])
            if (t["name"] == name) return t["compiled"].get<bool>();
        ADD_FAILURE() << "no technique " << name << " in " << status.dump(2);
        return false;
    };
    json s0 = status("0.json");
    EXPECT_TRUE(compiled(s0, "Main"));
    EXPECT_FALSE(compiled(s0, "Flat")) << "the sample draws Main only";
    json s1 = status("1.json");
    EXPECT_TRUE(compiled(s1, "Flat")) << s1.dump(2);
    EXPECT_FALSE(s1["failing"].get<bool>()) << s1.dump(2);
    EXPECT_EQ(s1["lastSwap"]["shadersCompiled"].get<int>(), 1) << "FlatPS only";
    EXPECT_EQ(s1["lastSwap"]["shadersReused"].get<int>(), 1) << "BasicVS comes from the memory cache";
    auto c1 = centre(image("1.png"));
    EXPECT_GT(c1[0], 0.9f);
    EXPECT_LT(c1[1], 0.1f);
    EXPECT_GT(c1[2], 0.9f) << "the flat magenta technique is drawn";
}

// A mesh sample may name a glTF or OBJ file ("mesh": "quad.gltf"), framed as `fxrt render
// --mesh` frames it: the browser draws that mesh, not the sphere.
TEST_F(BrowserReload, AMeshSampleDrawsItsMeshFile) {
    BrowserExit sphere = run("frames 2\nscreenshot " + p("sphere.png") + "\nquit\n");
    ASSERT_EQ(sphere.exitCode, 0) << sphere.log;
    fs::copy_file(fs::path(FXRT_SOURCE_DIR) / "tests/fixtures/mesh/quad.gltf", m_dir / "quad.gltf");
    json sample = json::parse(readText(m_dir / "sample.json"));
    sample["mesh"] = "quad.gltf";
    writeText(m_dir / "sample.json", sample.dump(2));
    BrowserExit quad = run("frames 2\nscreenshot " + p("quad.png") + "\nstatus " + p("quad.json") + "\nquit\n");
    ASSERT_EQ(quad.exitCode, 0) << quad.log;
    EXPECT_TRUE(status("quad.json")["diagnostics"].empty()) << status("quad.json").dump(2);
    const Image q = image("quad.png"), sp = image("sphere.png");
    EXPECT_GT(meanAbsDifference(q, sp), 2.0) << "the quad is drawn, not the sphere";
    const auto c = centre(q);
    EXPECT_GT(c[0] + c[1] + c[2], 0.3f) << "the framed quad covers the centre";

    sample["mesh"] = "missing.obj";
    writeText(m_dir / "sample.json", sample.dump(2));
    BrowserExit missing = run("frames 1\nquit\n");
    EXPECT_NE(missing.exitCode, 0) << missing.log;
    EXPECT_NE(missing.log.find("missing.obj\" not found"), std::string::npos) << missing.log;
}

// A post-process effect opened in the browser reads the test card as its scene, as
// `fxrt render` does without --input: the unscripted clip-space post effect shows the card
// on the top half and its inverse on the bottom half.
TEST_F(BrowserReload, APostProcessEffectReadsTheTestCard) {
    fs::copy_file(fs::path(FXRT_SOURCE_DIR) / "tests/fixtures/sas/post_clip.fx", m_dir / "fx/post_clip.fx");
    json sample = json::parse(readText(m_dir / "sample.json"));
    sample["effect"] = {{"file", "fx/post_clip.fx"}};
    writeText(m_dir / "sample.json", sample.dump(2));
    BrowserExit r = run("frames 2\nscreenshot " + p("post.png") + "\nstatus " + p("post.json") + "\nquit\n");
    ASSERT_EQ(r.exitCode, 0) << r.log;
    EXPECT_TRUE(status("post.json")["diagnostics"].empty()) << status("post.json").dump(2);
    const Image shot = image("post.png");
    const Image card = fxrt::makeTestCard(shot.width(), shot.height());
    // Sample points where the card is flat (its lines and labels are a pixel wide) must match.
    uint32_t topMatches = 0, bottomMatches = 0, n = 0;
    auto same = [](std::array<float, 4> a, std::array<float, 4> b) {
        return std::abs(a[0] - b[0]) < 0.05f && std::abs(a[1] - b[1]) < 0.05f && std::abs(a[2] - b[2]) < 0.05f;
    };
    for (uint32_t y = 8; y < shot.height() / 2 - 8; y += 16)
        for (uint32_t x = 8; x < shot.width() - 8; x += 16, ++n) {
            const uint32_t yb = shot.height() - 1 - y;
            auto inverted = card.pixel(x, yb);
            for (int k = 0; k < 3; ++k) inverted[k] = 1.0f - inverted[k];
            topMatches += same(shot.pixel(x, y), card.pixel(x, y));
            bottomMatches += same(shot.pixel(x, yb), inverted);
        }
    EXPECT_GT(topMatches, n * 8 / 10) << "the top half is the test card: " << topMatches << " of " << n;
    EXPECT_GT(bottomMatches, n * 8 / 10) << "the bottom half is the inverted test card: " << bottomMatches << " of " << n;
}

TEST_F(BrowserReload, SurvivesALongRunOfEdits) {
    const std::string fx = m_effect.string();
    const char* cycle[] = {"copy v/green.fx", "write v/broken.fx", "write v/half.fx", "remove", "copy v/blue.fx",
                           "write v/half.fx", "copy v/broken.fx", "write v/original.fx"};
    std::string script = "frames 2\nscreenshot " + p("start.png") + "\nstatus " + p("start.json") + "\n";
    const int edits = 48;
    for (int i = 0; i < edits; ++i) {
        std::string step = cycle[i % 8];
        if (step == "remove") script += "remove " + fx + "\n";
        else script += step.substr(0, step.find(' ')) + " " + p(step.substr(step.find(' ') + 1)) + " " + fx + "\n";
        script += "wait-reload 30000\nframes 1\n";
    }
    script += "copy " + p("v/original.fx") + " " + fx + "\nwait-reload 30000\nframes 2\nscreenshot " + p("end.png") +
              "\nstatus " + p("end.json") + "\nquit\n";
    BrowserExit r = run(script);
    ASSERT_EQ(r.exitCode, 0) << "the browser did not survive the edits:\n" << r.log;
    json start = status("start.json"), end = status("end.json");
    EXPECT_FALSE(end["failing"].get<bool>()) << end.dump(2);
    EXPECT_GE(end["attempts"].get<int>(), edits) << "every edit must be rebuilt";
    EXPECT_EQ(end["glObjects"]["total"], start["glObjects"]["total"]) << "GL objects leaked: " << end["glObjects"].dump();
    EXPECT_LT(meanAbsDifference(image("end.png"), image("start.png")), 0.5) << "the original effect is back";
}

}  // namespace
}  // namespace fxrt
