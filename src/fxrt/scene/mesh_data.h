// fxrt scene: geometry as plain data, with vertex streams named by HLSL semantic.
//
// The GL runtime binds a pass's vertex inputs (reflected with their semantics) to the
// streams of a MeshData by semantic; a semantic the pass needs and the mesh lacks is a
// diagnostic. Meshes are built by scene/ (sphere, cube, plane, the sample scene) and by
// hosts; nothing here touches GL.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace fxrt {

enum class PrimitiveTopology : uint8_t { Triangles, Lines, Points, Patches3 };

struct VertexStream {
    std::string semantic;   // normalised: "POSITION0", "NORMAL0", "TEXCOORD0", "TANGENT0", "COLOR0"
    uint32_t components = 3;  // floats per vertex (1..4)
    std::vector<float> data;  // vertexCount * components
};

struct MeshData {
    std::vector<VertexStream> streams;
    std::vector<uint32_t> indices;  // empty: draw vertices in order
    PrimitiveTopology topology = PrimitiveTopology::Triangles;

    uint32_t vertexCount() const {
        return streams.empty() || streams[0].components == 0
                   ? 0 : static_cast<uint32_t>(streams[0].data.size() / streams[0].components);
    }
    const VertexStream* stream(const std::string& semantic) const {
        for (const auto& s : streams)
            if (s.semantic == semantic) return &s;
        return nullptr;
    }
};

}  // namespace fxrt
