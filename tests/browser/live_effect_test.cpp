// LiveEffect against a real headless GL device: a reload compiles only the techniques the
// frame draws, a technique asked for later is compiled on demand (reusing the shaders
// already compiled), and asking for a technique the file lacks keeps the last good effect.
#include <gtest/gtest.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>

#include "fxrt/context/graphics_context.h"
#include "samples/browser/live_effect.h"
#include "../gl_presence.h"

namespace fxrt::samples {
namespace {

using namespace std::chrono_literals;

// Two techniques sharing a vertex shader; B's pixel shader is its own.
constexpr const char* kEffect = R"(float4x4 WorldViewProjection : WORLDVIEWPROJECTION;
float4 VS(float3 p : POSITION) : POSITION { return mul(float4(p, 1.0), WorldViewProjection); }
float4 PSA() : COLOR0 { return float4(1, 0, 0, 1); }
float4 PSB() : COLOR0 { return float4(0, 1, 0, 1); }
technique A { pass P { VertexShader = compile vs_3_0 VS(); PixelShader = compile ps_3_0 PSA(); } }
technique B { pass P { VertexShader = compile vs_3_0 VS(); PixelShader = compile ps_3_0 PSB(); } }
)";

class LiveEffectTechniques : public ::testing::Test {
protected:
    void SetUp() override {
        ContextResult ctx = createHeadlessContext(ContextKind::OSMesa, 64, 64);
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
        m_dir = std::filesystem::temp_directory_path() /
                ("fxrt_live_effect_" + std::to_string(::getpid()) + "_" +
                 std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
        std::filesystem::remove_all(m_dir);
        std::filesystem::create_directories(m_dir);
        m_path = (m_dir / "two.fx").string();
        std::ofstream(m_path) << kEffect;
    }
    void TearDown() override {
        std::error_code ec;
        std::filesystem::remove_all(m_dir, ec);
    }

    std::unique_ptr<GraphicsContext> m_context;
    std::unique_ptr<gl::Device> m_device;
    std::filesystem::path m_dir;
    std::string m_path;
};

TEST_F(LiveEffectTechniques, CompilesWhatIsDrawnAndTheRestOnDemand) {
    LiveEffectOptions options;
    options.techniques = {"A"};
    LiveEffect live(*m_device, m_path, options);
    ASSERT_TRUE(live.waitForAttempts(1, 60s));
    ASSERT_NE(live.effect(), nullptr) << formatGcc(live.diagnostics());
    EXPECT_TRUE(live.effect()->findTechnique("A")->compiled());
    EXPECT_TRUE(live.effect()->findTechnique("A")->runnable());
    ASSERT_NE(live.effect()->findTechnique("B"), nullptr) << "a technique not compiled is still listed";
    EXPECT_FALSE(live.effect()->findTechnique("B")->compiled());
    EXPECT_EQ(live.lastSwap().attempt.shadersCompiled, 2u);

    live.require({"A", "B"});
    ASSERT_TRUE(live.waitForAttempts(2, 60s));
    ASSERT_EQ(live.swaps(), 2u) << formatGcc(live.diagnostics());
    EXPECT_TRUE(live.effect()->findTechnique("B")->compiled());
    EXPECT_TRUE(live.effect()->findTechnique("B")->runnable());
    EXPECT_EQ(live.lastSwap().attempt.shadersCompiled, 1u) << "only PSB is new";
    EXPECT_EQ(live.lastSwap().attempt.shadersReused, 2u) << "VS and PSA come from the memory cache";

    live.require({"Missing"});
    ASSERT_TRUE(live.waitForAttempts(3, 60s));
    EXPECT_TRUE(live.failing());
    EXPECT_NE(formatGcc(live.diagnostics()).find("technique 'Missing' is not in the effect"), std::string::npos)
        << formatGcc(live.diagnostics());
    ASSERT_NE(live.effect(), nullptr);
    EXPECT_TRUE(live.effect()->findTechnique("B")->runnable()) << "the last good effect keeps drawing";
}

// An edit of a shader line is spliced into the last preprocessing (no Boost.Wave run over
// the file), recompiles only the pixel shader it changed, and a directive added runs Wave.
TEST_F(LiveEffectTechniques, AShaderLineEditIsSplicedAndADirectiveIsNot) {
    LiveEffect live(*m_device, m_path, LiveEffectOptions{});
    ASSERT_TRUE(live.waitForAttempts(1, 60s));
    ASSERT_NE(live.effect(), nullptr) << formatGcc(live.diagnostics());
    EXPECT_FALSE(live.lastSwap().attempt.preprocessSpliced) << "the first build is a full run";

    auto save = [&](const std::string& text) {
        std::string temp = m_path + ".tmp";
        std::ofstream(temp) << text;
        std::filesystem::rename(temp, m_path);
    };
    std::string edited = kEffect;
    edited.replace(edited.find("float4(0, 1, 0, 1)"), 18, "float4(0, 0, 1, 1)");
    save(edited);
    ASSERT_TRUE(live.waitForAttempts(2, 60s));
    ASSERT_EQ(live.swaps(), 2u) << formatGcc(live.diagnostics());
    EXPECT_TRUE(live.lastSwap().attempt.preprocessSpliced);
    EXPECT_EQ(live.lastSwap().attempt.shadersCompiled, 1u) << "only PSB changed";

    save("#define BLUE float4(0, 0, 1, 1)\n" + edited);
    ASSERT_TRUE(live.waitForAttempts(3, 60s));
    ASSERT_EQ(live.swaps(), 3u) << formatGcc(live.diagnostics());
    EXPECT_FALSE(live.lastSwap().attempt.preprocessSpliced) << "a new directive needs a full run";
}

}  // namespace
}  // namespace fxrt::samples
