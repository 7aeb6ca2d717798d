// LiveEffect's reload warm-up (gl/program_warmup.h) against real headless GL, OSMesa and EGL:
// the program linked on the reloader's shared context is the one the render context draws
// with (nothing linked there), a program the render context already has is not linked again,
// a pass that does not link on the worker is a failed build (the last good effect keeps
// drawing), and without a shared context reloads still work, saying why there is no warm-up.
#include <gtest/gtest.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>

#include "fxrt/context/graphics_context.h"
#include "fxrt/gl/host_target.h"
#include "fxrt/gl/mesh.h"
#include "samples/browser/live_effect.h"
#include "../gl_presence.h"

namespace fxrt::samples {
namespace {

using namespace std::chrono_literals;

std::string effectSource(const char* colour, const char* extra = "") {
    return std::string(R"(float4x4 WorldViewProjection : WORLDVIEWPROJECTION;
float4 VS(float3 p : POSITION) : POSITION { return mul(float4(p, 1.0), WorldViewProjection); }
)") + extra + "float4 PS() : COLOR0 { return " + colour + R"(; }
technique T { pass P { VertexShader = compile vs_3_0 VS(); PixelShader = compile ps_3_0 PS(); } }
)";
}

// A pixel shader glslang and SPIRV-Cross accept but GL refuses to link: its parameter block
// (one std140 uniform block) is larger than GL_MAX_UNIFORM_BLOCK_SIZE (64 KiB on llvmpipe).
constexpr const char* kTooLargeBlock = "float4 Huge[8192];\n";
constexpr const char* kUsesTooLargeBlock = "Huge[int(WorldViewProjection[0][0]) + 8000]";

class LiveEffectWarmup : public ::testing::TestWithParam<ContextKind> {
protected:
    void SetUp() override {
        ContextResult ctx = createHeadlessContext(GetParam(), 16, 16);
        if (!ctx.context) {
            bool glAbsent = false;
            const std::string why = test::noContextMessage(formatGcc(ctx.diagnostics), glAbsent);
            if (glAbsent) GTEST_SKIP() << why;
            FAIL() << why;
        }
        m_context = std::move(ctx.context);
        GraphicsContext* context = m_context.get();
        gl::DeviceResult dev = gl::Device::create([context](const char* n) { return context->getProcAddress(n); });
        ASSERT_TRUE(dev.device) << formatGcc(dev.diagnostics);
        m_device = std::move(dev.device);
        std::string name = ::testing::UnitTest::GetInstance()->current_test_info()->name();
        for (char& c : name)
            if (c == '/') c = '_';
        // The pid: two checkouts running their suites at once must not share the folder.
        m_dir = std::filesystem::temp_directory_path() / ("fxrt_live_warmup_" + std::to_string(::getpid()) + "_" + name);
        std::filesystem::remove_all(m_dir);
        std::filesystem::create_directories(m_dir);
        m_path = (m_dir / "warm.fx").string();
    }
    void TearDown() override {
        std::error_code ec;
        std::filesystem::remove_all(m_dir, ec);
    }
    void write(const std::string& text) {
        const std::string temp = m_path + ".tmp";
        std::ofstream(temp, std::ios::trunc) << text;
        std::filesystem::rename(temp, m_path);
    }
    LiveEffectOptions warmOptions() {
        LiveEffectOptions options;
        options.warmupContext = [this] { return m_context->createSharedContext(); };
        options.warmupViewport = {16, 16};
        return options;
    }
    // Draws technique T of the live effect over a cleared 8x8 target; the centre pixel.
    std::array<uint8_t, 4> draw(LiveEffect& live) {
        gl::HostTarget target = gl::HostTarget::create(*m_device, 8, 8);
        target.clear({0, 0, 0, 1});
        gl::FrameContext frame;
        frame.target = &target;
        gl::Pass& pass = live.effect()->technique(0).pass(0);
        EXPECT_TRUE(pass.apply(frame)) << formatGcc(live.effect()->diagnostics());
        EXPECT_TRUE(pass.draw(m_device->bufferQuad())) << formatGcc(live.effect()->diagnostics());
        const std::vector<uint8_t> pixels = target.readRgba8();
        const size_t at = (4 * 8 + 4) * 4;
        return {pixels[at], pixels[at + 1], pixels[at + 2], pixels[at + 3]};
    }

    std::unique_ptr<GraphicsContext> m_context;
    std::unique_ptr<gl::Device> m_device;
    std::filesystem::path m_dir;
    std::string m_path;
};

TEST_P(LiveEffectWarmup, TheRenderContextDrawsWithTheProgramLinkedOnTheWorker) {
    write(effectSource("float4(1, 0, 0, 1)"));
    const uint64_t programsBefore = m_device->liveObjects(gl::ObjectKind::Program);
    {
        LiveEffect live(*m_device, m_path, warmOptions());
        ASSERT_TRUE(live.waitForAttempts(1, 60s));
        ASSERT_NE(live.effect(), nullptr) << formatGcc(live.diagnostics());
        EXPECT_TRUE(live.warmupActive()) << live.warmupUnavailable();
        EXPECT_FALSE(live.diagnostics().hasErrors()) << formatGcc(live.diagnostics());
        EXPECT_EQ(live.lastSwap().programsWarmed, 1u);
        EXPECT_EQ(live.lastSwap().programsLinked, 0u) << "the render context linked nothing";
        EXPECT_EQ(live.lastSwap().programsReused, 1u) << "it took the worker's program";
        EXPECT_GT(live.lastSwap().warmupMilliseconds, 0.0);
        EXPECT_NE(live.effect()->technique(0).pass(0).program(), 0u);
        EXPECT_EQ(m_device->liveObjects(gl::ObjectKind::Program), programsBefore + 1)
            << "the adopted program is the render Device's, counted there";
        auto red = draw(live);
        EXPECT_EQ(red[0], 255);
        EXPECT_EQ(red[1], 0);

        // A pixel-shader edit: a new program, again linked on the worker only.
        write(effectSource("float4(0, 0, 1, 1)"));
        ASSERT_TRUE(live.waitForAttempts(2, 60s));
        ASSERT_EQ(live.swaps(), 2u) << formatGcc(live.diagnostics());
        EXPECT_EQ(live.lastSwap().programsWarmed, 1u);
        EXPECT_EQ(live.lastSwap().programsLinked, 0u);
        auto blue = draw(live);
        EXPECT_EQ(blue[0], 0);
        EXPECT_EQ(blue[2], 255);

        // An edit that leaves the program as it is: the worker does not link it again.
        write(effectSource("float4(0, 0, 1, 1)") + "// a comment\n");
        ASSERT_TRUE(live.waitForAttempts(3, 60s));
        ASSERT_EQ(live.swaps(), 3u) << formatGcc(live.diagnostics());
        EXPECT_EQ(live.lastSwap().programsWarmed, 0u);
        EXPECT_EQ(live.lastSwap().programsReused, 1u);
        EXPECT_EQ(draw(live)[2], 255);
        EXPECT_EQ(m_device->liveObjects(gl::ObjectKind::Program), programsBefore + 1) << "old programs were deleted";
    }
    EXPECT_EQ(m_device->liveObjects(gl::ObjectKind::Program), programsBefore);
}

TEST_P(LiveEffectWarmup, AProgramThatDoesNotLinkOnTheWorkerKeepsTheLastGoodEffect) {
    write(effectSource("float4(1, 0, 0, 1)"));
    LiveEffect live(*m_device, m_path, warmOptions());
    ASSERT_TRUE(live.waitForAttempts(1, 60s));
    ASSERT_NE(live.effect(), nullptr) << formatGcc(live.diagnostics());
    gl::Effect* good = live.effect();

    write(effectSource(kUsesTooLargeBlock, kTooLargeBlock));
    ASSERT_TRUE(live.waitForAttempts(2, 60s));
    EXPECT_TRUE(live.failing());
    EXPECT_EQ(live.swaps(), 1u);
    EXPECT_EQ(live.effect(), good) << "the last good effect is still drawn";
    const std::string said = formatGcc(live.diagnostics());
    EXPECT_NE(said.find("reload worker"), std::string::npos) << said;
    EXPECT_NE(said.find("link"), std::string::npos) << said;
    EXPECT_EQ(draw(live)[0], 255);

    // Fixing the file reloads again.
    write(effectSource("float4(0, 1, 0, 1)"));
    ASSERT_TRUE(live.waitForAttempts(3, 60s));
    EXPECT_FALSE(live.failing()) << formatGcc(live.diagnostics());
    EXPECT_EQ(live.swaps(), 2u);
    EXPECT_EQ(draw(live)[1], 255);
}

TEST_P(LiveEffectWarmup, WithoutASharedContextReloadsWorkAndSayWhy) {
    write(effectSource("float4(1, 0, 0, 1)"));
    LiveEffectOptions options;
    options.warmupContext = [] {
        ContextResult refused;
        refused.diagnostics.error({}, "the platform refused a shared context (test)");
        return refused;
    };
    LiveEffect live(*m_device, m_path, options);
    ASSERT_TRUE(live.waitForAttempts(1, 60s));
    ASSERT_NE(live.effect(), nullptr) << formatGcc(live.diagnostics());
    EXPECT_FALSE(live.warmupActive());
    EXPECT_NE(live.warmupUnavailable().find("the platform refused a shared context (test)"), std::string::npos)
        << live.warmupUnavailable();
    const std::string said = formatGcc(live.diagnostics());
    EXPECT_NE(said.find("reload warm-up is off"), std::string::npos) << said;
    EXPECT_FALSE(live.diagnostics().hasErrors()) << "a warning, not a failed build: " << said;
    EXPECT_EQ(live.lastSwap().programsLinked, 1u) << "linked on the render thread, as without warm-up";
    EXPECT_EQ(live.lastSwap().programsWarmed, 0u);
    EXPECT_EQ(draw(live)[0], 255);

    write(effectSource("float4(0, 1, 0, 1)"));
    ASSERT_TRUE(live.waitForAttempts(2, 60s));
    EXPECT_EQ(live.swaps(), 2u) << formatGcc(live.diagnostics());
    EXPECT_EQ(draw(live)[1], 255);
}

// Edits that swap, fail to compile, and fail to link on the worker, in turn: every attempt is
// seen, the last good effect draws after each failure, and the render Device's GL objects
// (programs adopted from the worker included) are the same after every swap and back to where
// they were once the LiveEffect is gone.
TEST_P(LiveEffectWarmup, EditsThatSwapAndFailLeaveNoGlObjectsBehind) {
    write(effectSource("float4(1, 0, 0, 1)"));
    m_device->bufferQuad();  // the Device's own quad (7 buffers), made on first use: not the effect's
    const uint64_t before = m_device->liveObjects();
    {
        LiveEffect live(*m_device, m_path, warmOptions());
        ASSERT_TRUE(live.waitForAttempts(1, 60s));
        ASSERT_NE(live.effect(), nullptr) << formatGcc(live.diagnostics());
        EXPECT_EQ(draw(live)[0], 255);  // the quad's VAO for this input layout, cached on the quad
        const uint64_t withEffect = m_device->liveObjects();
        uint64_t attempts = 1, swaps = 1;
        for (int i = 0; i < 30; ++i) {
            const int kind = i % 3;
            if (kind == 0) {
                char colour[64];
                std::snprintf(colour, sizeof colour, "float4(%d.0 / 30.0, 1, 0, 1)", i);
                write(effectSource(colour));
            } else if (kind == 1) {
                write(effectSource("float4(1, 0, 0, 1) +"));  // does not compile
            } else {
                write(effectSource(kUsesTooLargeBlock, kTooLargeBlock));  // does not link on the worker
            }
            ++attempts;
            ASSERT_TRUE(live.waitForAttempts(attempts, 60s)) << "edit " << i;
            if (kind == 0) ++swaps;
            ASSERT_EQ(live.swaps(), swaps) << "edit " << i << ": " << formatGcc(live.diagnostics());
            EXPECT_EQ(live.failing(), kind != 0) << "edit " << i;
            EXPECT_EQ(m_device->liveObjects(), withEffect) << "edit " << i;
            EXPECT_EQ(draw(live)[1], 255) << "edit " << i << ": the last good (green) effect draws";
        }
    }
    // All of the effects' objects are gone; the quad keeps the one VAO drawing it made.
    EXPECT_EQ(m_device->liveObjects(), before + 1);
    EXPECT_EQ(m_device->liveObjects(gl::ObjectKind::VertexArray), 1u);
    EXPECT_EQ(m_device->liveObjects(gl::ObjectKind::Program), 0u);
}

INSTANTIATE_TEST_SUITE_P(Contexts, LiveEffectWarmup, ::testing::Values(ContextKind::OSMesa, ContextKind::EGL),
                         [](const auto& info) { return std::string(toString(info.param)); });

}  // namespace
}  // namespace fxrt::samples
