// Shared fixture for the GL tests: one headless OSMesa context + gl::Device per test
// process (CTest runs each test in its own process). When fxrt's context or
// gl::Device::create fails the test FAILS, unless GL is truly absent (libOSMesa cannot be
// loaded or creates no context at all: tests/gl_presence.h), when it skips with the reason; effects are built from real .fx text through parseFxEffect +
// compileEffect. Until the .fx parser lands in the tree, effects are described with
// EffectBuilder (the EffectDesc the parser would produce: HLSL text without effect-only
// syntax, parameters, textures, samplers, passes) and compiled by the real compileEffect.
#pragma once

#include <cstdlib>

#include <gtest/gtest.h>

#include <memory>
#include <string>
#include <vector>

#include "fxrt/compile/compiler.h"
#include "fxrt/model/host_semantics.h"
#include "fxrt/context/graphics_context.h"
#include "fxrt/gl/device.h"
#include "fxrt/gl/effect.h"
#include "fxrt/gl/host_target.h"
#include "fxrt/gl/mesh.h"
#include "../gl_presence.h"

namespace fxrt::test {

inline ValueType floatType(uint8_t rows, uint8_t columns, uint32_t arraySize = 0) {
    ValueType t;
    t.base = BaseType::Float;
    t.rows = rows;
    t.columns = columns;
    t.arraySize = arraySize;
    return t;
}

inline ValueType scalarType(BaseType base) {
    ValueType t;
    t.base = base;
    return t;
}

// The EffectDesc the .fx front end produces, written directly.
class EffectBuilder {
public:
    explicit EffectBuilder(std::string hlsl, std::string path = FXRT_BINARY_DIR "/tests/gl/inline.fx") {
        m_desc.path = path;
        m_desc.hlsl.text = std::move(hlsl);
        m_desc.hlsl.files = {path};
    }
    ParameterDesc& parameter(std::string name, ValueType type, std::string semantic = "", std::vector<double> value = {}) {
        ParameterDesc p;
        p.name = std::move(name);
        p.type = type;
        p.semantic = std::move(semantic);
        p.location = {m_desc.path, uint32_t(m_desc.parameters.size() + 1), 1};
        if (!value.empty()) p.defaultValue = Value{type, std::move(value), {}};
        m_desc.parameters.push_back(std::move(p));
        return m_desc.parameters.back();
    }
    uint32_t texture(std::string name, TextureKind kind, std::string file = "") {
        TextureDesc t;
        t.name = std::move(name);
        t.kind = kind;
        t.resourceFile = std::move(file);
        t.location = {m_desc.path, 100 + uint32_t(m_desc.textures.size()), 1};
        m_desc.textures.push_back(std::move(t));
        return uint32_t(m_desc.textures.size() - 1);
    }
    uint32_t renderTarget(std::string name, uint32_t width, uint32_t height, PixelFormat format = PixelFormat::RGBA8,
                          TextureKind kind = TextureKind::Texture2D, uint32_t layers = 1) {
        const uint32_t i = texture(std::move(name), kind);
        RenderTargetDesc rt;
        rt.kind = format >= PixelFormat::Depth16 ? RenderTargetKind::DepthStencil : RenderTargetKind::Color;
        rt.format = format;
        rt.width = width;
        rt.height = height;
        rt.layers = kind == TextureKind::TextureCube ? 6 : layers;
        m_desc.textures[i].renderTarget = rt;
        return i;
    }
    SamplerDesc& sampler(std::string name, uint32_t texture, TextureKind kind = TextureKind::Texture2D) {
        SamplerDesc s;
        s.name = std::move(name);
        s.texture = texture;
        s.kind = kind;
        s.location = {m_desc.path, 200 + uint32_t(m_desc.samplers.size()), 1};
        m_desc.samplers.push_back(std::move(s));
        return m_desc.samplers.back();
    }
    PassDesc& pass(const std::string& technique, std::string name, std::string vs = "VS", std::string ps = "PS") {
        uint32_t t = m_desc.findTechnique(technique);
        if (t == kNoIndex) {
            TechniqueDesc td;
            td.name = technique;
            td.location = {m_desc.path, 300 + uint32_t(m_desc.techniques.size()), 1};
            m_desc.techniques.push_back(std::move(td));
            t = uint32_t(m_desc.techniques.size() - 1);
        }
        PassDesc p;
        p.name = std::move(name);
        p.location = {m_desc.path, 400 + uint32_t(m_desc.techniques[t].passes.size()), 1};
        p.shaders.push_back({ShaderStage::Vertex, ShaderSourceKind::Hlsl, std::move(vs), "vs_3_0",
                             parseShaderProfile("vs_3_0"), {}, p.location});
        p.shaders.push_back({ShaderStage::Pixel, ShaderSourceKind::Hlsl, std::move(ps), "ps_3_0",
                             parseShaderProfile("ps_3_0"), {}, p.location});
        m_desc.techniques[t].passes.push_back(std::move(p));
        return m_desc.techniques[t].passes.back();
    }
    EffectDesc& desc() { return m_desc; }

private:
    EffectDesc m_desc;
};

// The context the GL tests run on: OSMesa (llvmpipe), or EGL when FXRT_TEST_CONTEXT=egl
// (a GPU driver; the GPU runs of the README's paraboloid section use it).
inline ContextKind testContextKind() {
    const char* c = std::getenv("FXRT_TEST_CONTEXT");
    return c && std::string(c) == "egl" ? ContextKind::EGL : ContextKind::OSMesa;
}

class GlTest : public ::testing::Test {
protected:
    static constexpr uint32_t kSize = 64;

    void SetUp() override {
        if (!s_context && s_noGlMessage.empty()) {
            auto r = createHeadlessContext(testContextKind(), kSize, kSize);
            if (!r.context) {
                s_noGlMessage = noContextMessage(formatGcc(r.diagnostics), s_glAbsent);
            } else {
                s_context = std::move(r.context);
                auto d = gl::Device::create([](const char* n) { return s_context->getProcAddress(n); });
                if (d.device) s_device = std::move(d.device);
                else s_noGlMessage = "gl::Device::create failed on fxrt's own context: " + formatGcc(d.diagnostics);
            }
        }
        if (!s_device) {
            if (s_glAbsent) GTEST_SKIP() << s_noGlMessage;
            FAIL() << s_noGlMessage;
        }
        s_device->state().invalidate();
    }

    // Tear GL down before exit: OSMesa crashes when its context is destroyed by a static
    // destructor after Mesa's own exit handlers ran.
    static void TearDownTestSuite() {
        s_device.reset();
        s_context.reset();
    }

    gl::Device& device() { return *s_device; }
    const gl::Functions& glf() { return s_device->functions(); }

    // Compiles and creates; fails the test (with every diagnostic) on errors.
    std::unique_ptr<gl::Effect> build(const EffectDesc& desc, const gl::EffectOptions& options = {},
                                      Diagnostics* effectDiagnostics = nullptr) {
        // A model written by hand gets the host bindings a loader would have resolved.
        EffectDesc resolved = desc;
        resolveHostBindings(resolved);
        CompileResult compiled = compileEffect(std::move(resolved));
        EXPECT_FALSE(compiled.diagnostics.hasErrors()) << formatGcc(compiled.diagnostics);
        if (!compiled.effect || compiled.diagnostics.hasErrors()) return nullptr;
        gl::EffectResult r = gl::Effect::create(device(), std::move(*compiled.effect), options);
        if (effectDiagnostics) *effectDiagnostics = r.diagnostics;
        else EXPECT_TRUE(r.diagnostics.empty()) << formatGcc(r.diagnostics);
        return std::move(r.effect);
    }

public:
    struct Rgba { uint8_t r, g, b, a; };
    static Rgba pixel(const std::vector<uint8_t>& img, uint32_t width, uint32_t x, uint32_t y) {
        const uint8_t* p = &img[(size_t(y) * width + x) * 4];
        return {p[0], p[1], p[2], p[3]};
    }
    static bool near(Rgba p, int r, int g, int b, int tolerance = 3) {
        return std::abs(p.r - r) <= tolerance && std::abs(p.g - g) <= tolerance && std::abs(p.b - b) <= tolerance;
    }
    static std::string str(Rgba p) {
        return "(" + std::to_string(p.r) + "," + std::to_string(p.g) + "," + std::to_string(p.b) + "," + std::to_string(p.a) + ")";
    }

    // A quad over the whole clip space with a colour per corner (TL red, TR green,
    // BL blue, BR yellow), POSITION0 in clip space, TEXCOORD0 D3D-style (v = 0 at top).
    static MeshData cornerQuad() { return cornerQuadData(); }
    static MeshData cornerQuadData() {
        MeshData m;
        m.streams.push_back({"POSITION0", 3, {-1, 1, 0, 1, 1, 0, -1, -1, 0, 1, -1, 0}});
        m.streams.push_back({"COLOR0", 4, {1, 0, 0, 1, 0, 1, 0, 1, 0, 0, 1, 1, 1, 1, 0, 1}});
        m.streams.push_back({"TEXCOORD0", 2, {0, 0, 1, 0, 0, 1, 1, 1}});
        // Clockwise on screen (y down): TL, TR, BL and TR, BR, BL.
        m.indices = {0, 1, 2, 1, 3, 2};
        return m;
    }

protected:
    static inline std::unique_ptr<GraphicsContext> s_context;
    static inline std::unique_ptr<gl::Device> s_device;
    static inline std::string s_noGlMessage;  // why there is no device (set once)
    static inline bool s_glAbsent = false;     // no GL at all: skip instead of failing
};

}  // namespace fxrt::test
