// glslang runs in worker processes: a request and its result cross the socket whole, and a
// crash, a hang, a malformed reply or a cancel request in a worker becomes an error
// diagnostic at the shader's position while the host goes on with a fresh worker.
#include <gtest/gtest.h>

#include "fxrt/compile/compiler.h"
#include "fxrt/compile/isolated_frontend.h"

#include <atomic>
#include <thread>
#include <vector>

namespace fxrt::detail {
namespace {

const SourceLocation kShader{"effect.fx", 40, 24};

struct Call {
    FrontendResult result;
    std::chrono::steady_clock::duration took{};
};

Call compileWith(IsolatedFrontend& frontend, const std::string& act, const std::atomic<bool>* cancel = nullptr) {
    FrontendRequest request;
    request.source = "float4 PS() : COLOR { return 1; }";
    request.wholeUnit = "// whole unit\nfloat4 PS() : COLOR { return 1; }";
    request.entryPoint = act;
    request.stage = ShaderStage::Pixel;
    request.preamble = "#define FXRT_WRAPPER_X\n";
    request.dx9Compatible = true;
    request.cancel = cancel;
    SourceLines lines(request.wholeUnit);
    const auto start = std::chrono::steady_clock::now();
    Call c;
    c.result = frontend.compile(request, lines, kShader);
    c.took = std::chrono::steady_clock::now() - start;
    return c;
}

std::string firstError(const FrontendResult& r) {
    for (const auto& d : r.diagnostics.items())
        if (d.severity == Severity::Error) return d.message;
    return "";
}

TEST(IsolatedFrontend, RequestAndResultCrossTheProcessBoundaryUnchanged) {
    IsolatedFrontend frontend(FXRT_FAKE_HLSL_WORKER);
    const FrontendResult r = compileWith(frontend, "Succeed").result;
    EXPECT_TRUE(r.ok);
    ASSERT_EQ(r.spirv.size(), 100'000u);  // more than a socket buffer holds
    EXPECT_EQ(r.spirv[99'999], 99'999u * 2654435761u);
    ASSERT_EQ(r.diagnostics.items().size(), 3u);
    EXPECT_EQ(r.diagnostics.items()[0].severity, Severity::Warning);
    EXPECT_EQ(r.diagnostics.items()[0].location, (SourceLocation{"user.fx", 12, 7}));
    EXPECT_EQ(r.diagnostics.items()[0].message, "stage 1 of 'Succeed'");
    EXPECT_EQ(r.diagnostics.items()[1].severity, Severity::Note);
    EXPECT_EQ(r.diagnostics.items()[1].location, kShader);
    EXPECT_EQ(r.diagnostics.items()[1].message,
              "float4 PS() : COLOR { return 1; }|// whole unit\nfloat4 PS() : COLOR { return 1; }|#define FXRT_WRAPPER_X\n|dx9");
    EXPECT_EQ(r.diagnostics.items()[2].message, std::string("bytes \0 and \xff survive", 20));
    // The worker is kept: a second compile starts none.
    EXPECT_TRUE(compileWith(frontend, "Succeed").result.ok);
    EXPECT_EQ(frontend.workersStarted(), 1u);
}

TEST(IsolatedFrontend, WireFormatRejectsTruncatedAndForgedMessages) {
    FrontendResult r;
    r.ok = true;
    r.spirv = {1, 2, 3};
    r.diagnostics.warning({"a.fx", 1, 2}, "w");
    const std::string bytes = serialiseFrontendResult(r);
    FrontendResult back;
    ASSERT_TRUE(deserialiseFrontendResult(bytes, back));
    EXPECT_EQ(back.spirv, r.spirv);
    for (size_t cut = 0; cut < bytes.size(); ++cut)
        EXPECT_FALSE(deserialiseFrontendResult(std::string_view(bytes).substr(0, cut), back)) << "cut at " << cut;
    std::string forged = bytes;
    forged[12] = '\xff';  // SPIR-V word count far beyond the message
    EXPECT_FALSE(deserialiseFrontendResult(forged, back));
    EXPECT_FALSE(deserialiseFrontendResult(bytes + "x", back));

    FrontendRequest request;
    request.entryPoint = "VS";
    request.source = "src";
    request.wholeUnit = "unit";
    const std::string encoded = encodeWorkerRequest(request, kShader);
    DecodedWorkerRequest decoded;
    ASSERT_TRUE(decodeWorkerRequest(encoded, decoded));
    EXPECT_EQ(decoded.request.source, "src");
    EXPECT_EQ(decoded.fallback, kShader);
    for (size_t cut = 0; cut < encoded.size(); ++cut)
        EXPECT_FALSE(decodeWorkerRequest(std::string_view(encoded).substr(0, cut), decoded)) << "cut at " << cut;
}

TEST(IsolatedFrontend, CrashBecomesAnErrorAtTheShaderAndTheNextCompileGetsAFreshWorker) {
    IsolatedFrontend frontend(FXRT_FAKE_HLSL_WORKER);
    const FrontendResult r = compileWith(frontend, "Crash").result;
    EXPECT_FALSE(r.ok);
    ASSERT_EQ(r.diagnostics.errorCount(), 1u);
    EXPECT_EQ(r.diagnostics.items()[0].location, kShader);
    EXPECT_NE(firstError(r).find("glslang crashed (signal 11"), std::string::npos) << firstError(r);
    EXPECT_NE(firstError(r).find("'Crash'"), std::string::npos);
    EXPECT_TRUE(compileWith(frontend, "Succeed").result.ok);
    EXPECT_EQ(frontend.workersStarted(), 2u);
}

TEST(IsolatedFrontend, AKeptWorkerThatCrashesIsRetriedOnceFresh) {
    IsolatedFrontend frontend(FXRT_FAKE_HLSL_WORKER);
    ASSERT_TRUE(compileWith(frontend, "Succeed").result.ok);
    // The kept worker dies on this input, and so does the fresh one tried after it: one error.
    const FrontendResult r = compileWith(frontend, "Vanish").result;
    EXPECT_NE(firstError(r).find("glslang stopped without a result (exit status 0)"), std::string::npos) << firstError(r);
    EXPECT_EQ(frontend.workersStarted(), 2u);
}

TEST(IsolatedFrontend, AMalformedReplyIsAnError) {
    IsolatedFrontend frontend(FXRT_FAKE_HLSL_WORKER);
    const FrontendResult r = compileWith(frontend, "Garbage").result;
    EXPECT_NE(firstError(r).find("malformed reply for 'Garbage'"), std::string::npos) << firstError(r);
    EXPECT_TRUE(compileWith(frontend, "Succeed").result.ok);
}

TEST(IsolatedFrontend, AHangIsStoppedAtTheTimeLimit) {
    IsolationLimits limits;
    limits.time = std::chrono::milliseconds(300);
    IsolatedFrontend frontend(FXRT_FAKE_HLSL_WORKER, limits);
    const Call c = compileWith(frontend, "Hang");
    EXPECT_FALSE(c.result.ok);
    EXPECT_NE(firstError(c.result).find("did not finish compiling 'Hang' within 0.3 s"), std::string::npos)
        << firstError(c.result);
    EXPECT_LT(c.took, std::chrono::seconds(20));  // generous: only "it does not wait for ever"
    EXPECT_TRUE(compileWith(frontend, "Succeed").result.ok);
}

TEST(IsolatedFrontend, CancelStopsTheWorkerAtOnce) {
    IsolatedFrontend frontend(FXRT_FAKE_HLSL_WORKER);  // 60 s limit
    std::atomic<bool> cancel{false};
    std::thread quitter([&] {
        std::this_thread::sleep_for(std::chrono::milliseconds(100));
        cancel = true;
    });
    const Call c = compileWith(frontend, "Hang", &cancel);
    quitter.join();
    EXPECT_EQ(firstError(c.result), "compile cancelled");
    EXPECT_LT(c.took, std::chrono::seconds(20));
}

TEST(IsolatedFrontend, AMissingWorkerExecutableIsAnError) {
    IsolatedFrontend frontend("/nonexistent/fxrt-hlsl-worker");
    const FrontendResult r = compileWith(frontend, "Succeed").result;
    EXPECT_NE(firstError(r).find("cannot start the HLSL compiler process for 'Succeed': /nonexistent/fxrt-hlsl-worker"),
              std::string::npos)
        << firstError(r);
}

TEST(IsolatedFrontend, ConcurrentCompilesEachGetAWorker) {
    IsolatedFrontend frontend(FXRT_FAKE_HLSL_WORKER);
    std::vector<std::thread> threads;
    std::atomic<int> ok{0};
    for (int i = 0; i < 4; ++i)
        threads.emplace_back([&] {
            for (int k = 0; k < 5; ++k) ok += compileWith(frontend, "Succeed").result.ok ? 1 : 0;
        });
    for (auto& t : threads) t.join();
    EXPECT_EQ(ok, 20);
    EXPECT_LE(frontend.workersStarted(), 4u);
}

// The real worker: glslang's null read on mul() of a float1 and a matrix (found by fuzzing)
// is an error of that technique; the effect's other technique compiles.
TEST(IsolatedFrontend, TheRealWorkerContainsAGlslangCrash) {
    IsolatedFrontend frontend(FXRT_HLSL_WORKER);
    FrontendRequest request;
    request.source =
        "float4x4 View;\n"
        "float4 VS(float3 n : NORMAL, out float3 glance : TEXCOORD0) : POSITION {\n"
        "    float1 g = normalize(n);\n"
        "    glance = mul(g, transpose(View));\n"
        "    return 0;\n"
        "}\n"
        "float4 Plain(float4 p : POSITION) : POSITION { return mul(p, View); }\n";
    request.wholeUnit = request.source;
    request.stage = ShaderStage::Vertex;
    request.dx9Compatible = true;
    SourceLines lines(request.wholeUnit);
    request.entryPoint = "VS";
    const FrontendResult crashed = frontend.compile(request, lines, kShader);
    EXPECT_FALSE(crashed.ok);
    EXPECT_NE(firstError(crashed).find("compiling 'VS'"), std::string::npos) << firstError(crashed);
    // As the compiler sends it: only the entry point's reachable code (keepReachable).
    const std::string pruned = "float4x4 View;\nfloat4 Plain(float4 p : POSITION) : POSITION { return mul(p, View); }\n";
    request.source = pruned;
    request.entryPoint = "Plain";
    const FrontendResult plain = frontend.compile(request, lines, kShader);
    EXPECT_TRUE(plain.ok) << firstError(plain);
    EXPECT_FALSE(plain.spirv.empty());
}

}  // namespace
}  // namespace fxrt::detail
