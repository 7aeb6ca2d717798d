#include "fxrt/gl/mesh.h"

#include <cctype>

#include "fxrt/gl/device.h"
#include "fxrt/model/semantics.h"

namespace fxrt::gl {

Mesh Mesh::create(Device& device, const MeshData& data) {
    const Functions& gl = device.functions();
    Mesh m;
    m.m_device = &device;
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
