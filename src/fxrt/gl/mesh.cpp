#include "fxrt/gl/mesh.h"

#include <unordered_map>

#include <algorithm>
#include <cctype>
#include <climits>
#include <cmath>
#include <cstdint>

#include "fxrt/gl/device.h"
#include "fxrt/model/semantics.h"

namespace fxrt::gl {

Mesh Mesh::create(Device& device, const MeshData& data, glm::uvec2 texelGrid) {
    const Functions& gl = device.functions();
    Mesh m;
    m.m_device = &device;
    m.m_texelGrid = texelGrid;
    m.m_topology = data.topology;
    m.m_vertexCount = data.vertexCount();
    for (const auto& s : data.streams) {
        Stream stream;
        stream.semantic = streamSemantic(s.semantic);
        stream.components = s.components;
        stream.buffer = device.createBuffer();
        gl.NamedBufferStorage(stream.buffer.name(), GLsizeiptr(s.data.size() * sizeof(float)),
                              s.data.empty() ? nullptr : s.data.data(), 0);
        m.m_streams.push_back(std::move(stream));
    }
    if (!data.indices.empty()) {
        m.m_indices = device.createBuffer();
        gl.NamedBufferStorage(m.m_indices.name(), GLsizeiptr(data.indices.size() * sizeof(uint32_t)), data.indices.data(), 0);
        m.m_indexCount = uint32_t(data.indices.size());
    }
    return m;
}

bool Mesh::hasStream(const std::string& semantic) const {
    const std::string n = streamSemantic(semantic);
    for (const auto& s : m_streams)
        if (s.semantic == n) return true;
    return false;
}

const Mesh::Stream* Mesh::integerStream(const std::string& semantic, Scalar scalar) const {
    const std::string name = streamSemantic(semantic);
    for (const Stream& s : m_integerStreams)
        if (s.semantic == name && s.scalar == scalar) return &s;
    const Stream* source = nullptr;
    for (const Stream& s : m_streams)
        if (s.semantic == name) source = &s;
    if (!source) return nullptr;
    // Read back once: the mesh keeps no CPU copy, and few passes read integers.
    const Functions& gl = m_device->functions();
    const size_t count = size_t(m_vertexCount) * source->components;
    std::vector<float> values(count);
    if (count) gl.GetNamedBufferSubData(source->buffer.name(), 0, GLsizeiptr(count * sizeof(float)), values.data());
    const bool texels = (m_texelGrid.x || m_texelGrid.y) && name.rfind("TEXCOORD", 0) == 0;
    std::vector<int32_t> converted(count);
    for (size_t i = 0; i < count; ++i) {
        const uint32_t component = uint32_t(i % source->components);
        double v = values[i];
        if (texels && component < 2) v = std::floor(v * double(m_texelGrid[component]));
        else v = std::round(v);
        if (scalar == Scalar::UInt) v = std::max(v, 0.0);
        v = std::clamp(v, double(INT32_MIN), scalar == Scalar::UInt ? double(UINT32_MAX) : double(INT32_MAX));
        converted[i] = scalar == Scalar::UInt ? int32_t(uint32_t(v)) : int32_t(v);
    }
    Stream stream;
    stream.semantic = name;
    stream.components = source->components;
    stream.scalar = scalar;
    stream.buffer = m_device->createBuffer();
    gl.NamedBufferStorage(stream.buffer.name(), GLsizeiptr(count * sizeof(int32_t)), count ? converted.data() : nullptr, 0);
    m_integerStreams.push_back(std::move(stream));
    return &m_integerStreams.back();
}

const Mesh::Adjacency* Mesh::adjacency() const {
    if (m_adjacency) return &*m_adjacency;
    if (m_topology != PrimitiveTopology::Triangles) return nullptr;
    const Functions& gl = m_device->functions();
    std::vector<uint32_t> indices(m_indexCount ? m_indexCount : m_vertexCount);
    if (m_indexCount) gl.GetNamedBufferSubData(m_indices.name(), 0, GLsizeiptr(indices.size() * sizeof(uint32_t)), indices.data());
    else
        for (uint32_t i = 0; i < m_vertexCount; ++i) indices[i] = i;
    const size_t triangles = indices.size() / 3;
    // Each directed edge (a, b) to the vertex opposite it in its triangle; a neighbour across
    // the edge holds it the other way round, (b, a).
    std::unordered_map<uint64_t, uint32_t> opposite;
    opposite.reserve(triangles * 3);
    auto key = [](uint32_t a, uint32_t b) { return (uint64_t(a) << 32) | b; };
    for (size_t t = 0; t < triangles; ++t) {
        const uint32_t* v = &indices[t * 3];
        for (int e = 0; e < 3; ++e) opposite.emplace(key(v[e], v[(e + 1) % 3]), v[(e + 2) % 3]);
    }
    std::vector<uint32_t> out;
    out.reserve(triangles * 6);
    for (size_t t = 0; t < triangles; ++t) {
        const uint32_t* v = &indices[t * 3];
        for (int e = 0; e < 3; ++e) {
            const uint32_t a = v[e], b = v[(e + 1) % 3];
            const auto across = opposite.find(key(b, a));
            out.push_back(a);
            out.push_back(across != opposite.end() ? across->second : v[(e + 2) % 3]);
        }
    }
    Adjacency adjacency;
    adjacency.buffer = m_device->createBuffer();
    adjacency.indexCount = uint32_t(out.size());
    gl.NamedBufferStorage(adjacency.buffer.name(), GLsizeiptr(out.size() * sizeof(uint32_t)), out.empty() ? nullptr : out.data(), 0);
    m_adjacency = std::move(adjacency);
    return &*m_adjacency;
}

const Mesh::VertexArray* Mesh::cachedVertexArray(uint32_t layoutId) const {
    for (const auto& v : m_vaos)
        if (v.layout == layoutId) return &v.bound;
    return nullptr;
}

const Mesh::VertexArray& Mesh::cacheVertexArray(uint32_t layoutId, Object vao, std::vector<ConstantAttribute> constants) const {
    const uint32_t name = vao.name();
    m_vaos.push_back({layoutId, std::move(vao), VertexArray{name, std::move(constants)}});
    return m_vaos.back().bound;
}

}  // namespace fxrt::gl
