// fxrt scene: meshes from files, for `fxrt render --mesh`, test manifests and the browser.
//
// glTF 2.0 (.gltf with its .bin, or .glb; through Debian's libtinygltf) and Wavefront OBJ
// (through libtinyobjloader): positions, normals, UVs, vertex colours, tangents (generated,
// scene/tangent_frame.h, when the file has none) and 32-bit indices, as the MeshData streams
// the runtime binds by semantic (POSITION0, NORMAL0, TEXCOORD0, COLOR0, TANGENT0,
// BINORMAL0). glTF nodes' transforms are applied; every triangle primitive of the default
// scene goes into one mesh. Both formats wind front faces counter-clockwise: the index order
// is reversed so that a loaded mesh is wound as Direct3D content is, like the built-ins. OBJ's
// v runs bottom-up; it is flipped to D3D's top-down.
//
// Files a glTF names (buffers, images) must lie inside `sandbox` (core/path_sandbox.h) and
// every file is size-checked before it is read; .mtl files are never read. Problems are
// diagnostics at the file, never a crash.
#pragma once

#include <cstdint>
#include <optional>
#include <string>

#include <glm/glm.hpp>

#include "fxrt/core/diagnostic.h"
#include "fxrt/core/path_sandbox.h"
#include "fxrt/scene/mesh_data.h"

namespace fxrt {

struct MeshFileLimits {
    uint64_t maxFileBytes = 256ull << 20;  // each file read (the mesh, each glTF buffer)
    uint32_t maxVertices = 16u << 20;
    uint32_t maxIndices = 48u << 20;
};

struct MeshFileResult {
    std::optional<MeshData> mesh;
    // The bounding sphere of the positions, for framing the mesh.
    glm::vec3 center{0.0f};
    float radius = 0.0f;
    Diagnostics diagnostics;
};

MeshFileResult loadMeshFile(const std::string& path, const PathSandbox* sandbox = nullptr, const MeshFileLimits& limits = {});

}  // namespace fxrt
