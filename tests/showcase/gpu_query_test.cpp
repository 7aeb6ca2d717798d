// gl::GpuQuery on the showcase's generations: the pipeline statistics must count the work
// a generation is known to do (every triangle of the environment reaches the clipper in
// each of the two passes; the plain passes run no geometry shader, the subdividing ones
// emit at least one primitive per triangle they keep; the sky fills both discs), and the
// GPU clock must advance. These are the counters the benchmark's culling analysis reads.
#include "fxrt/gl/gpu_query.h"
#include "fxrt/scene/primitives.h"
#include "showcase_fixture.h"

namespace fxrt::showcase {
namespace {

constexpr uint32_t kN = 256;

TEST(ShowcaseGpuQuery, PipelineStatisticsCountTheGenerationsWork) {
    auto r = testing::makeRenderer(false, kN, kN / 2, 64, 64);
    ASSERT_TRUE(r);
    MeshData sky = makeDirectionSphere(50.0f, 16, 8);
    const uint64_t triangles = triangleCount(sky);
    testing::useEnvironmentSphere(*r, sky);
    r->setReflectorWorld(testing::tiltedReflector());
    gl::GpuQuery q(r->device());
    ASSERT_TRUE(q.hasStatistics()) << "Mesa's llvmpipe offers GL_ARB_pipeline_statistics_query";

    ASSERT_TRUE(r->generateParaboloid(ParaboloidGeneration::Seamless)) << formatGcc(r->takeDiagnostics());  // warm-up
    q.begin();
    ASSERT_TRUE(r->generateParaboloid(ParaboloidGeneration::Seamless));
    q.end();
    gl::GpuQueryResult plain = q.read();
    EXPECT_GT(plain.elapsedNs, 0u);
    EXPECT_EQ(plain.statistics.clippingInput, 2 * triangles) << "every triangle, in both passes";
    EXPECT_EQ(plain.statistics.primitivesSubmitted, 2 * triangles);
    EXPECT_EQ(plain.statistics.geometryShaderPrimitives, 0u) << "the plain passes have no geometry shader";
    EXPECT_GE(plain.statistics.vertexShaderInvocations, 2 * uint64_t(sky.vertexCount()) * 9 / 10);
    EXPECT_LE(plain.statistics.vertexShaderInvocations, 6 * triangles);
    // The sky covers both discs: at least pi/4 N^2 fragments a map.
    EXPECT_GE(plain.statistics.fragmentShaderInvocations, uint64_t(2 * 0.785 * kN * kN));

    q.begin();
    ASSERT_TRUE(r->generateParaboloid(ParaboloidGeneration::Subdivided)) << formatGcc(r->takeDiagnostics());
    q.end();
    gl::GpuQueryResult sub = q.read();
    EXPECT_EQ(sub.statistics.geometryShaderInvocations, 2 * triangles);
    EXPECT_GT(sub.statistics.geometryShaderPrimitives, triangles) << "16x8 sky triangles split at the rim";
    EXPECT_EQ(sub.statistics.clippingInput, sub.statistics.geometryShaderPrimitives);
    EXPECT_GE(sub.statistics.fragmentShaderInvocations, uint64_t(2 * 0.785 * kN * kN));
}

}  // namespace
}  // namespace fxrt::showcase
