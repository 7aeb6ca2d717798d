#include "fxrt/gl/gpu_query.h"

#include <cstring>

#include "fxrt/gl/device.h"

namespace fxrt::gl {

namespace {

// glcorearb.h's GL 4.6 names; the ARB extension's _ARB enums have the same values.
constexpr GLenum kStatisticTargets[] = {
    GL_VERTICES_SUBMITTED,          GL_PRIMITIVES_SUBMITTED,  GL_VERTEX_SHADER_INVOCATIONS,
    GL_GEOMETRY_SHADER_INVOCATIONS, GL_GEOMETRY_SHADER_PRIMITIVES_EMITTED, GL_CLIPPING_INPUT_PRIMITIVES,
    GL_CLIPPING_OUTPUT_PRIMITIVES,  GL_FRAGMENT_SHADER_INVOCATIONS};

}  // namespace

bool deviceHasExtension(Device& device, const char* name) {
    const Functions& gl = device.functions();
    GLint count = 0;
    gl.GetIntegerv(GL_NUM_EXTENSIONS, &count);
    for (GLint i = 0; i < count; ++i)
        if (const auto* e = reinterpret_cast<const char*>(gl.GetStringi(GL_EXTENSIONS, GLuint(i))); e && !std::strcmp(e, name))
            return true;
    return false;
}

GpuQuery::GpuQuery(Device& device) : m_device(&device) {
    m_time = device.createQuery();
    GLint major = 0, minor = 0;
    device.functions().GetIntegerv(GL_MAJOR_VERSION, &major);
    device.functions().GetIntegerv(GL_MINOR_VERSION, &minor);
    m_hasStatistics = major * 10 + minor >= 46 || deviceHasExtension(device, "GL_ARB_pipeline_statistics_query");
    if (m_hasStatistics)
        for (size_t i = 0; i < kStatistics; ++i) m_stats[i] = device.createQuery();
}

void GpuQuery::begin() {
    const Functions& gl = m_device->functions();
    gl.BeginQuery(GL_TIME_ELAPSED, m_time.name());
    if (m_hasStatistics)
        for (size_t i = 0; i < kStatistics; ++i) gl.BeginQuery(kStatisticTargets[i], m_stats[i].name());
}

void GpuQuery::end() {
    const Functions& gl = m_device->functions();
    gl.EndQuery(GL_TIME_ELAPSED);
    if (m_hasStatistics)
        for (size_t i = 0; i < kStatistics; ++i) gl.EndQuery(kStatisticTargets[i]);
}

GpuQueryResult GpuQuery::read() {
    const Functions& gl = m_device->functions();
    GpuQueryResult r;
    GLuint64 v = 0;
    gl.GetQueryObjectui64v(m_time.name(), GL_QUERY_RESULT, &v);  // waits for the GPU
    r.elapsedNs = v;
    r.hasStatistics = m_hasStatistics;
    if (m_hasStatistics) {
        uint64_t* out[kStatistics] = {&r.statistics.verticesSubmitted,        &r.statistics.primitivesSubmitted,
                                      &r.statistics.vertexShaderInvocations,  &r.statistics.geometryShaderInvocations,
                                      &r.statistics.geometryShaderPrimitives, &r.statistics.clippingInput,
                                      &r.statistics.clippingOutput,           &r.statistics.fragmentShaderInvocations};
        for (size_t i = 0; i < kStatistics; ++i) {
            v = 0;
            gl.GetQueryObjectui64v(m_stats[i].name(), GL_QUERY_RESULT, &v);
            *out[i] = v;
        }
    }
    return r;
}

}  // namespace fxrt::gl
