// Orientation: coloured markers at +-x, +-y, +-z and the eight diagonals must come back in
// the right place through every map (no flip, no mirror), both in the maps themselves (at
// the texel fxrt::paraboloidCoords / cubeCoords predict) and end to end through the
// reflector's access shaders, with the reflector tilted so no axis is special.
#include <cmath>

#include "showcase_fixture.h"
#include "fxrt/scene/environment_mapping.h"

namespace fxrt::showcase {
namespace {

using testing::makeRenderer;
using testing::tiltedReflector;
using testing::useEnvironmentSphere;

// The marker (or "background") whose colour is nearest to the pixel.
std::string classify(const Image& img, uint32_t x, uint32_t y) {
    auto p = img.pixel(x, y);
    glm::vec3 c(p[0], p[1], p[2]);
    std::string best = "background";
    float bestDistance = glm::length(c - glm::vec3(0.5f));
    for (const auto& m : orientationMarkers()) {
        float d = glm::length(c - m.color);
        if (d < bestDistance) { bestDistance = d; best = m.name; }
    }
    return best;
}

class ShowcaseOrientation : public ::testing::Test {
protected:
    static void SetUpTestSuite() {
        s_renderer = makeRenderer(false, 256, 128, 96, 96).release();
        if (!s_renderer) return;
        useEnvironmentSphere(*s_renderer, makeMarkerSphere(50.0f, 192, 96));
        s_renderer->setReflectorWorld(tiltedReflector());
    }
    static void TearDownTestSuite() {
        delete s_renderer;
        s_renderer = nullptr;
    }
    static ShowcaseRenderer* s_renderer;
};
ShowcaseRenderer* ShowcaseOrientation::s_renderer = nullptr;

TEST_F(ShowcaseOrientation, ParaboloidMapsHoldEachMarkerAtThePredictedTexel) {
    ASSERT_TRUE(s_renderer);
    ShowcaseRenderer& r = *s_renderer;
    ASSERT_TRUE(r.generateParaboloid(ParaboloidGeneration::Seed)) << formatGcc(r.takeDiagnostics());
    Image front = r.mapImage(Method::Paraboloid, "FrontMap"), back = r.mapImage(Method::Paraboloid, "BackMap");
    ASSERT_EQ(front.width(), 256u);
    const glm::mat4 basis = paraboloidBasis(tiltedReflector());
    int checked = 0;
    for (const auto& m : orientationMarkers()) {
        glm::vec3 d = glm::vec3(basis * glm::vec4(m.direction, 0.0f));
        if (std::abs(d.z) < 0.3f) continue;  // too close to the rim for a clean cap sample
        ParaboloidCoords c = paraboloidCoords(d);
        glm::vec2 uv = d.z > 0 ? c.front : c.back;
        const Image& map = d.z > 0 ? front : back;
        EXPECT_EQ(classify(map, uint32_t(uv.x * 256), uint32_t(uv.y * 256)), m.name)
            << (d.z > 0 ? "front" : "back") << " map at the texel of marker " << m.name;
        ++checked;
    }
    EXPECT_GE(checked, 8);
}

TEST_F(ShowcaseOrientation, CubeFacesHoldEachMarkerAtThePredictedTexel) {
    ASSERT_TRUE(s_renderer);
    ShowcaseRenderer& r = *s_renderer;
    const glm::mat4 basis = paraboloidBasis(tiltedReflector());
    for (CubeGeneration g : {CubeGeneration::SixPass, CubeGeneration::Layered}) {
        ASSERT_TRUE(r.generateCube(g)) << formatGcc(r.takeDiagnostics());
        for (const auto& m : orientationMarkers()) {
            glm::vec3 d = glm::vec3(basis * glm::vec4(m.direction, 0.0f));
            CubeCoords c = cubeCoords(d);
            Image face = r.mapImage(Method::Cube, "EnvCube", c.face);
            ASSERT_EQ(face.width(), 128u);
            EXPECT_EQ(classify(face, uint32_t(c.uv.x * 128), uint32_t(c.uv.y * 128)), m.name)
                << toString(g) << " cube face " << c.face << " at the texel of marker " << m.name;
        }
    }
}

// The camera looks at the reflector's centre from direction m: the reflected ray at the
// centre pixel goes straight back along m, so that pixel must show marker m.
TEST_F(ShowcaseOrientation, EveryMarkerComesBackThroughTheReflectorWithEveryMethod) {
    ASSERT_TRUE(s_renderer);
    ShowcaseRenderer& r = *s_renderer;
    struct Case { const char* name; std::function<bool()> generate; Method method; ParaboloidLookup lookup; };
    std::vector<Case> cases = {
        {"paraboloid (article)", [&] { return r.generateParaboloid(ParaboloidGeneration::Seed); }, Method::Paraboloid, ParaboloidLookup::Seed},
        {"paraboloid seamless", [&] { return r.generateParaboloid(ParaboloidGeneration::Seamless); }, Method::Paraboloid, ParaboloidLookup::Seamless},
        {"paraboloid subdivided", [&] { return r.generateParaboloid(ParaboloidGeneration::Subdivided); }, Method::Paraboloid, ParaboloidLookup::Seamless},
        {"paraboloid atlas", [&] { return r.generateParaboloid(ParaboloidGeneration::Atlas); }, Method::Paraboloid, ParaboloidLookup::Atlas},
        {"cube six-pass", [&] { return r.generateCube(CubeGeneration::SixPass); }, Method::Cube, ParaboloidLookup::Seed},
        {"cube layered", [&] { return r.generateCube(CubeGeneration::Layered); }, Method::Cube, ParaboloidLookup::Seed},
        {"sphere", [&] { return r.generateSphere(); }, Method::Sphere, ParaboloidLookup::Seed},
    };
    for (const auto& m : orientationMarkers()) {
        glm::vec3 eye = m.direction * 4.0f;
        glm::vec3 up = std::abs(m.direction.y) > 0.9f ? glm::vec3(0, 0, 1) : glm::vec3(0, 1, 0);
        r.setCamera(lookAt(eye, glm::vec3(0.0f), up), perspectiveD3D(0.7f, 1.0f, 0.05f, 200.0f), eye);
        for (const Case& c : cases) {
            ASSERT_TRUE(c.generate()) << c.name << "\n" << formatGcc(r.takeDiagnostics());
            ASSERT_TRUE(r.drawFrame(c.method, c.lookup)) << c.name << "\n" << formatGcc(r.takeDiagnostics());
            Image frame = r.frameImage();
            EXPECT_EQ(classify(frame, 48, 48), m.name) << c.name << ": looking from " << m.name;
        }
    }
}

}  // namespace
}  // namespace fxrt::showcase
