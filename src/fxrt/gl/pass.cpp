#include "fxrt/gl/pass.h"

#include <fmt/format.h>

#include <algorithm>
#include <cctype>

#include "fxrt/gl/effect_impl.h"
#include "fxrt/gl/host_target.h"
#include "fxrt/gl/mesh.h"
#include "fxrt/gl/pipeline_state.h"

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
        const GLuint tex = su.texture < impl.textures.size() ? impl.textures[su.texture].name(device, su.kind)
                           : device.errorTexture(su.kind);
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

bool Pass::readsIntegerTexcoords() const {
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
    commit();
    if (!bindVertexArray(mesh)) return false;
    const Functions& gl = m_effect->m_device->functions();
    if (mode == GL_PATCHES) gl.PatchParameteri(GL_PATCH_VERTICES, 3);
    if (mesh.indexCount()) gl.DrawElements(mode, GLsizei(mesh.indexCount()), GL_UNSIGNED_INT, nullptr);
    else gl.DrawArrays(mode, 0, GLsizei(mesh.vertexCount()));
    return afterDraw("draw");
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
