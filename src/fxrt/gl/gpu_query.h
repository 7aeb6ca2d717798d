// fxrt gl: GPU-side measurement of a stretch of GL work — elapsed GPU time
// (GL_TIME_ELAPSED) and, where the driver has GL_ARB_pipeline_statistics_query (Mesa's
// llvmpipe does; GL 4.6 made it core), how many vertices, primitives and fragments each
// pipeline stage saw.
//
// Owned by the GL layer so hosts (the showcase, its benchmark) never call gl* themselves.
// One GpuQuery measures one interval at a time: begin(), the draws, end(), then read()
// waits for the results. GL allows one active query per target, so intervals of two
// GpuQuery objects must not overlap.
#pragma once

#include <array>
#include <cstdint>

#include "fxrt/gl/gl_object.h"

namespace fxrt::gl {

class Device;

struct PipelineStatistics {
    uint64_t verticesSubmitted = 0;     // GL_VERTICES_SUBMITTED: vertices fetched
    uint64_t primitivesSubmitted = 0;   // GL_PRIMITIVES_SUBMITTED
    uint64_t vertexShaderInvocations = 0;
    uint64_t geometryShaderInvocations = 0;
    uint64_t geometryShaderPrimitives = 0;  // primitives the geometry shaders emitted
    uint64_t clippingInput = 0;         // primitives that reached the clipper
    uint64_t clippingOutput = 0;        // primitives that left it (clipped pieces counted)
    uint64_t fragmentShaderInvocations = 0;
};

struct GpuQueryResult {
    uint64_t elapsedNs = 0;  // GL_TIME_ELAPSED
    bool hasStatistics = false;
    PipelineStatistics statistics;
};

class GpuQuery {
public:
    // Creates the query objects (the statistics ones only when the driver offers them).
    explicit GpuQuery(Device& device);
    bool hasStatistics() const { return m_hasStatistics; }
    void begin();
    void end();
    // Waits for the GPU and returns the results of the last begin()/end() interval.
    GpuQueryResult read();

private:
    static constexpr size_t kStatistics = 8;
    Device* m_device;
    bool m_hasStatistics = false;
    Object m_time;
    std::array<Object, kStatistics> m_stats;
};

// Whether the current context lists `name` among GL_EXTENSIONS.
bool deviceHasExtension(Device& device, const char* name);

}  // namespace fxrt::gl
