#include "fxrt/scene/mesh_file.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/quaternion.hpp>
#include <glm/gtc/type_ptr.hpp>
#include <tiny_gltf.h>
#include <tiny_obj_loader.h>

#include "fxrt/scene/tangent_frame.h"

namespace fxrt {
namespace {

namespace fs = std::filesystem;

// Reads a whole regular file after checking its size; "" and an error message otherwise.
bool readLimited(const std::string& path, uint64_t maxBytes, std::string& bytes, std::string& error) {
    std::error_code ec;
    if (!fs::is_regular_file(path, ec)) {
        error = fs::exists(path, ec) ? "is not a regular file" : "does not exist";
        return false;
    }
    const uintmax_t size = fs::file_size(path, ec);
    if (ec) {
        error = "cannot be read";
        return false;
    }
    if (size > maxBytes) {
        error = "is " + std::to_string(size) + " bytes, more than the limit of " + std::to_string(maxBytes);
        return false;
    }
    std::ifstream in(path, std::ios::binary);
    std::ostringstream buffer;
    buffer << in.rdbuf();
    if (!in && !in.eof()) {
        error = "cannot be read";
        return false;
    }
    bytes = buffer.str();
    return true;
}

// What every loader builds: plain vertex arrays, then the MeshData streams.
struct Builder {
    std::vector<glm::vec3> positions, normals;
    std::vector<glm::vec2> uvs;
    std::vector<glm::vec4> colors, tangents;
    std::vector<uint32_t> indices;
    bool anyNormal = false, anyUv = false, anyColor = false, anyTangent = false;

    MeshData take() {
        MeshData mesh;
        const size_t n = positions.size();
        VertexStream p{"POSITION0", 3, {}};
        for (const auto& v : positions) p.data.insert(p.data.end(), {v.x, v.y, v.z});
        mesh.streams.push_back(std::move(p));
        if (!anyNormal) flatNormals();
        VertexStream nrm{"NORMAL0", 3, {}};
        for (const auto& v : normals) nrm.data.insert(nrm.data.end(), {v.x, v.y, v.z});
        mesh.streams.push_back(std::move(nrm));
        VertexStream uv{"TEXCOORD0", 2, {}};
        for (size_t i = 0; i < n; ++i) uv.data.insert(uv.data.end(), {uvs[i].x, uvs[i].y});
        mesh.streams.push_back(std::move(uv));
        VertexStream c{"COLOR0", 4, {}};
        for (size_t i = 0; i < n; ++i) c.data.insert(c.data.end(), {colors[i].r, colors[i].g, colors[i].b, colors[i].a});
        mesh.streams.push_back(std::move(c));
        if (anyTangent) {
            VertexStream t{"TANGENT0", 4, {}};
            for (const auto& v : tangents) t.data.insert(t.data.end(), {v.x, v.y, v.z, v.w});
            mesh.streams.push_back(std::move(t));
        }
        // Counter-clockwise in the file, clockwise (D3D) here.
        for (size_t i = 0; i + 2 < indices.size(); i += 3) std::swap(indices[i + 1], indices[i + 2]);
        mesh.indices = std::move(indices);
        addTangentFrame(mesh);
        return mesh;
    }

    // A file without normals: each vertex gets the area-weighted normal of its triangles
    // (counter-clockwise front faces, as in the file).
    void flatNormals() {
        normals.assign(positions.size(), glm::vec3(0.0f));
        for (size_t i = 0; i + 2 < indices.size(); i += 3) {
            const glm::vec3 a = positions[indices[i]], b = positions[indices[i + 1]], c = positions[indices[i + 2]];
            const glm::vec3 g = glm::cross(b - a, c - a);
            for (size_t k = 0; k < 3; ++k) normals[indices[i + k]] += g;
        }
        for (auto& v : normals) v = glm::length(v) > 0.0f ? glm::normalize(v) : glm::vec3(0, 1, 0);
    }
};

// --- Wavefront OBJ ---------------------------------------------------------------------

bool loadObj(const std::string& path, const MeshFileLimits& limits, Builder& out, Diagnostics& d) {
    std::string text, error;
    if (!readLimited(path, limits.maxFileBytes, text, error)) {
        d.error({path, 0, 0}, "mesh file " + error);
        return false;
    }
    tinyobj::ObjReaderConfig config;
    config.triangulate = true;
    config.vertex_color = true;
    tinyobj::ObjReader reader;
    // From a string with no material text: a hostile .obj cannot make the loader open files.
    if (!reader.ParseFromString(text, "", config)) {
        d.error({path, 1, 1}, "not a Wavefront OBJ mesh: " + (reader.Error().empty() ? std::string("no geometry") : reader.Error()));
        return false;
    }
    const tinyobj::attrib_t& a = reader.GetAttrib();
    const size_t positionCount = a.vertices.size() / 3;
    const bool hasColors = a.colors.size() == a.vertices.size() && !a.colors.empty();
    for (const auto& shape : reader.GetShapes()) {
        const auto& m = shape.mesh;
        for (size_t f = 0, base = 0; f < m.num_face_vertices.size(); base += m.num_face_vertices[f], ++f) {
            if (m.num_face_vertices[f] != 3) continue;  // lines and points are not drawn
            for (size_t k = 0; k < 3; ++k) {
                const tinyobj::index_t idx = m.indices[base + k];
                if (idx.vertex_index < 0 || size_t(idx.vertex_index) >= positionCount) {
                    d.error({path, 0, 0}, "a face refers to a vertex that does not exist");
                    return false;
                }
                if (out.positions.size() >= limits.maxVertices) {
                    d.error({path, 0, 0}, "more than " + std::to_string(limits.maxVertices) + " vertices (limit)");
                    return false;
                }
                const size_t v = size_t(idx.vertex_index);
                out.positions.push_back({a.vertices[3 * v], a.vertices[3 * v + 1], a.vertices[3 * v + 2]});
                if (idx.normal_index >= 0 && size_t(idx.normal_index) * 3 + 2 < a.normals.size()) {
                    const size_t n = size_t(idx.normal_index);
                    out.normals.push_back({a.normals[3 * n], a.normals[3 * n + 1], a.normals[3 * n + 2]});
                    out.anyNormal = true;
                } else {
                    out.normals.push_back(glm::vec3(0.0f));
                }
                if (idx.texcoord_index >= 0 && size_t(idx.texcoord_index) * 2 + 1 < a.texcoords.size()) {
                    const size_t t = size_t(idx.texcoord_index);
                    out.uvs.push_back({a.texcoords[2 * t], 1.0f - a.texcoords[2 * t + 1]});  // OBJ's v is bottom-up
                    out.anyUv = true;
                } else {
                    out.uvs.push_back(glm::vec2(0.0f));
                }
                out.colors.push_back(hasColors ? glm::vec4(a.colors[3 * v], a.colors[3 * v + 1], a.colors[3 * v + 2], 1.0f)
                                               : glm::vec4(1.0f));
                out.indices.push_back(uint32_t(out.positions.size() - 1));
            }
        }
    }
    if (!reader.Warning().empty()) d.warning({path, 0, 0}, "OBJ: " + reader.Warning().substr(0, reader.Warning().find('\n')));
    return true;
}

// --- glTF 2.0 ---------------------------------------------------------------------------

struct GltfFiles {
    const PathSandbox* sandbox;
    const MeshFileLimits* limits;
    std::string refused;  // the first file refused, for the message
};

bool gltfFileExists(const std::string& path, void* user) {
    auto* files = static_cast<GltfFiles*>(user);
    if (files->sandbox && !files->sandbox->allows(path)) {
        if (files->refused.empty()) files->refused = path;
        return false;
    }
    std::error_code ec;
    return fs::is_regular_file(path, ec);
}

std::string gltfExpand(const std::string& path, void*) { return path; }  // no ~ or $VAR expansion

bool gltfRead(std::vector<unsigned char>* out, std::string* err, const std::string& path, void* user) {
    auto* files = static_cast<GltfFiles*>(user);
    if (files->sandbox && !files->sandbox->allows(path)) {
        if (files->refused.empty()) files->refused = path;
        if (err) *err += "'" + path + "' is outside the sandbox root '" + files->sandbox->root() + "'\n";
        return false;
    }
    std::string bytes, error;
    if (!readLimited(path, files->limits->maxFileBytes, bytes, error)) {
        if (err) *err += "'" + path + "' " + error + "\n";
        return false;
    }
    out->assign(bytes.begin(), bytes.end());
    return true;
}

bool gltfWrite(std::string*, const std::string&, const std::vector<unsigned char>&, void*) { return false; }

// Images are the effect's business: skip decoding them.
bool gltfSkipImage(tinygltf::Image*, const int, std::string*, std::string*, int, int, const unsigned char*, int, void*) {
    return true;
}

glm::mat4 nodeMatrix(const tinygltf::Node& node) {
    if (node.matrix.size() == 16) {
        glm::mat4 m;
        for (int i = 0; i < 16; ++i) glm::value_ptr(m)[i] = float(node.matrix[size_t(i)]);
        return m;
    }
    glm::mat4 t(1.0f), r(1.0f), s(1.0f);
    if (node.translation.size() == 3)
        t = glm::translate(glm::mat4(1.0f), glm::vec3(node.translation[0], node.translation[1], node.translation[2]));
    if (node.rotation.size() == 4)
        r = glm::mat4_cast(glm::quat(float(node.rotation[3]), float(node.rotation[0]), float(node.rotation[1]), float(node.rotation[2])));
    if (node.scale.size() == 3) s = glm::scale(glm::mat4(1.0f), glm::vec3(node.scale[0], node.scale[1], node.scale[2]));
    return t * r * s;
}

// Element `i` of an accessor as up to four floats (normalised integers mapped to 0..1).
class AccessorReader {
public:
    AccessorReader(const tinygltf::Model& model, int index) {
        if (index < 0 || size_t(index) >= model.accessors.size()) return;
        const tinygltf::Accessor& a = model.accessors[size_t(index)];
        if (a.bufferView < 0 || size_t(a.bufferView) >= model.bufferViews.size() || a.sparse.isSparse) return;
        const tinygltf::BufferView& view = model.bufferViews[size_t(a.bufferView)];
        if (view.buffer < 0 || size_t(view.buffer) >= model.buffers.size()) return;
        const auto& data = model.buffers[size_t(view.buffer)].data;
        m_components = tinygltf::GetNumComponentsInType(uint32_t(a.type));
        const int componentSize = tinygltf::GetComponentSizeInBytes(uint32_t(a.componentType));
        if (m_components <= 0 || m_components > 4 || componentSize <= 0) return;
        const int stride = a.ByteStride(view);
        if (stride <= 0) return;
        m_type = a.componentType;
        m_normalized = a.normalized;
        m_stride = size_t(stride);
        m_count = a.count;
        m_componentSize = size_t(componentSize);
        const size_t begin = view.byteOffset + a.byteOffset;
        const size_t element = m_componentSize * size_t(m_components);
        // Every element must lie inside the view and the buffer: a file cannot make us read past them.
        if (m_count == 0 || begin > data.size() || view.byteOffset + view.byteLength > data.size() ||
            (m_count - 1) > (SIZE_MAX - element) / m_stride ||
            a.byteOffset + (m_count - 1) * m_stride + element > view.byteLength) {
            m_count = 0;
            return;
        }
        m_data = data.data() + begin;
        m_valid = true;
    }
    bool valid() const { return m_valid; }
    size_t count() const { return m_count; }
    int components() const { return m_components; }
    glm::vec4 get(size_t i, glm::vec4 fallback = glm::vec4(0, 0, 0, 1)) const {
        glm::vec4 v = fallback;
        const unsigned char* p = m_data + i * m_stride;
        for (int c = 0; c < m_components; ++c) v[c] = component(p + size_t(c) * m_componentSize);
        return v;
    }
    uint32_t index(size_t i) const {
        const unsigned char* p = m_data + i * m_stride;
        switch (m_type) {
            case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE: return *p;
            case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: { uint16_t v; std::memcpy(&v, p, 2); return v; }
            case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT: { uint32_t v; std::memcpy(&v, p, 4); return v; }
            default: return UINT32_MAX;
        }
    }

private:
    float component(const unsigned char* p) const {
        switch (m_type) {
            case TINYGLTF_COMPONENT_TYPE_FLOAT: { float v; std::memcpy(&v, p, 4); return std::isfinite(v) ? v : 0.0f; }
            case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE: return m_normalized ? float(*p) / 255.0f : float(*p);
            case TINYGLTF_COMPONENT_TYPE_BYTE: { int8_t v; std::memcpy(&v, p, 1); return m_normalized ? std::max(float(v) / 127.0f, -1.0f) : float(v); }
            case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: { uint16_t v; std::memcpy(&v, p, 2); return m_normalized ? float(v) / 65535.0f : float(v); }
            case TINYGLTF_COMPONENT_TYPE_SHORT: { int16_t v; std::memcpy(&v, p, 2); return m_normalized ? std::max(float(v) / 32767.0f, -1.0f) : float(v); }
            case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT: { uint32_t v; std::memcpy(&v, p, 4); return float(v); }
            default: return 0.0f;
        }
    }
    const unsigned char* m_data = nullptr;
    size_t m_stride = 0, m_count = 0, m_componentSize = 0;
    int m_components = 0, m_type = 0;
    bool m_normalized = false, m_valid = false;
};

bool addPrimitive(const tinygltf::Model& model, const tinygltf::Primitive& prim, const glm::mat4& world,
                  const MeshFileLimits& limits, const std::string& path, Builder& out, Diagnostics& d) {
    if (prim.mode != TINYGLTF_MODE_TRIANGLES && prim.mode != -1) return true;  // lines, points, strips: skipped
    auto attribute = [&](const char* name) {
        auto it = prim.attributes.find(name);
        return AccessorReader(model, it == prim.attributes.end() ? -1 : it->second);
    };
    const AccessorReader position = attribute("POSITION");
    if (!position.valid() || position.components() != 3) {
        d.error({path, 0, 0}, "a primitive has no readable POSITION accessor (float3 in a buffer)");
        return false;
    }
    const AccessorReader normal = attribute("NORMAL"), uv = attribute("TEXCOORD_0"), color = attribute("COLOR_0"),
                         tangent = attribute("TANGENT");
    const size_t n = position.count();
    if (out.positions.size() + n > limits.maxVertices) {
        d.error({path, 0, 0}, "more than " + std::to_string(limits.maxVertices) + " vertices (limit)");
        return false;
    }
    const uint32_t base = uint32_t(out.positions.size());
    const glm::mat3 normalMatrix = glm::transpose(glm::inverse(glm::mat3(world)));
    for (size_t i = 0; i < n; ++i) {
        out.positions.push_back(glm::vec3(world * glm::vec4(glm::vec3(position.get(i)), 1.0f)));
        const bool hasNormal = normal.valid() && normal.count() == n && normal.components() == 3;
        glm::vec3 nv = hasNormal ? normalMatrix * glm::vec3(normal.get(i)) : glm::vec3(0.0f);
        out.normals.push_back(glm::length(nv) > 0.0f ? glm::normalize(nv) : nv);
        out.anyNormal = out.anyNormal || hasNormal;
        out.uvs.push_back(uv.valid() && uv.count() == n ? glm::vec2(uv.get(i)) : glm::vec2(0.0f));
        out.anyUv = out.anyUv || (uv.valid() && uv.count() == n);
        out.colors.push_back(color.valid() && color.count() == n ? color.get(i, glm::vec4(1.0f)) : glm::vec4(1.0f));
        if (tangent.valid() && tangent.count() == n && tangent.components() == 4) {
            const glm::vec4 t = tangent.get(i);
            out.tangents.push_back(glm::vec4(glm::normalize(glm::mat3(world) * glm::vec3(t)), t.w < 0.0f ? -1.0f : 1.0f));
            out.anyTangent = true;
        } else {
            out.tangents.push_back(glm::vec4(0.0f));
        }
    }
    if (prim.indices >= 0) {
        const AccessorReader indices(model, prim.indices);
        if (!indices.valid() || indices.components() != 1) {
            d.error({path, 0, 0}, "a primitive's index accessor cannot be read");
            return false;
        }
        if (out.indices.size() + indices.count() > limits.maxIndices) {
            d.error({path, 0, 0}, "more than " + std::to_string(limits.maxIndices) + " indices (limit)");
            return false;
        }
        for (size_t i = 0; i + 2 < indices.count(); i += 3)
            for (size_t k = 0; k < 3; ++k) {
                const uint32_t v = indices.index(i + k);
                if (v >= n) {
                    d.error({path, 0, 0}, "an index refers to a vertex the primitive does not have");
                    return false;
                }
                out.indices.push_back(base + v);
            }
    } else {
        for (uint32_t i = 0; i + 2 < n; i += 3) out.indices.insert(out.indices.end(), {base + i, base + i + 1, base + i + 2});
    }
    return true;
}

bool loadGltf(const std::string& path, bool binary, const PathSandbox* sandbox, const MeshFileLimits& limits, Builder& out,
              Diagnostics& d) {
    std::string bytes, error;
    if (!readLimited(path, limits.maxFileBytes, bytes, error)) {
        d.error({path, 0, 0}, "mesh file " + error);
        return false;
    }
    if (bytes.size() > UINT32_MAX) {
        d.error({path, 0, 0}, "mesh file is too large");
        return false;
    }
    GltfFiles files{sandbox, &limits, {}};
    tinygltf::TinyGLTF loader;
    tinygltf::FsCallbacks callbacks{};
    callbacks.FileExists = gltfFileExists;
    callbacks.ExpandFilePath = gltfExpand;
    callbacks.ReadWholeFile = gltfRead;
    callbacks.WriteWholeFile = gltfWrite;
    callbacks.user_data = &files;
    loader.SetFsCallbacks(callbacks);
    loader.SetImageLoader(gltfSkipImage, nullptr);
    tinygltf::Model model;
    std::string err, warn;
    const std::string base = PathSandbox::folderOf(PathSandbox::resolved(path));
    const bool ok = binary ? loader.LoadBinaryFromMemory(&model, &err, &warn, reinterpret_cast<const unsigned char*>(bytes.data()),
                                                         unsigned(bytes.size()), base)
                           : loader.LoadASCIIFromString(&model, &err, &warn, bytes.data(), unsigned(bytes.size()), base);
    if (!ok && !files.refused.empty()) {
        d.error({path, 1, 1}, "the glTF names '" + files.refused + "', which is outside the sandbox root '" +
                                  (sandbox ? sandbox->root() : std::string()) + "' (--root DIR or --allow-outside-paths)");
        return false;
    }
    if (!ok) {
        std::string first = err.substr(0, err.find('\n'));
        d.error({path, 1, 1}, "not a glTF 2.0 mesh: " + (first.empty() ? std::string("the loader refused it") : first));
        return false;
    }
    // The default scene's nodes with their transforms; without scenes, every mesh once.
    std::vector<std::pair<int, glm::mat4>> stack;
    const int sceneIndex = model.defaultScene >= 0 ? model.defaultScene : 0;
    if (size_t(sceneIndex) < model.scenes.size()) {
        for (int n : model.scenes[size_t(sceneIndex)].nodes) stack.emplace_back(n, glm::mat4(1.0f));
    } else {
        for (const auto& mesh : model.meshes)
            for (const auto& prim : mesh.primitives)
                if (!addPrimitive(model, prim, glm::mat4(1.0f), limits, path, out, d)) return false;
    }
    size_t visited = 0;
    while (!stack.empty()) {
        auto [index, parent] = stack.back();
        stack.pop_back();
        if (index < 0 || size_t(index) >= model.nodes.size() || ++visited > 100000) {
            d.error({path, 0, 0}, "the node hierarchy refers to nodes that do not exist or loops");
            return false;
        }
        const tinygltf::Node& node = model.nodes[size_t(index)];
        const glm::mat4 world = parent * nodeMatrix(node);
        if (node.mesh >= 0 && size_t(node.mesh) < model.meshes.size())
            for (const auto& prim : model.meshes[size_t(node.mesh)].primitives)
                if (!addPrimitive(model, prim, world, limits, path, out, d)) return false;
        for (int child : node.children) stack.emplace_back(child, world);
    }
    if (!warn.empty()) d.warning({path, 0, 0}, "glTF: " + warn.substr(0, warn.find('\n')));
    return true;
}

}  // namespace

MeshFileResult loadMeshFile(const std::string& path, const PathSandbox* sandbox, const MeshFileLimits& limits) {
    MeshFileResult result;
    std::string ext = fs::path(path).extension().string();
    std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return char(std::tolower(c)); });
    if (sandbox && !sandbox->allows(path)) {
        result.diagnostics.error({path, 0, 0}, "mesh file is outside the sandbox root '" + sandbox->root() + "'");
        return result;
    }
    Builder builder;
    bool ok = false;
    if (ext == ".obj") ok = loadObj(path, limits, builder, result.diagnostics);
    else if (ext == ".gltf") ok = loadGltf(path, false, sandbox, limits, builder, result.diagnostics);
    else if (ext == ".glb") ok = loadGltf(path, true, sandbox, limits, builder, result.diagnostics);
    else {
        result.diagnostics.error({path, 0, 0}, "unknown mesh format '" + ext + "' (meshes are .obj, .gltf or .glb)");
        return result;
    }
    if (!ok) return result;
    if (builder.indices.empty()) {
        result.diagnostics.error({path, 0, 0}, "the file has no triangles");
        return result;
    }
    glm::vec3 lo(INFINITY), hi(-INFINITY);
    for (const auto& p : builder.positions) {
        lo = glm::min(lo, p);
        hi = glm::max(hi, p);
    }
    result.center = (lo + hi) * 0.5f;
    for (const auto& p : builder.positions) result.radius = std::max(result.radius, glm::length(p - result.center));
    result.mesh = builder.take();
    return result;
}

}  // namespace fxrt
