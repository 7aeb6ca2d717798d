#include "fxrt/gl/pass.h"

#include <fmt/format.h>

#include <algorithm>
#include <cctype>
#include <cmath>

#include <glm/glm.hpp>

#include "fxrt/gl/effect_impl.h"
#include "fxrt/gl/host_target.h"
#include "fxrt/gl/mesh.h"
#include "fxrt/gl/pipeline_state.h"
#include "fxrt/scene/primitives.h"

namespace fxrt::gl {

Pass::Pass() : m_pipeline(std::make_unique<PipelineState>()) {}
Pass::Pass(Pass&&) noexcept = default;
Pass& Pass::operator=(Pass&&) noexcept = default;
Pass::~Pass() = default;

std::string Pass::where() const {
    return fmt::format("technique '{}' pass '{}'", m_techniqueName, m_desc ? m_desc->name : std::string("?"));
}

bool Pass::apply(const FrameContext& frame) { return apply(frame, nullptr); }

bool Pass::apply(const FrameContext& frame, const PassTargets* inherited) {
    Effect& effect = *m_effect;
    Effect::Impl& impl = *effect.m_impl;
    Device& device = *effect.m_device;
    StateCache& state = device.state();
    if (!runnable()) {
        // The compiler's reason when it has one (e.g. the technique was not among those compiled).
        const std::string why = m_compiled && !m_compiled->notRunnable.empty() ? m_compiled->notRunnable.back().reason
                                                                                : "its shaders did not compile or link for GL";
        reportOnce(effect.m_diagnostics, Severity::Error, m_desc->location, fmt::format("{} is not runnable: {}", where(), why));
        return false;
    }
    if (m_badTargets) {
        reportOnce(effect.m_diagnostics, Severity::Error, m_desc->location,
                   fmt::format("{}: a target of this pass is not a declared render target", where()));
        return false;
    }
    const glm::uvec2 viewport = frameViewport(frame, device);
    if (std::string error; !impl.sizeRenderTargets(device, effect.desc(), viewport, error)) {
        reportOnce(effect.m_diagnostics, Severity::Error, m_desc->location, fmt::format("{}: {}", where(), error));
        return false;
    }

    // Render target + viewport, then the pass's own clears.
    // Where it draws: targets it names itself, else the Script's current ones; its clears
    // (also those of a Script that only clears) apply there.
    const PassTargets* own = ownTargets();
    const PassTargets* clears = m_desc->targets ? &*m_desc->targets : nullptr;
    GLuint fbo = 0;
    glm::uvec2 size{0, 0};
    const PassTargets* drawInto = own ? own : inherited;
    if (!impl.bindTargets(device, frame, drawInto, effect.m_diagnostics, where(), fbo, size)) return false;
    m_targetSize = size;
    if (clears)
        impl.clear(device, fbo, drawInto ? drawInto->colorTargets.size() : 0, clears->clearColor, clears->clearDepth,
                   clears->clearStencil);

    state.setPipeline(*m_pipeline);
    state.useProgram(program());
    for (const SamplerUnit& su : m_samplerUnits) {
        if (su.unit >= StateCache::kTextureUnits) continue;
        GLuint tex = su.texture < impl.textures.size() ? impl.textures[su.texture].name(device, su.kind)
                                                       : device.errorTexture(su.kind);
        if (su.texture >= impl.textures.size() && su.kind == TextureKind::Texture2D && impl.texturelessSamplerImage &&
            drawsHostQuad())
            tex = impl.texturelessSamplerImage;
        state.bindTexture(su.unit, tex);
        state.bindSampler(su.unit, su.sampler < impl.samplers.size() ? impl.samplers[su.sampler].name() : 0);
    }
    effect.bindSemantics(frame);
    for (uint32_t b : m_blocks) {
        const ParameterStore& store = impl.store;
        state.bindUniformBuffer(store.blockBinding(b), store.buffer(b), 0, store.blockSize(b));
    }
    if (device.debug()) return device.checkErrors(where() + " apply", effect.m_diagnostics);
    return true;
}

void Pass::commit() { m_effect->m_impl->store.commit(); }

namespace {

struct SemanticParts {
    std::string base;
    std::string index;
};

SemanticParts splitSemantic(const std::string& semantic) {
    size_t digits = semantic.size();
    while (digits > 0 && std::isdigit(static_cast<unsigned char>(semantic[digits - 1]))) --digits;
    return {semantic.substr(0, digits), semantic.substr(digits)};
}

// The mesh stream a vertex input reads: its own semantic, else the one D3D10 samples' input
// layouts spell differently (POS, TEXTURE, TEX, NORM, BITANGENT); "" when the mesh has none.
std::string streamFor(const Mesh& mesh, const std::string& semantic) {
    if (mesh.hasStream(semantic)) return semantic;
    const auto [base, index] = splitSemantic(semantic);
    static const std::pair<const char*, const char*> aliases[] = {
        {"POS", "POSITION"}, {"TEXTURE", "TEXCOORD"}, {"TEX", "TEXCOORD"}, {"NORM", "NORMAL"}, {"BITANGENT", "BINORMAL"}};
    for (const auto& [alias, standard] : aliases)
        if (base == alias && mesh.hasStream(standard + index)) return standard + index;
    return {};
}

// NVIDIA's and FX Composer's effects pass tangent frames in texture coordinates
// (`float3 Tangent : TEXCOORD6; float3 Binormal : TEXCOORD7;`): where the mesh has no such set,
// an input whose name says what it holds reads the mesh's stream of that kind.
std::string streamNamedBy(const Mesh& mesh, const std::string& semantic, const std::string& name) {
    if (splitSemantic(semantic).base != "TEXCOORD") return {};
    std::string lower;
    for (char c : name) lower += char(std::tolower(static_cast<unsigned char>(c)));
    static const std::pair<const char*, const char*> kinds[] = {
        {"binorm", "BINORMAL0"}, {"bitan", "BINORMAL0"}, {"tangent", "TANGENT0"}, {"normal", "NORMAL0"}};
    for (const auto& [word, stream] : kinds)
        if (lower.find(word) != std::string::npos) return mesh.hasStream(stream) ? stream : std::string();
    return {};
}

// Where the mesh lacks a second set of a per-vertex attribute (TEXCOORD3, COLOR1, NORMAL1:
// lightmap UVs, morph targets, packed sprite data), a previewing host gives it the first set,
// which varies over the mesh the way the application's data would, instead of one constant.
std::string firstSetFor(const Mesh& mesh, const std::string& semantic) {
    const auto [base, index] = splitSemantic(semantic);
    if (index.empty() || index == "0") return {};
    for (const char* perVertex : {"POSITION", "NORMAL", "TEXCOORD", "COLOR", "TANGENT", "BINORMAL"})
        if (base == perVertex && mesh.hasStream(base + "0")) return base + "0";
    return {};
}

// What an input the mesh has no stream for reads, by what the application would have fed:
// a matrix (a per-instance world transform in the vertex stream) the identity, row by row;
// skinning data the rest pose (all weight on bone 0); a colour white (the fixed-function
// default); a point size 1; anything else D3D9's
// (0, 0, 0, 1) for a missing declaration element. `described` says it in words.
std::vector<Mesh::ConstantAttribute> constantsFor(const ValueType& type, const std::string& semantic, uint32_t location,
                                                  uint32_t nextLocation, std::string& described) {
    const bool integer = type.base == BaseType::Int || type.base == BaseType::UInt || type.base == BaseType::Bool;
    const std::string base = splitSemantic(semantic).base;
    std::vector<Mesh::ConstantAttribute> out;
    if (type.isMatrix()) {
        const uint32_t rows = std::min<uint32_t>(std::max(type.rows, type.columns), nextLocation - location);
        for (uint32_t r = 0; r < rows; ++r) {
            Mesh::ConstantAttribute a{location + r, integer, {0, 0, 0, 0}};
            if (r < 4) a.value[r] = 1.0f;
            out.push_back(a);
        }
        described = "the identity matrix";
        return out;
    }
    Mesh::ConstantAttribute a{location, integer, {0, 0, 0, 1}};
    if (base == "BLENDWEIGHT") {
        a.value[0] = 1.0f, a.value[3] = 0.0f;
        described = "(1, 0, 0, 0), the rest pose";
    } else if (base == "BLENDINDICES") {
        a.value[3] = 0.0f;
        described = "(0, 0, 0, 0), the rest pose";
    } else if (base == "COLOR") {
        a.value[0] = a.value[1] = a.value[2] = 1.0f;
        described = "(1, 1, 1, 1), D3D's default vertex colour";
    } else if (base == "PSIZE") {
        a.value[0] = a.value[1] = a.value[2] = 1.0f;
        described = "1";
    } else {
        described = "(0, 0, 0, 1)";
    }
    out.push_back(a);
    return out;
}

// Whether the host's constant for an input the mesh lacks is data of its own (constantsFor):
// the identity of a per-instance matrix, the rest pose, D3D's white, a point size of 1.
bool constantHasMeaning(const ValueType& type, const std::string& semantic) {
    const std::string base = splitSemantic(semantic).base;
    return type.isMatrix() || base == "BLENDWEIGHT" || base == "BLENDINDICES" || base == "COLOR" || base == "PSIZE";
}

// What an input's scalars are read as (bool inputs reach GLSL as uint).
Mesh::Scalar integerScalar(const ValueType& type) {
    switch (type.base) {
        case BaseType::Int: return Mesh::Scalar::Int;
        case BaseType::UInt:
        case BaseType::Bool: return Mesh::Scalar::UInt;
        default: return Mesh::Scalar::Float;
    }
}

}  // namespace

std::vector<std::string> Pass::inputsWithoutData(const Mesh& mesh) const {
    std::vector<std::string> out;
    for (const Input& in : m_inputs) {
        if (constantHasMeaning(in.type, in.semantic)) continue;
        if (!streamFor(mesh, in.semantic).empty() || !streamNamedBy(mesh, in.semantic, in.name).empty() ||
            !firstSetFor(mesh, in.semantic).empty())
            continue;
        out.push_back(in.semantic);
    }
    return out;
}

bool Pass::drawsHostQuad() const {
    return m_desc->draw == PassDraw::Buffer || m_compiled->screenSpace != CompiledPass::ScreenSpace::No;
}

bool Pass::samplesWithoutTexture() const {
    const size_t textures = m_effect->desc().textures.size();
    return std::any_of(m_samplerUnits.begin(), m_samplerUnits.end(),
                       [&](const SamplerUnit& su) { return su.texture >= textures && su.kind == TextureKind::Texture2D; });
}

bool Pass::findIntegerTexcoords() const {
    for (const Input& in : m_inputs) {
        const std::string base = splitSemantic(in.semantic).base;
        const bool texcoord = base == "TEXCOORD" || base == "TEXTURE" || base == "TEX";
        if (texcoord && !in.type.isMatrix() && integerScalar(in.type) != Mesh::Scalar::Float) return true;
    }
    return false;
}

bool Pass::bindVertexArray(const Mesh& mesh) {
    Device& device = *m_effect->m_device;
    const Mesh::VertexArray* bound = mesh.cachedVertexArray(m_layoutId);
    const Functions& gl = device.functions();
    if (!bound) {
        Object obj = device.createVertexArray();
        std::vector<Mesh::ConstantAttribute> constants;
        uint32_t binding = 0;
        for (const Input& in : m_inputs) {
            std::string semantic = streamFor(mesh, in.semantic);
            std::string reads;  // what it reads instead, for the warning
            if (semantic.empty() && !in.type.isMatrix()) {
                semantic = streamNamedBy(mesh, in.semantic, in.name);
                if (!semantic.empty()) reads = fmt::format("the mesh's {} (its name '{}' says so)", semantic, in.name);
            }
            if (semantic.empty() && !in.type.isMatrix()) {
                semantic = firstSetFor(mesh, in.semantic);
                if (!semantic.empty()) reads = "the mesh's " + semantic;
            }
            if (semantic.empty()) {
                uint32_t next = UINT32_MAX;
                for (const Input& other : m_inputs)
                    if (other.location > in.location) next = std::min(next, other.location);
                const auto filled = constantsFor(in.type, in.semantic, in.location, next, reads);
                constants.insert(constants.end(), filled.begin(), filled.end());
            }
            if (!reads.empty()) {
                // D3D9 draws with an element missing from the declaration; a previewing host
                // stands in for the application's data. Said, never silent.
                std::string has;
                for (const auto& s : mesh.streams()) has += (has.empty() ? "" : ", ") + s.semantic;
                reportOnce(m_effect->m_diagnostics, Severity::Warning, m_desc->location,
                           fmt::format("{} reads vertex input {} which the mesh does not have (it has {}); it reads {} there",
                                       where(), in.semantic, has.empty() ? "no vertex streams" : has, reads));
            }
            if (semantic.empty()) continue;
            const Mesh::Scalar scalar = integerScalar(in.type);
            const Mesh::Stream* stream = nullptr;
            if (scalar != Mesh::Scalar::Float) {
                // An integer input reads integers: GL leaves a float stream read into it undefined.
                stream = mesh.integerStream(semantic, scalar);
            } else {
                for (const auto& s : mesh.streams())
                    if (s.semantic == semantic && !stream) stream = &s;
            }
            if (!stream) continue;
            gl.VertexArrayVertexBuffer(obj.name(), binding, stream->buffer.name(), 0, GLsizei(stream->components * 4));
            if (scalar == Mesh::Scalar::Float)
                gl.VertexArrayAttribFormat(obj.name(), in.location, GLint(stream->components), GL_FLOAT, GL_FALSE, 0);
            else
                gl.VertexArrayAttribIFormat(obj.name(), in.location, GLint(stream->components),
                                            scalar == Mesh::Scalar::Int ? GL_INT : GL_UNSIGNED_INT, 0);
            gl.VertexArrayAttribBinding(obj.name(), in.location, binding);
            gl.EnableVertexArrayAttrib(obj.name(), in.location);
            ++binding;
        }
        if (mesh.indexBuffer()) gl.VertexArrayElementBuffer(obj.name(), mesh.indexBuffer());
        bound = &mesh.cacheVertexArray(m_layoutId, std::move(obj), std::move(constants));
    }
    device.state().bindVertexArray(bound->vao);
    for (const Mesh::ConstantAttribute& a : bound->constants) {
        if (a.integer) {
            const GLint v[4] = {GLint(a.value[0]), GLint(a.value[1]), GLint(a.value[2]), GLint(a.value[3])};
            gl.VertexAttribI4iv(a.location, v);
        } else {
            gl.VertexAttrib4fv(a.location, a.value);
        }
    }
    return true;
}

static GLenum glTopology(PrimitiveTopology t) {
    switch (t) {
        case PrimitiveTopology::Triangles: return GL_TRIANGLES;
        case PrimitiveTopology::Lines: return GL_LINES;
        case PrimitiveTopology::Points: return GL_POINTS;
        case PrimitiveTopology::Patches3: return GL_PATCHES;
    }
    return GL_TRIANGLES;
}

bool Pass::draw(const Mesh& mesh) {
    if (!runnable()) return false;
    const uint32_t controlPoints = m_compiled ? m_compiled->patchControlPoints : 0;
    GLenum mode = glTopology(mesh.topology());
    if (controlPoints > 0) {
        // A tessellated pass draws the mesh's triangles as 3-point patches, the same buffers a
        // D3D11 application draws with a 3-control-point patch list.
        const bool triangles = mesh.topology() == PrimitiveTopology::Triangles || mesh.topology() == PrimitiveTopology::Patches3;
        if (!triangles || controlPoints != 3) {
            reportOnce(m_effect->m_diagnostics, Severity::Error, m_desc->location,
                       fmt::format("{}: its hull shader takes {}-point patches; the mesh has {}", where(), controlPoints,
                                   triangles ? "triangles (3-point patches)" : "no triangles"));
            return false;
        }
        mode = GL_PATCHES;
    } else if (mesh.topology() == PrimitiveTopology::Patches3) {
        reportOnce(m_effect->m_diagnostics, Severity::Error, m_desc->location,
                   fmt::format("{}: the mesh is a patch list and the pass has no hull and domain shader", where()));
        return false;
    }
    const Mesh::Adjacency* adjacency = nullptr;
    if (m_compiled && m_compiled->triangleAdjacency) {
        adjacency = mesh.adjacency();
        if (!adjacency) {
            reportOnce(m_effect->m_diagnostics, Severity::Error, m_desc->location,
                       fmt::format("{}: its geometry shader takes triangles with adjacency; the mesh has no triangles", where()));
            return false;
        }
    }
    commit();
    if (!bindVertexArray(mesh)) return false;
    const Functions& gl = m_effect->m_device->functions();
    if (mode == GL_PATCHES) gl.PatchParameteri(GL_PATCH_VERTICES, 3);
    if (adjacency) {
        // The pass's vertex array (bound above) takes the adjacency indices for this draw only.
        const GLuint vao = mesh.cachedVertexArray(m_layoutId)->vao;
        gl.VertexArrayElementBuffer(vao, adjacency->buffer.name());
        gl.DrawElements(GL_TRIANGLES_ADJACENCY, GLsizei(adjacency->indexCount), GL_UNSIGNED_INT, nullptr);
        gl.VertexArrayElementBuffer(vao, mesh.indexBuffer());
    } else if (mesh.indexCount()) {
        gl.DrawElements(mode, GLsizei(mesh.indexCount()), GL_UNSIGNED_INT, nullptr);
    } else {
        gl.DrawArrays(mode, 0, GLsizei(mesh.vertexCount()));
    }
    return afterDraw("draw");
}

std::optional<std::array<float, 8>> Pass::probeScreenMapping() {
    Device& device = *m_effect->m_device;
    const Functions& gl = device.functions();
    const CompiledEffect& compiled = m_effect->compiled();
    const CompiledShader* vertex = nullptr;
    for (uint32_t index : m_compiled->shaders) {
        if (index >= compiled.shaders.size()) return std::nullopt;
        const ShaderStage stage = compiled.shaders[index].stage;
        if (stage == ShaderStage::Vertex) vertex = &compiled.shaders[index];
        // Only the vertex shader's own map is measured; a later geometry stage could move it.
        if (stage == ShaderStage::Geometry || stage == ShaderStage::Hull || stage == ShaderStage::Domain) return std::nullopt;
    }
    if (!vertex) return std::nullopt;

    // The pass's vertex shader alone, its gl_Position captured; the pass's uniform blocks stay
    // bound at the same binding points (layout qualifiers and the names, as createProgram binds).
    Object shader(device, ObjectKind::Shader, gl.CreateShader(GL_VERTEX_SHADER));
    const char* source = vertex->glsl.c_str();
    gl.ShaderSource(shader.name(), 1, &source, nullptr);
    gl.CompileShader(shader.name());
    Object probe(device, ObjectKind::Program, gl.CreateProgram());
    gl.AttachShader(probe.name(), shader.name());
    const char* captured[] = {"gl_Position"};
    gl.TransformFeedbackVaryings(probe.name(), 1, captured, GL_INTERLEAVED_ATTRIBS);
    gl.LinkProgram(probe.name());
    gl.DetachShader(probe.name(), shader.name());
    GLint linked = 0;
    gl.GetProgramiv(probe.name(), GL_LINK_STATUS, &linked);
    if (!linked) return std::nullopt;
    for (uint32_t b : m_blocks) {
        const ParameterBlockLayout& block = compiled.blocks[b];
        const GLuint index = gl.GetUniformBlockIndex(probe.name(), block.glslName.c_str());
        if (index != GL_INVALID_INDEX) gl.UniformBlockBinding(probe.name(), index, block.binding);
    }

    MeshData points = makeFullscreenTriangle();  // the device quad's streams, at the probe positions
    points.indices.clear();
    points.topology = PrimitiveTopology::Points;
    const float probes[4][2] = {{0, 0}, {1, 0}, {0, 1}, {1, 1}};
    for (auto& stream : points.streams) {
        std::vector<float> data;
        for (int v = 0; v < 4; ++v)
            for (uint32_t c = 0; c < stream.components; ++c)
                data.push_back(stream.semantic == "POSITION0" ? (c < 2 ? probes[v][c] : 0.0f)
                                                               : stream.data[std::min<size_t>(c, stream.data.size() - 1)]);
        stream.data = std::move(data);
    }
    const Mesh probeMesh = Mesh::create(device, points);
    Object captureBuffer = device.createBuffer();
    gl.NamedBufferData(captureBuffer.name(), GLsizeiptr(4 * 4 * sizeof(float)), nullptr, GL_STREAM_READ);

    commit();
    StateCache& state = device.state();
    state.useProgram(probe.name());
    if (!bindVertexArray(probeMesh)) return std::nullopt;
    gl.BindBufferBase(GL_TRANSFORM_FEEDBACK_BUFFER, 0, captureBuffer.name());
    gl.Enable(GL_RASTERIZER_DISCARD);
    gl.BeginTransformFeedback(GL_POINTS);
    gl.DrawArrays(GL_POINTS, 0, 4);
    gl.EndTransformFeedback();
    gl.Disable(GL_RASTERIZER_DISCARD);
    gl.BindBufferBase(GL_TRANSFORM_FEEDBACK_BUFFER, 0, 0);
    state.useProgram(program());
    std::array<float, 16> clip{};
    gl.GetNamedBufferSubData(captureBuffer.name(), 0, GLsizeiptr(sizeof(clip)), clip.data());

    std::array<float, 8> ndc{};
    for (int v = 0; v < 4; ++v) {
        const float w = clip[v * 4 + 3];
        if (!(w > 1e-6f) || !std::isfinite(clip[v * 4]) || !std::isfinite(clip[v * 4 + 1])) return std::nullopt;
        ndc[v * 2] = clip[v * 4] / w;
        ndc[v * 2 + 1] = clip[v * 4 + 1] / w;
    }
    return ndc;
}

const Mesh& Pass::screenQuad() {
    Device& device = *m_effect->m_device;
    if (m_screenQuadProbed) return m_screenQuad ? *m_screenQuad : device.bufferQuad();
    m_screenQuadProbed = true;
    const auto ndc = probeScreenMapping();
    if (!ndc) return device.bufferQuad();
    // ndc = origin + x * along + y * up, if the shader's map is affine (the fourth probe agrees).
    // In double: a pixel space's steps are 1/640 of the screen.
    const glm::dvec2 origin((*ndc)[0], (*ndc)[1]), along = glm::dvec2((*ndc)[2], (*ndc)[3]) - origin,
                     up = glm::dvec2((*ndc)[4], (*ndc)[5]) - origin, corner((*ndc)[6], (*ndc)[7]);
    const double det = along.x * up.y - along.y * up.x;
    const double scale = std::max({glm::length(along), glm::length(up), 1.0});
    const bool affine = glm::length(corner - (origin + along + up)) <= 1e-3 * scale;
    const bool passesThrough = glm::length(origin) < 1e-4 && glm::length(along - glm::dvec2(1, 0)) < 1e-4 &&
                               glm::length(up - glm::dvec2(0, 1)) < 1e-4;
    if (!affine || std::abs(det) < 1e-12 || passesThrough) return device.bufferQuad();
    // The device quad's corners (clip space) brought back through the inverse map.
    const glm::dmat2 fromNdc = glm::inverse(glm::dmat2(along, up));
    MeshData quad = makeFullscreenTriangle();
    for (auto& stream : quad.streams) {
        if (stream.semantic != "POSITION0") continue;
        for (size_t v = 0; v + 1 < stream.data.size(); v += stream.components) {
            const glm::dvec2 position = fromNdc * (glm::dvec2(stream.data[v], stream.data[v + 1]) - origin);
            stream.data[v] = float(position.x);
            stream.data[v + 1] = float(position.y);
        }
    }
    m_screenQuad = std::make_unique<Mesh>(Mesh::create(device, quad));
    const glm::dvec2 low = fromNdc * (glm::dvec2(-1, -1) - origin), high = fromNdc * (glm::dvec2(1, 1) - origin);
    reportOnce(m_effect->m_diagnostics, Severity::Note, m_desc->location,
               fmt::format("{}: its vertex shader takes positions in a space of its own (the screen is x {:.4g}..{:.4g}, "
                           "y {:.4g}..{:.4g}); its full-screen quad is drawn there",
                           where(), low.x, high.x, low.y, high.y));
    return *m_screenQuad;
}

namespace {

// The winding that makes the inside faces of an outward-wound mesh GL's (and D3D's) front
// faces: what they are on the inward-wound mesh, for culling and SV_IsFrontFace/VFACE alike.
GLenum inwardFrontFace() { return d3dFrontFaceWinding() == GL_CW ? GL_CCW : GL_CW; }

}  // namespace

bool Pass::mayBeSeenFromInside(const Mesh& mesh) const {
    const PipelineState& p = *m_pipeline;
    const bool triangles = mesh.topology() == PrimitiveTopology::Triangles || mesh.topology() == PrimitiveTopology::Patches3;
    // A depth test passing only what lies behind (GREATER: x-ray passes) may legitimately
    // draw nothing where the front faces are and something where the back faces are.
    const bool nearerPasses = !p.depthTest || p.depthFunc == GL_LESS || p.depthFunc == GL_LEQUAL ||
                              p.depthFunc == GL_EQUAL || p.depthFunc == GL_ALWAYS;
    return triangles && p.cullEnable && !p.stencilTest && nearerPasses;
}

bool Pass::drawCountingSamples(const Mesh& mesh, const Object& query, bool& anySamples) {
    const Functions& gl = m_effect->m_device->functions();
    gl.BeginQuery(GL_ANY_SAMPLES_PASSED, query.name());
    const bool ok = draw(mesh);
    gl.EndQuery(GL_ANY_SAMPLES_PASSED);
    GLuint64 samples = 0;
    gl.GetQueryObjectui64v(query.name(), GL_QUERY_RESULT, &samples);  // waits for the GPU: once per pass
    anySamples = samples != 0;
    return ok;
}

bool Pass::drawHostMesh(const Mesh& mesh) {
    StateCache& state = m_effect->m_device->state();
    switch (m_hostMeshFacing) {
        case HostMeshFacing::Outward: return draw(mesh);
        case HostMeshFacing::Inward: {
            state.setFrontFace(inwardFrontFace());
            const bool ok = draw(mesh);
            state.setFrontFace(d3dFrontFaceWinding());
            return ok;
        }
        case HostMeshFacing::Undecided: break;
    }
    if (!runnable()) return draw(mesh);  // refused there: nothing to decide
    if (!mayBeSeenFromInside(mesh)) {
        m_hostMeshFacing = HostMeshFacing::Outward;
        return draw(mesh);
    }
    const Object query = m_effect->m_device->createQuery();
    bool outwardSamples = false;
    if (!drawCountingSamples(mesh, query, outwardSamples)) return false;  // undecided: the draw failed
    if (outwardSamples) {
        m_hostMeshFacing = HostMeshFacing::Outward;
        return true;
    }
    // No sample passed the tests, so that draw wrote no colour and no depth (and with the
    // stencil test off no stencil op ran): drawing again flipped adds only the inward mesh's pixels.
    bool inwardSamples = false;
    state.setFrontFace(inwardFrontFace());
    const bool ok = drawCountingSamples(mesh, query, inwardSamples);
    state.setFrontFace(d3dFrontFaceWinding());
    if (!ok) return false;
    m_hostMeshFacing = inwardSamples ? HostMeshFacing::Inward : HostMeshFacing::Outward;
    if (inwardSamples)
        reportOnce(m_effect->m_diagnostics, Severity::Note, m_desc->location,
                   fmt::format("{}: every triangle of the mesh faced away from the camera (the camera is inside it: a "
                               "skybox or a room), so it is drawn inward-wound, as an application drawing it from "
                               "inside supplies it",
                               where()));
    return true;
}

bool Pass::drawVertices(uint32_t vertexCount) { return drawAttributeless(GL_TRIANGLES, vertexCount, "drawVertices"); }

bool Pass::drawVertexIdQuad() { return drawAttributeless(GL_TRIANGLE_STRIP, 4, "drawVertexIdQuad"); }

bool Pass::drawAttributeless(uint32_t mode, uint32_t vertexCount, const char* what) {
    if (!runnable()) return false;
    commit();
    Device& device = *m_effect->m_device;
    // An attribute-less draw still needs a bound VAO in core GL.
    if (!m_emptyVao) m_emptyVao = device.createVertexArray();
    device.state().bindVertexArray(m_emptyVao.name());
    device.functions().DrawArrays(GLenum(mode), 0, GLsizei(vertexCount));
    return afterDraw(what);
}

bool Pass::afterDraw(const char* what) {
    Device& device = *m_effect->m_device;
    if (!device.debug()) return true;
    return device.checkErrors(where() + " " + what, m_effect->m_diagnostics);
}

}  // namespace fxrt::gl
