// Angular error without an eye: the environment's colour is its own direction
// (fxrt::makeDirectionSphere), maps are float, and the probe measures, per looked-up
// direction, the angle between the direction it asked for and the one it got back.
// Targets (the showcase brief): the improved generation at a coarse 16x8 environment keeps
// the rim band's p99 within one rim texel (2/N rad) with no holes in the whole disc; a fine 256x128
// environment does so with the plain generation too; the article's generation at 16x8
// does not (the straight-edge artefact), which the test also checks so the metric is
// known to discriminate.
#include "fxrt/scene/environment_mapping.h"
#include "probe_stats.h"
#include "showcase_fixture.h"

namespace fxrt::showcase {
namespace {

constexpr uint32_t kN = 512, kM = 256;

class ShowcaseAngularError : public ::testing::Test {
protected:
    static void SetUpTestSuite() {
        s_renderer = testing::makeRenderer(true, kN, kM, 64, 64).release();
        if (s_renderer) s_renderer->setReflectorWorld(testing::tiltedReflector());
    }
    static void TearDownTestSuite() {
        delete s_renderer;
        s_renderer = nullptr;
    }
    ErrorReport measure(uint32_t slices, uint32_t stacks, const std::function<bool()>& generate, Method method,
                        ParaboloidLookup lookup) {
        testing::useEnvironmentSphere(*s_renderer, makeDirectionSphere(50.0f, slices, stacks));
        s_renderer->setReflectorWorld(testing::tiltedReflector());
        EXPECT_TRUE(generate()) << formatGcc(s_renderer->takeDiagnostics());
        ProbeImage p = s_renderer->probe(method, lookup, ProbeKind::Error, 1024, 1024);
        EXPECT_EQ(p.rgba.size(), 1024u * 1024u * 4u) << formatGcc(s_renderer->takeDiagnostics());
        return errorReport(p.rgba, p.width, p.height);
    }
    // The same on the mixed scene (useMixedDirectionEnvironment, showcase_renderer.h) for `reflector`.
    ErrorReport measureMixed(const glm::mat4& reflector, ParaboloidGeneration generation, uint32_t skySlices = 16,
                             uint32_t skyStacks = 8) {
        useMixedDirectionEnvironment(*s_renderer, reflector, skySlices, skyStacks);
        EXPECT_TRUE(s_renderer->generateParaboloid(generation)) << formatGcc(s_renderer->takeDiagnostics());
        ProbeImage p = s_renderer->probe(Method::Paraboloid, ParaboloidLookup::Seamless, ProbeKind::Error, 1024, 1024);
        EXPECT_EQ(p.rgba.size(), 1024u * 1024u * 4u) << formatGcc(s_renderer->takeDiagnostics());
        return errorReport(p.rgba, p.width, p.height);
    }
    static ShowcaseRenderer* s_renderer;
};
ShowcaseRenderer* ShowcaseAngularError::s_renderer = nullptr;

const double kRimTexel = paraboloidRimTexelAngle(kN);

TEST_F(ShowcaseAngularError, ArticleGenerationAtCoarseTessellationBreaksTheRimBound) {
    ASSERT_TRUE(s_renderer);
    ShowcaseRenderer& r = *s_renderer;
    ErrorReport e = measure(16, 8, [&] { return r.generateParaboloid(ParaboloidGeneration::Seamless); }, Method::Paraboloid,
                            ParaboloidLookup::Seamless);
    EXPECT_GT(e.rim.p99, kRimTexel) << "straight edges at 16x8 should bow past one rim texel: " << formatStats(e.rim);
}

TEST_F(ShowcaseAngularError, SubdividedGenerationAtCoarseTessellationStaysWithinOneRimTexel) {
    ASSERT_TRUE(s_renderer);
    ShowcaseRenderer& r = *s_renderer;
    ErrorReport e = measure(16, 8, [&] { return r.generateParaboloid(ParaboloidGeneration::Subdivided); }, Method::Paraboloid,
                            ParaboloidLookup::Seamless);
    EXPECT_LE(e.rim.p99, kRimTexel) << "rim band: " << formatStats(e.rim);
    EXPECT_LE(e.centre.p99, paraboloidCentreTexelAngle(kN)) << "centre band: " << formatStats(e.centre);
}

// No holes anywhere in either disc: every lookup reads only written texels. Neighbouring
// triangles split at different levels must still share their edges' points exactly (a
// T-junction leaves pinholes that a bilinear tap blends in); several orientations, since
// where a crack opens depends on how the triangles land in the maps.
TEST_F(ShowcaseAngularError, SubdividedGenerationLeavesNoHolesInTheWholeDisc) {
    ASSERT_TRUE(s_renderer);
    ShowcaseRenderer& r = *s_renderer;
    const glm::mat4 orientations[] = {testing::tiltedReflector(), glm::mat4(1.0f),
                                      composeTransform(glm::vec3(0.0f), glm::vec3(-0.7f, 0.2f, 0.5f), 2.3f, 1.0f)};
    for (const glm::mat4& reflector : orientations) {
        ErrorReport e = measure(16, 8, [&] {
            r.setReflectorWorld(reflector);
            return r.generateParaboloid(ParaboloidGeneration::Subdivided);
        }, Method::Paraboloid, ParaboloidLookup::Seamless);
        EXPECT_EQ(e.all.emptyTouched(), 0u) << "all directions: " << formatStats(e.all);
    }
}

// The same measure finds the holes the article's plain generation leaves at 16x8, so a
// count of 0 above means something.
TEST_F(ShowcaseAngularError, HoleCountSeesThePlainGenerationsRimHoles) {
    ASSERT_TRUE(s_renderer);
    ShowcaseRenderer& r = *s_renderer;
    ErrorReport e = measure(16, 8, [&] { return r.generateParaboloid(ParaboloidGeneration::Seamless); }, Method::Paraboloid,
                            ParaboloidLookup::Seamless);
    EXPECT_GT(e.all.emptyTouched(), 0u) << "all directions: " << formatStats(e.all);
}

TEST_F(ShowcaseAngularError, PlainGenerationAtFineTessellationStaysWithinOneRimTexel) {
    ASSERT_TRUE(s_renderer);
    ShowcaseRenderer& r = *s_renderer;
    ErrorReport e = measure(256, 128, [&] { return r.generateParaboloid(ParaboloidGeneration::Seamless); }, Method::Paraboloid,
                            ParaboloidLookup::Seamless);
    EXPECT_LE(e.rim.p99, kRimTexel) << "rim band: " << formatStats(e.rim);
    EXPECT_EQ(e.all.holes, 0u) << formatStats(e.all);
}

TEST_F(ShowcaseAngularError, CubeMapStaysWithinOneFaceTexel) {
    ASSERT_TRUE(s_renderer);
    ShowcaseRenderer& r = *s_renderer;
    ErrorReport e = measure(16, 8, [&] { return r.generateCube(CubeGeneration::SixPass); }, Method::Cube, ParaboloidLookup::Seed);
    EXPECT_LE(e.all.p99, cubeCentreTexelAngle(kM)) << formatStats(e.all);
    EXPECT_EQ(e.all.holes, 0u) << formatStats(e.all);
}

// Selective subdivision on a scene of both kinds of draw: the coarse 16x8 sky (it encloses
// the centre: subdivided) and small spheres on both rims and near both centres (their
// edges bow far below a texel: plain). The rim and centre bounds and the no-hole count of
// the full subdivision must hold, in three orientations; holes would also show any crack
// where a plain and a subdivided draw meet (they share no edges: separate meshes).
TEST_F(ShowcaseAngularError, SelectiveSubdivisionOnAMixedSceneKeepsTheRimBoundAndLeavesNoHoles) {
    ASSERT_TRUE(s_renderer);
    ShowcaseRenderer& r = *s_renderer;
    const glm::mat4 orientations[] = {testing::tiltedReflector(), glm::mat4(1.0f),
                                      composeTransform(glm::vec3(0.0f), glm::vec3(-0.7f, 0.2f, 0.5f), 2.3f, 1.0f)};
    for (const glm::mat4& reflector : orientations) {
        ErrorReport e = measureMixed(reflector, ParaboloidGeneration::Selective);
        EXPECT_EQ(r.lastSubdividedDrawCount(), 2u) << "the sky, once a map";
        EXPECT_EQ(r.lastDrawCount(), 2u * r.scene().environment.size()) << "every object into both maps (no host culling)";
        EXPECT_LE(e.rim.p99, kRimTexel) << "rim band: " << formatStats(e.rim);
        EXPECT_LE(e.centre.p99, paraboloidCentreTexelAngle(kN)) << "centre band: " << formatStats(e.centre);
        EXPECT_EQ(e.all.emptyTouched(), 0u) << "all directions: " << formatStats(e.all);
    }
}

// The mixed scene drawn wholly by the plain pass breaks the rim bound and leaves holes, so
// the selective generation's figures above come from its subdivided draws.
TEST_F(ShowcaseAngularError, MixedSceneWithoutSubdivisionBreaksTheRimBound) {
    ASSERT_TRUE(s_renderer);
    ErrorReport e = measureMixed(testing::tiltedReflector(), ParaboloidGeneration::Seamless);
    EXPECT_GT(e.rim.p99, kRimTexel) << "rim band: " << formatStats(e.rim);
    EXPECT_GT(e.all.emptyTouched(), 0u) << formatStats(e.all);
}

// Host culling with the selective generation: objects wholly behind a hemisphere are
// skipped in that map, and the bounds still hold.
TEST_F(ShowcaseAngularError, SelectiveSubdivisionWithHostCullingKeepsTheRimBound) {
    ASSERT_TRUE(s_renderer);
    ShowcaseRenderer& r = *s_renderer;
    r.setHostCulling(true);
    r.setFrontToBack(true);
    ErrorReport e = measureMixed(testing::tiltedReflector(), ParaboloidGeneration::Selective);
    const uint32_t draws = r.lastDrawCount();
    r.setHostCulling(false);
    r.setFrontToBack(false);
    EXPECT_LT(draws, 2u * r.scene().environment.size()) << "the centre spheres are behind the other map";
    EXPECT_LE(e.rim.p99, kRimTexel) << "rim band: " << formatStats(e.rim);
    EXPECT_EQ(e.all.emptyTouched(), 0u) << formatStats(e.all);
}

// Chunked selective subdivision on the mixed scene: the sky is split into chunks, those
// that reach a rim band take the subdividing pass and the rest the plain one. At 16x8 every
// chunk of the coarse sky needs subdivision (subdivided chunks meet subdivided chunks); at
// 48x24 the chunks near the map centres are drawn plainly, so plain and subdivided chunks
// share edges. A T-junction where they meet would leave holes (the negative control below
// shows that it does); the rim and centre bounds must hold too. Chunks of 16 and 128
// triangles, three orientations at 16x8, with and without host culling and front-to-back.
TEST_F(ShowcaseAngularError, ChunkedSelectiveSubdivisionKeepsTheRimBoundAndLeavesNoHolesAtChunkBorders) {
    ASSERT_TRUE(s_renderer);
    ShowcaseRenderer& r = *s_renderer;
    const glm::mat4 orientations[] = {testing::tiltedReflector(), glm::mat4(1.0f),
                                      composeTransform(glm::vec3(0.0f), glm::vec3(-0.7f, 0.2f, 0.5f), 2.3f, 1.0f)};
    for (uint32_t slices : {16u, 48u})
        for (uint32_t chunk : {16u, 128u})
            for (bool cull : {false, true})
                for (const glm::mat4& reflector : orientations) {
                    if (slices != 16u && &reflector != &orientations[0]) continue;
                    r.setChunkTriangles(chunk);
                    r.setHostCulling(cull);
                    r.setFrontToBack(cull);
                    ErrorReport e = measureMixed(reflector, ParaboloidGeneration::Chunked, slices, slices / 2);
                    const uint32_t draws = r.lastDrawCount(), subdivided = r.lastSubdividedDrawCount();
                    r.setHostCulling(false);
                    r.setFrontToBack(false);
                    SCOPED_TRACE("sky " + std::to_string(slices) + " x " + std::to_string(slices / 2) + ", chunks of " +
                                 std::to_string(chunk) + (cull ? ", host culling" : ""));
                    const uint32_t smallSpheres = 2u * uint32_t(r.scene().environment.size() - 1);
                    EXPECT_GT(subdivided, 0u);
                    if (!cull) EXPECT_GT(draws, smallSpheres + 2u) << "the sky drawn in chunks";
                    if (slices == 48u && !cull) EXPECT_LT(subdivided, draws - smallSpheres) << "some sky chunks drawn plainly";
                    EXPECT_LE(e.rim.p99, kRimTexel) << "rim band: " << formatStats(e.rim);
                    EXPECT_LE(e.centre.p99, paraboloidCentreTexelAngle(kN)) << "centre band: " << formatStats(e.centre);
                    EXPECT_EQ(e.all.emptyTouched(), 0u) << "all directions: " << formatStats(e.all);
                }
    r.setChunkTriangles(128);
}

// The negative control of the test above: with a loose host threshold (4 texels: plain
// chunks reach far towards the rim) and a GS that splits every edge that bows at all
// (threshold 0.01), the subdivided chunks split edges that their plain neighbours draw
// straight, and the T-junctions leave holes; with the GS's threshold equal to the host's
// (the chunked generation as shipped) the same scene has none.
TEST_F(ShowcaseAngularError, ChunkBordersCrackWhenTheShaderSplitsEdgesThatPlainChunksDrawStraight) {
    ASSERT_TRUE(s_renderer);
    ShowcaseRenderer& r = *s_renderer;
    r.setChunkTriangles(16);
    r.setSubdivisionBowTexels(4.0f);
    r.setShaderBowTexels(0.01f);
    ErrorReport cracked = measureMixed(testing::tiltedReflector(), ParaboloidGeneration::Chunked, 32, 16);
    r.setShaderBowTexels(0.0f);
    ErrorReport agreed = measureMixed(testing::tiltedReflector(), ParaboloidGeneration::Chunked, 32, 16);
    r.setSubdivisionBowTexels(0.25f);
    r.setChunkTriangles(128);
    EXPECT_GT(cracked.all.emptyTouched(), 0u) << formatStats(cracked.all);
    EXPECT_EQ(agreed.all.emptyTouched(), 0u) << formatStats(agreed.all);
}

}  // namespace
}  // namespace fxrt::showcase
