// Parameters: defaults from the file, typed set/get with errors instead of silent writes,
// annotations, values carried over to a reloaded effect, semantic auto-binding from the
// FrameContext (all spellings), and the values really reaching the shader (pixels).
#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/type_ptr.hpp>

#include "fxrt/gl/semantic_binding.h"

#include "gl_test_support.h"

namespace fxrt::test {
namespace {

const char* kHlsl = R"(
float4x4 WVP : WORLDVIEWPROJECTION;
float4x4 WorldIT : WorldInverseTranspose;
float4x4 ViewI : ViewI;
float3 Eye : CAMERAPOSITION;
float Time : TIME;
float4 Viewport : VIEWPORTPIXELSIZE;
float4x4 ParaboloidBasis;
float4 Color = {0.25, 0.5, 0.75, 1.0};
float Scale = 2.0;
int Count = 3;
bool Enabled = true;
float3x3 Basis3;
float4 VS(float4 pos : POSITION) : POSITION { return mul(pos, WVP); }
float4 PS() : COLOR { return Color * (Enabled ? 1.0 : 0.5) + 0.0 * float4(Time, Scale, Count, Eye.x + Viewport.x + WorldIT[0][0] + ViewI[0][0] + ParaboloidBasis[0][0] + Basis3[0][0]); }
)";

EffectDesc parameterEffect() {
    EffectBuilder b(kHlsl);
    b.parameter("WVP", floatType(4, 4), "WORLDVIEWPROJECTION");
    b.parameter("WorldIT", floatType(4, 4), "WorldInverseTranspose");
    b.parameter("ViewI", floatType(4, 4), "ViewI");
    b.parameter("Eye", floatType(1, 3), "CAMERAPOSITION");
    b.parameter("Time", floatType(1, 1), "TIME");
    b.parameter("Viewport", floatType(1, 4), "VIEWPORTPIXELSIZE");
    b.parameter("ParaboloidBasis", floatType(4, 4));
    ParameterDesc& color = b.parameter("Color", floatType(1, 4), "", {0.25, 0.5, 0.75, 1.0});
    color.annotations.push_back({"UIName", Value{scalarType(BaseType::String), {}, "Tint colour"}, {}});
    b.parameter("Scale", floatType(1, 1), "", {2.0});
    b.parameter("Count", scalarType(BaseType::Int), "", {3});
    b.parameter("Enabled", scalarType(BaseType::Bool), "", {1});
    b.parameter("Basis3", floatType(3, 3));
    PassDesc& p = b.pass("T", "P");
    p.renderState.cullMode = CullMode::None;
    return b.desc();
}

// Spellings and names: tests/model/host_semantics_test.cpp.

TEST_F(GlTest, DefaultsAnnotationsAndTypedSetGet) {
    auto effect = build(parameterEffect());
    ASSERT_TRUE(effect);
    auto color = effect->parameter("Color");
    ASSERT_TRUE(color);
    auto v = effect->get(color);
    ASSERT_TRUE(v);
    EXPECT_EQ(v->numbers, (std::vector<double>{0.25, 0.5, 0.75, 1.0})) << "default from the file";
    const Annotation* ui = findAnnotation(effect->annotations(color), "UIName");
    ASSERT_TRUE(ui);
    EXPECT_EQ(ui->value.text, "Tint colour");
    EXPECT_EQ(effect->get(effect->parameter("Count"))->numbers, std::vector<double>{3});
    EXPECT_EQ(effect->get(effect->parameter("Enabled"))->numbers, std::vector<double>{1});

    EXPECT_TRUE(effect->set(color, glm::vec4(1, 0, 0, 1)));
    EXPECT_EQ(effect->get(color)->numbers, (std::vector<double>{1, 0, 0, 1}));
    EXPECT_TRUE(effect->diagnostics().empty());

    // Wrong type or size: false, a diagnostic naming the parameter, the value untouched.
    EXPECT_FALSE(effect->set(color, glm::mat4(2.0f)));
    EXPECT_FALSE(effect->set(color, glm::vec3(0, 0, 1)));
    EXPECT_FALSE(effect->set(color, 1.0f));
    EXPECT_FALSE(effect->set(color, int32_t(4)));
    EXPECT_FALSE(effect->set(effect->parameter("Count"), 1.5f));
    EXPECT_FALSE(effect->set(effect->parameter("Scale"), true));
    EXPECT_FALSE(effect->set(effect->parameter("WVP"), glm::mat3(1.0f)));
    EXPECT_FALSE(effect->set(effect->parameter("NoSuchParameter"), 1.0f));
    EXPECT_EQ(effect->get(color)->numbers, (std::vector<double>{1, 0, 0, 1})) << "a rejected set wrote the value";
    const Diagnostics d = effect->takeDiagnostics();
    EXPECT_GE(d.errorCount(), 7u) << formatGcc(d);
    EXPECT_NE(formatGcc(d).find("'Color'"), std::string::npos) << formatGcc(d);
    EXPECT_TRUE(effect->diagnostics().empty());

    EXPECT_TRUE(effect->set(effect->parameter("Count"), int32_t(7)));
    EXPECT_TRUE(effect->set(effect->parameter("Enabled"), false));
    EXPECT_TRUE(effect->set(effect->parameter("Basis3"), glm::mat3(2.0f)));
    EXPECT_EQ(effect->get(effect->parameter("Count"))->numbers, std::vector<double>{7});
    EXPECT_EQ(effect->get(effect->parameter("Basis3"))->numbers, (std::vector<double>{2, 0, 0, 0, 2, 0, 0, 0, 2}));
}

TEST_F(GlTest, ParameterValuesReachTheShader) {
    auto effect = build(parameterEffect());
    ASSERT_TRUE(effect);
    gl::HostTarget host = gl::HostTarget::create(device(), kSize, kSize);
    gl::FrameContext frame;
    frame.target = &host;
    gl::Mesh quad = gl::Mesh::create(device(), cornerQuad());
    gl::Pass& pass = effect->technique(0).pass(0);
    ASSERT_TRUE(pass.apply(frame));
    ASSERT_TRUE(pass.draw(quad));
    auto p = pixel(host.readRgba8(), kSize, 5, 5);
    EXPECT_TRUE(near(p, 64, 128, 191, 2)) << "default Color, got " << str(p);
    ASSERT_TRUE(effect->set(effect->parameter("Color"), glm::vec4(0, 1, 0, 1)));
    ASSERT_TRUE(effect->set(effect->parameter("Enabled"), false));
    ASSERT_TRUE(pass.draw(quad));
    p = pixel(host.readRgba8(), kSize, 5, 5);
    EXPECT_TRUE(near(p, 0, 128, 0, 2)) << "Color * 0.5 after set, got " << str(p);
}

TEST_F(GlTest, SemanticsBindFromTheFrame) {
    auto effect = build(parameterEffect());
    ASSERT_TRUE(effect);
    auto names = effect->boundSemanticParameters();
    for (const char* n : {"WVP", "WorldIT", "ViewI", "Eye", "Time", "Viewport", "ParaboloidBasis"})
        EXPECT_NE(std::find(names.begin(), names.end(), n), names.end()) << n << " is not auto-bound";
    EXPECT_EQ(std::find(names.begin(), names.end(), "Color"), names.end());
    gl::FrameContext frame;
    frame.world = glm::translate(glm::mat4(1), glm::vec3(1, 2, 3)) * glm::scale(glm::mat4(1), glm::vec3(2, 1, 1));
    frame.view = glm::lookAt(glm::vec3(4, 5, 6), glm::vec3(0), glm::vec3(0, 1, 0));
    frame.projection = glm::perspectiveRH_ZO(1.0f, 1.5f, 0.1f, 100.0f);
    frame.time = 12.5f;
    frame.viewportSize = {640, 480};
    frame.reflectorTransform = glm::translate(glm::mat4(1), glm::vec3(0, 1, 0)) * glm::rotate(glm::mat4(1), 0.7f, glm::vec3(0, 1, 0));
    effect->bindSemantics(frame);
    auto floats = [&](const char* name) {
        std::vector<float> f;
        const std::optional<Value> value = effect->get(effect->parameter(name));  // keep it alive for the loop
        for (double d : value->numbers) f.push_back(float(d));
        return f;
    };
    auto expectMatrix = [&](const char* name, const glm::mat4& m) {
        const auto f = floats(name);
        ASSERT_EQ(f.size(), 16u);
        for (int i = 0; i < 16; ++i) EXPECT_NEAR(f[i], glm::value_ptr(m)[i], 1e-4f) << name << "[" << i << "]";
    };
    expectMatrix("WVP", frame.projection * frame.view * frame.world);
    expectMatrix("WorldIT", glm::transpose(glm::inverse(frame.world)));
    expectMatrix("ViewI", glm::inverse(frame.view));
    expectMatrix("ParaboloidBasis", glm::inverse(frame.reflectorTransform));
    // A scaled reflector: the basis is its rigid part's inverse, written here without the
    // product's paraboloidBasis(): the scale must not reach the map (both hosts pass the
    // reflector's world transform as they place it).
    const glm::mat4 rigid = glm::translate(glm::mat4(1), glm::vec3(-2, 0.5f, 3)) * glm::rotate(glm::mat4(1), 1.1f, glm::vec3(1, 2, 0.5f));
    frame.reflectorTransform = rigid * glm::scale(glm::mat4(1), glm::vec3(2.5f));
    effect->bindSemantics(frame);
    expectMatrix("ParaboloidBasis", glm::inverse(rigid));
    const auto eye = floats("Eye");
    EXPECT_NEAR(eye[0], 4, 1e-4f);
    EXPECT_NEAR(eye[1], 5, 1e-4f);
    EXPECT_NEAR(eye[2], 6, 1e-4f);
    EXPECT_EQ(floats("Time"), std::vector<float>{12.5f});
    const auto vp = floats("Viewport");
    EXPECT_EQ(vp[0], 640.0f);
    EXPECT_EQ(vp[1], 480.0f);
    EXPECT_NEAR(vp[2], 1.0f / 640, 1e-7f);
}

TEST_F(GlTest, ValuesCarryOverToAReloadedEffect) {
    auto first = build(parameterEffect());
    ASSERT_TRUE(first);
    ASSERT_TRUE(first->set(first->parameter("Color"), glm::vec4(0.1f, 0.2f, 0.3f, 0.4f)));
    ASSERT_TRUE(first->set(first->parameter("Count"), int32_t(9)));
    EffectDesc changed = parameterEffect();
    // In the reloaded file Scale became a float2: same name, other type, not copied.
    changed.parameters[changed.findParameter("Scale")].type = floatType(1, 2);
    std::string& text = changed.hlsl.text;
    text.replace(text.find("float Scale"), 11, "float2 Scale");
    text.replace(text.find(", Scale,"), 8, ", Scale.x,");
    auto second = build(changed);
    ASSERT_TRUE(second);
    ASSERT_TRUE(first->set(first->parameter("Scale"), 5.0f));
    const uint32_t copied = second->copyParameterValuesFrom(*first);
    EXPECT_GE(copied, 2u);
    EXPECT_NEAR(second->get(second->parameter("Color"))->numbers[1], 0.2, 1e-6);
    EXPECT_EQ(second->get(second->parameter("Count"))->numbers, std::vector<double>{9});
    EXPECT_EQ(second->get(second->parameter("Scale"))->numbers, (std::vector<double>{2, 2})) << "type changed: keeps its own default, not 5";
}

}  // namespace
}  // namespace fxrt::test
