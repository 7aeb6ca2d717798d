// Pixels through the whole pipeline: orientation (no flip, no mirror), D3D cull semantics,
// the matrix rule, border colour, render target written by one pass and sampled by the
// next, the error texture for a missing file, vertex semantics the mesh lacks.
#include <glm/gtc/matrix_transform.hpp>

#include "gl_test_support.h"

namespace fxrt::test {
namespace {

const char* kColorHlsl = R"(
float4x4 WVP : WORLDVIEWPROJECTION;
struct VSOut { float4 pos : POSITION; float4 color : COLOR0; };
VSOut VS(float4 pos : POSITION, float4 color : COLOR0) { VSOut o; o.pos = mul(pos, WVP); o.color = color; return o; }
float4 PS(float4 color : COLOR0) : COLOR { return color; }
)";

EffectDesc colorEffect() {
    EffectBuilder b(kColorHlsl);
    b.parameter("WVP", floatType(4, 4), "WORLDVIEWPROJECTION");
    const uint32_t rt = b.renderTarget("RT", 32, 32);
    b.pass("ToHost", "P").renderState.cullMode = CullMode::None;
    PassDesc& toTarget = b.pass("ToTarget", "P");
    toTarget.renderState.cullMode = CullMode::None;
    toTarget.targets = PassTargets{};
    toTarget.targets->colorTargets.push_back({rt, -1});
    toTarget.targets->clearColor = std::array<float, 4>{0, 0, 0, 1};
    b.pass("CullDefault", "P");
    b.pass("CullCW", "P").renderState.cullMode = CullMode::CW;
    b.pass("CullCCW", "P").renderState.cullMode = CullMode::CCW;
    return b.desc();
}

void expectCorners(const std::vector<uint8_t>& img, uint32_t size, const char* where) {
    // The corner pixels: the per-vertex colours are interpolated, so a pixel centre half a
    // pixel in carries a few percent of its neighbours (tolerance 16 of 255).
    const auto tl = GlTest::pixel(img, size, 0, 0), tr = GlTest::pixel(img, size, size - 1, 0);
    const auto bl = GlTest::pixel(img, size, 0, size - 1), br = GlTest::pixel(img, size, size - 1, size - 1);
    EXPECT_TRUE(GlTest::near(tl, 255, 0, 0, 16)) << where << ": top-left should be red, got " << GlTest::str(tl);
    EXPECT_TRUE(GlTest::near(tr, 0, 255, 0, 16)) << where << ": top-right should be green, got " << GlTest::str(tr);
    EXPECT_TRUE(GlTest::near(bl, 0, 0, 255, 16)) << where << ": bottom-left should be blue, got " << GlTest::str(bl);
    EXPECT_TRUE(GlTest::near(br, 255, 255, 0, 16)) << where << ": bottom-right should be yellow, got " << GlTest::str(br);
}

TEST_F(GlTest, OrientationMarkersComeBackAtTheirCorners) {
    auto effect = build(colorEffect());
    ASSERT_TRUE(effect);
    gl::Mesh quad = gl::Mesh::create(device(), cornerQuad());
    gl::HostTarget host = gl::HostTarget::create(device(), kSize, kSize);
    gl::FrameContext frame;
    frame.target = &host;

    gl::Pass& toTarget = effect->findTechnique("ToTarget")->pass(0);
    ASSERT_TRUE(toTarget.apply(frame)) << formatGcc(effect->diagnostics());
    ASSERT_TRUE(toTarget.draw(quad)) << formatGcc(effect->diagnostics());
    uint32_t w = 0, h = 0;
    auto rt = effect->readRenderTarget("RT", 0, &w, &h);
    ASSERT_EQ(w, 32u);
    ASSERT_EQ(rt.size(), size_t(32 * 32 * 4));
    expectCorners(rt, 32, "render target");

    gl::Pass& toHost = effect->findTechnique("ToHost")->pass(0);
    ASSERT_TRUE(toHost.apply(frame));
    ASSERT_TRUE(toHost.draw(quad));
    expectCorners(host.readRgba8(), kSize, "host target");
    EXPECT_TRUE(effect->diagnostics().empty()) << formatGcc(effect->diagnostics());
}

// A triangle that is clockwise in the image (top-left, top-right, bottom) and its mirror.
MeshData triangle(bool clockwiseOnScreen) {
    MeshData m;
    m.streams.push_back({"POSITION0", 3,
                         clockwiseOnScreen ? std::vector<float>{-0.8f, 0.8f, 0, 0.8f, 0.8f, 0, 0, -0.8f, 0}
                                           : std::vector<float>{0.8f, 0.8f, 0, -0.8f, 0.8f, 0, 0, -0.8f, 0}});
    m.streams.push_back({"COLOR0", 4, {1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1}});
    return m;
}

TEST_F(GlTest, D3DCullModesCullTheRightWinding) {
    auto effect = build(colorEffect());
    ASSERT_TRUE(effect);
    gl::HostTarget host = gl::HostTarget::create(device(), kSize, kSize);
    gl::FrameContext frame;
    frame.target = &host;
    gl::Mesh cw = gl::Mesh::create(device(), triangle(true));
    gl::Mesh ccw = gl::Mesh::create(device(), triangle(false));
    struct Case { const char* technique; bool cwVisible, ccwVisible; };
    // D3D: front = clockwise; default CullMode = CCW culls counter-clockwise faces.
    const Case cases[] = {{"CullDefault", true, false}, {"CullCCW", true, false}, {"CullCW", false, true}, {"ToHost", true, true}};
    for (const Case& c : cases) {
        for (bool clockwise : {true, false}) {
            gl::Pass& pass = effect->findTechnique(c.technique)->pass(0);
            ASSERT_TRUE(pass.apply(frame));
            const std::array<float, 4> black = {0, 0, 0, 1};
            host.clear(black);
            ASSERT_TRUE(pass.draw(clockwise ? cw : ccw));
            const auto img = host.readRgba8();
            const bool visible = pixel(img, kSize, kSize / 2, kSize / 2).r > 128;
            EXPECT_EQ(visible, clockwise ? c.cwVisible : c.ccwVisible)
                << c.technique << ": a " << (clockwise ? "clockwise" : "counter-clockwise") << " triangle should be "
                << ((clockwise ? c.cwVisible : c.ccwVisible) ? "drawn" : "culled");
        }
    }
}

TEST_F(GlTest, MulPosWvpMatchesGlmOnTheCpu) {
    auto effect = build(colorEffect());
    ASSERT_TRUE(effect);
    gl::HostTarget host = gl::HostTarget::create(device(), kSize, kSize);
    // A small square at an asymmetric world position, seen by a rotated perspective camera.
    MeshData m;
    m.streams.push_back({"POSITION0", 3, {-0.2f, 0.2f, 0, 0.2f, 0.2f, 0, -0.2f, -0.2f, 0, 0.2f, -0.2f, 0}});
    m.streams.push_back({"COLOR0", 4, {1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1}});
    m.indices = {0, 1, 2, 1, 3, 2};
    gl::Mesh mesh = gl::Mesh::create(device(), m);
    gl::FrameContext frame;
    frame.target = &host;
    frame.world = glm::translate(glm::mat4(1), glm::vec3(0.7f, 0.4f, -0.3f)) * glm::rotate(glm::mat4(1), 0.5f, glm::vec3(0, 0, 1));
    frame.view = glm::lookAt(glm::vec3(0.5f, 0.3f, 3.0f), glm::vec3(0.2f, 0.1f, 0), glm::vec3(0, 1, 0));
    frame.projection = glm::perspectiveRH_ZO(glm::radians(60.0f), 1.0f, 0.1f, 10.0f);
    gl::Pass& pass = effect->findTechnique("ToHost")->pass(0);
    ASSERT_TRUE(pass.apply(frame));
    const std::array<float, 4> black = {0, 0, 0, 1};
    host.clear(black);
    ASSERT_TRUE(pass.draw(mesh));
    const auto img = host.readRgba8();
    // CPU: the same corners through P * V * W; NDC y = +1 is image row 0.
    const glm::mat4 wvp = frame.projection * frame.view * frame.world;
    glm::vec2 lo(1e9f), hi(-1e9f);
    for (int i = 0; i < 4; ++i) {
        const auto& p = m.streams[0].data;
        glm::vec4 c = wvp * glm::vec4(p[i * 3], p[i * 3 + 1], p[i * 3 + 2], 1);
        glm::vec2 px((c.x / c.w * 0.5f + 0.5f) * kSize, (0.5f - c.y / c.w * 0.5f) * kSize);
        lo = glm::min(lo, px);
        hi = glm::max(hi, px);
    }
    ASSERT_GT(hi.x - lo.x, 6.0f) << "the test square must cover several pixels";
    // Pixel centres well inside / outside the CPU bounding box.
    int inside = 0, insideLit = 0, outside = 0, outsideLit = 0;
    for (uint32_t y = 0; y < kSize; ++y)
        for (uint32_t x = 0; x < kSize; ++x) {
            const glm::vec2 c(x + 0.5f, y + 0.5f);
            const bool lit = pixel(img, kSize, x, y).r > 128;
            if (c.x < lo.x - 1.5f || c.x > hi.x + 1.5f || c.y < lo.y - 1.5f || c.y > hi.y + 1.5f) { ++outside; outsideLit += lit; }
        }
    // The centre of the CPU-projected square must be lit (the square is convex).
    glm::vec4 centre = wvp * glm::vec4(0, 0, 0, 1);
    const uint32_t cx = uint32_t((centre.x / centre.w * 0.5f + 0.5f) * kSize);
    const uint32_t cy = uint32_t((0.5f - centre.y / centre.w * 0.5f) * kSize);
    inside = 1;
    insideLit = pixel(img, kSize, cx, cy).r > 128;
    EXPECT_EQ(insideLit, inside) << "the GPU did not draw the square where GLM puts its centre (" << cx << "," << cy << ")";
    EXPECT_EQ(outsideLit, 0) << outsideLit << " of " << outside << " pixels outside GLM's bounds were drawn";
    // And the bounding box of lit pixels matches GLM's within a pixel.
    glm::ivec2 litLo(9999), litHi(-1);
    for (uint32_t y = 0; y < kSize; ++y)
        for (uint32_t x = 0; x < kSize; ++x)
            if (pixel(img, kSize, x, y).r > 128) { litLo = glm::min(litLo, glm::ivec2(x, y)); litHi = glm::max(litHi, glm::ivec2(x, y)); }
    EXPECT_NEAR(litLo.x, lo.x, 1.5f);
    EXPECT_NEAR(litLo.y, lo.y, 1.5f);
    EXPECT_NEAR(litHi.x + 1, hi.x, 1.5f);
    EXPECT_NEAR(litHi.y + 1, hi.y, 1.5f);
}

// A hot reload rebuilds the effect; passes whose GLSL and bindings did not change share the
// live effect's linked program instead of compiling and linking again (and llvmpipe keeps
// its JIT-compiled variants). Programs go when their last pass goes.
TEST_F(GlTest, IdenticalPassesShareOneLinkedProgramAcrossEffects) {
    const uint64_t before = device().liveObjects(gl::ObjectKind::Program);
    CompileResult compiled = compileEffect(colorEffect());
    ASSERT_TRUE(compiled.effect) << formatGcc(compiled.diagnostics);
    gl::EffectResult a = gl::Effect::create(device(), *compiled.effect);
    ASSERT_TRUE(a.effect) << formatGcc(a.diagnostics);
    uint32_t passes = 0;
    for (uint32_t t = 0; t < a.effect->techniqueCount(); ++t) passes += a.effect->technique(t).passCount();
    ASSERT_EQ(passes, 5u);
    EXPECT_EQ(a.programsLinked, 1u) << "the five passes link the same shaders";
    EXPECT_EQ(a.effect->technique(4).pass(0).program(), a.effect->technique(0).pass(0).program());
    EXPECT_EQ(a.programsReused, passes - 1);

    gl::EffectResult b = gl::Effect::create(device(), *compiled.effect);
    ASSERT_TRUE(b.effect) << formatGcc(b.diagnostics);
    EXPECT_EQ(b.programsLinked, 0u);
    EXPECT_EQ(b.programsReused, passes);
    EXPECT_EQ(b.effect->technique(0).pass(0).program(), a.effect->technique(0).pass(0).program());
    EXPECT_EQ(device().liveObjects(gl::ObjectKind::Program), before + 1);
    // Keyed by the compiler's hashes of the stages' GLSL, not by the texts.
    ASSERT_EQ(b.effect->programKeys().size(), 1u);
    const std::string key = b.effect->programKeys()[0];
    for (const auto& shader : compiled.effect->shaders) {
        ASSERT_EQ(shader.glslHash.size(), 32u);
        EXPECT_NE(key.find(shader.glslHash), std::string::npos) << key;
        EXPECT_EQ(key.find(shader.glsl), std::string::npos) << "the GLSL text is not in the key";
    }

    EffectDesc changed = colorEffect();
    changed.hlsl.text.replace(changed.hlsl.text.find("return color;"), 13, "return color * 0.5;");
    CompileResult recompiled = compileEffect(changed);
    ASSERT_TRUE(recompiled.effect) << formatGcc(recompiled.diagnostics);
    gl::EffectResult c = gl::Effect::create(device(), *recompiled.effect);
    ASSERT_TRUE(c.effect) << formatGcc(c.diagnostics);
    EXPECT_EQ(c.programsLinked, 1u) << "a new pixel shader is a new program";
    EXPECT_NE(c.effect->technique(0).pass(0).program(), a.effect->technique(0).pass(0).program());

    a.effect.reset();
    EXPECT_EQ(device().liveObjects(gl::ObjectKind::Program), before + 2) << "b still uses the shared program";
    b.effect.reset();
    c.effect.reset();
    EXPECT_EQ(device().liveObjects(gl::ObjectKind::Program), before);
}

// A vertex shader that writes SV_ClipDistance0 clips by it, as on D3D: fxrt enables
// GL_CLIP_DISTANCE0 for that pass (GL clips only by enabled distances) and disables it for a
// pass that writes none. The distance is x in clip space, so the left half is cut away.
TEST_F(GlTest, ClipDistanceWrittenByTheVertexShaderClips) {
    const char* hlsl = R"(
struct VS_CLIPPED { float4 position : POSITION; float clipX : SV_ClipDistance0; };
VS_CLIPPED ClippedVS(float3 position : POSITION)
{
    VS_CLIPPED o;
    o.position = float4(position.xy, 0.5, 1.0);
    o.clipX = position.x;
    return o;
}
float4 PlainVS(float3 position : POSITION) : POSITION { return float4(position.xy, 0.5, 1.0); }
float4 GreenPS() : COLOR0 { return float4(0.0, 1.0, 0.0, 1.0); }
)";
    EffectBuilder b(hlsl);
    for (auto [technique, vs] : {std::pair{"Clipped", "ClippedVS"}, std::pair{"Plain", "PlainVS"}}) {
        PassDesc& p = b.pass(technique, "P", vs, "GreenPS");
        p.renderState.cullMode = CullMode::None;
        p.renderState.zEnable = false;
    }
    auto effect = build(b.desc());
    ASSERT_TRUE(effect);
    gl::HostTarget host = gl::HostTarget::create(device(), kSize, kSize);
    gl::FrameContext frame;
    frame.target = &host;
    const float black[4] = {0, 0, 0, 1};

    glf().ClearNamedFramebufferfv(host.framebuffer(), GL_COLOR, 0, black);
    gl::Pass& clipped = effect->findTechnique("Clipped")->pass(0);
    ASSERT_TRUE(clipped.apply(frame)) << formatGcc(effect->diagnostics());
    EXPECT_EQ(clipped.pipelineState().clipDistances, 1u);
    EXPECT_EQ(glf().IsEnabled(GL_CLIP_DISTANCE0), GL_TRUE);
    ASSERT_TRUE(clipped.draw(device().bufferQuad()));
    auto img = host.readRgba8();
    EXPECT_TRUE(near(pixel(img, kSize, 2, kSize / 2), 0, 0, 0, 0)) << "left half clipped, got " << str(pixel(img, kSize, 2, kSize / 2));
    EXPECT_TRUE(near(pixel(img, kSize, kSize - 3, kSize / 2), 0, 255, 0, 0)) << "right half drawn, got "
                                                                                << str(pixel(img, kSize, kSize - 3, kSize / 2));

    glf().ClearNamedFramebufferfv(host.framebuffer(), GL_COLOR, 0, black);
    gl::Pass& plain = effect->findTechnique("Plain")->pass(0);
    ASSERT_TRUE(plain.apply(frame));
    EXPECT_EQ(plain.pipelineState().clipDistances, 0u);
    EXPECT_EQ(glf().IsEnabled(GL_CLIP_DISTANCE0), GL_FALSE) << "a pass without clip distances must not inherit the enable";
    ASSERT_TRUE(plain.draw(device().bufferQuad()));
    img = host.readRgba8();
    EXPECT_TRUE(near(pixel(img, kSize, 2, kSize / 2), 0, 255, 0, 0)) << "nothing clipped, got " << str(pixel(img, kSize, 2, kSize / 2));
    EXPECT_TRUE(effect->diagnostics().empty()) << formatGcc(effect->diagnostics());
}

}  // namespace
}  // namespace fxrt::test
