// Seam: in a uniformly white environment every lookup must be white. The article's border
// black + max() darkens the front/back boundary (bilinear taps into the black border); the
// seam treatment (guard band + hemisphere select) must keep the minimum near the seam at
// 0.99 or above. The test also checks that the metric sees the article's darkening, so a
// broken probe cannot pass by reading white everywhere.
#include "probe_stats.h"
#include "showcase_fixture.h"

namespace fxrt::showcase {
namespace {

class ShowcaseSeam : public ::testing::Test {
protected:
    static void SetUpTestSuite() {
        s_renderer = testing::makeRenderer(false, 512, 256, 64, 64).release();
        if (!s_renderer) return;
        testing::useEnvironmentSphere(*s_renderer, makeUvSphere({50.0f, 256, 128, glm::vec4(1.0f), true}));
        s_renderer->setReflectorWorld(testing::tiltedReflector());
    }
    static void TearDownTestSuite() {
        delete s_renderer;
        s_renderer = nullptr;
    }
    SeamReport measure(ParaboloidGeneration g, ParaboloidLookup lookup) {
        EXPECT_TRUE(s_renderer->generateParaboloid(g)) << formatGcc(s_renderer->takeDiagnostics());
        ProbeImage p = s_renderer->probe(Method::Paraboloid, lookup, ProbeKind::Luminance, 1024, 2048);
        EXPECT_EQ(p.rgba.size(), 1024u * 2048u * 4u) << formatGcc(s_renderer->takeDiagnostics());
        return seamReport(p.rgba, p.width, p.height);
    }
    static ShowcaseRenderer* s_renderer;
};
ShowcaseRenderer* ShowcaseSeam::s_renderer = nullptr;

TEST_F(ShowcaseSeam, ArticleLookupDarkensTheSeamAndTheMetricSeesIt) {
    ASSERT_TRUE(s_renderer);
    SeamReport s = measure(ParaboloidGeneration::Seed, ParaboloidLookup::Seed);
    EXPECT_LT(s.minNearSeam, 0.9) << "the article's border-black + max() should darken the seam";
    EXPECT_GT(s.stepAcrossSeam, s.stepElsewhere) << "a dark seam is a step across the boundary";
}

TEST_F(ShowcaseSeam, SeamTreatmentKeepsTheSeamWhite) {
    ASSERT_TRUE(s_renderer);
    for (auto [g, lookup, name] : {std::tuple{ParaboloidGeneration::Seamless, ParaboloidLookup::Seamless, "guard band"},
                                   std::tuple{ParaboloidGeneration::Subdivided, ParaboloidLookup::Seamless, "subdivided"},
                                   std::tuple{ParaboloidGeneration::Selective, ParaboloidLookup::Seamless, "selective"},
                                   std::tuple{ParaboloidGeneration::Chunked, ParaboloidLookup::Seamless, "chunked selective"},
                                   std::tuple{ParaboloidGeneration::Clipped, ParaboloidLookup::Seamless, "clipper-cut guard band"},
                                   std::tuple{ParaboloidGeneration::Atlas, ParaboloidLookup::Atlas, "atlas"}}) {
        SeamReport s = measure(g, lookup);
        EXPECT_GE(s.minNearSeam, 0.99) << name << ": min luminance within |z| < 0.002 of the seam";
        EXPECT_GE(s.meanNearSeam, 0.995) << name;
    }
}

}  // namespace
}  // namespace fxrt::showcase
