// fxrt gl: MeshData uploaded to GL buffers, drawn by passes that bind its streams by
// semantic.
//
// One buffer per vertex stream plus an index buffer. The vertex array for a pass's input
// layout is built on first draw and cached per layout (Device::internLayout), so a mesh
// drawn by many passes binds in one call. Pass::draw reports a semantic the pass needs and
// the mesh lacks as a Diagnostic naming it.
//
// The streams hold floats. An int/uint vertex input reads an integer copy of its stream
// (integerStream), made the first time one is bound: GL leaves a float stream read into an
// integer input undefined (llvmpipe hands over the float's bits: 0.5f reads 1056964608).
#pragma once

#include <cstdint>
#include <list>
#include <optional>
#include <string>
#include <vector>

#include <glm/vec2.hpp>

#include "fxrt/gl/gl_object.h"
#include "fxrt/scene/mesh_data.h"

namespace fxrt::gl {

class Device;

class Mesh {
public:
    // `texelGrid` (non-zero on the host's full-screen quads): the integer copies of TEXCOORD
    // streams hold floor(uv * texelGrid), the texel coordinates of a target of that size, as
    // D3D post-processing hosts feed `uint2 tex : TEXTURE0`; elsewhere values are rounded.
    static Mesh create(Device& device, const MeshData& data, glm::uvec2 texelGrid = {0, 0});
    Mesh(Mesh&&) noexcept = default;
    Mesh& operator=(Mesh&&) noexcept = default;

    uint32_t vertexCount() const { return m_vertexCount; }
    uint32_t indexCount() const { return m_indexCount; }
    PrimitiveTopology topology() const { return m_topology; }
    bool hasStream(const std::string& semantic) const;

    enum class Scalar : uint8_t { Float, Int, UInt };
    struct Stream {
        std::string semantic;
        uint32_t components = 0;
        Object buffer;
        Scalar scalar = Scalar::Float;  // 32 bits per component either way
    };
    const std::vector<Stream>& streams() const { return m_streams; }
    // The float stream `semantic` converted to `scalar` (Int or UInt; negative values clamp
    // to 0 for UInt), built on first use and kept; nullptr when the mesh has no such stream.
    const Stream* integerStream(const std::string& semantic, Scalar scalar) const;
    uint32_t indexBuffer() const { return m_indices.name(); }
    // The triangles with their neighbours, six indices each (GL_TRIANGLES_ADJACENCY: v0, the
    // vertex across edge v0v1, v1, across v1v2, v2, across v2v0), for a geometry shader that
    // takes `triangleadj` input. A neighbour shares the edge's two vertices; an edge without
    // one gets the triangle's own third vertex, as D3DX's adjacency does. Built from the index
    // buffer on first use and kept; nullptr for a mesh that is not a triangle list.
    struct Adjacency {
        Object buffer;
        uint32_t indexCount = 0;
    };
    const Adjacency* adjacency() const;

    // What a vertex input the mesh has no stream for reads: GL's current attribute value,
    // which is context state (not vertex array state), so it is set before each draw.
    struct ConstantAttribute {
        uint32_t location = 0;
        bool integer = false;
        float value[4] = {0, 0, 0, 1};
    };
    struct VertexArray {
        uint32_t vao = 0;
        std::vector<ConstantAttribute> constants;
    };
    // The VAO for an interned layout, or nullptr when not built yet (the runtime builds it).
    const VertexArray* cachedVertexArray(uint32_t layoutId) const;
    const VertexArray& cacheVertexArray(uint32_t layoutId, Object vao, std::vector<ConstantAttribute> constants) const;

private:
    Mesh() = default;
    Device* m_device = nullptr;
    std::vector<Stream> m_streams;
    mutable std::list<Stream> m_integerStreams;  // a list: integerStream's pointers stay valid
    mutable std::optional<Adjacency> m_adjacency;
    glm::uvec2 m_texelGrid{0, 0};
    Object m_indices;
    uint32_t m_vertexCount = 0, m_indexCount = 0;
    PrimitiveTopology m_topology = PrimitiveTopology::Triangles;
    struct CachedVao { uint32_t layout; Object vao; VertexArray bound; };
    mutable std::vector<CachedVao> m_vaos;
};

}  // namespace fxrt::gl
