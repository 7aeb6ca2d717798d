#include "fxrt/gl/pass.h"

#include <fmt/format.h>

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

// The mesh stream a vertex input reads: its own semantic, else the one D3D10 samples' input
// layouts spell differently (POS, TEXTURE, TEX, NORM, BITANGENT); "" when the mesh has none.
static std::string streamFor(const Mesh& mesh, const std::string& semantic) {
    if (mesh.hasStream(semantic)) return semantic;
    size_t digits = semantic.size();
    while (digits > 0 && std::isdigit(static_cast<unsigned char>(semantic[digits - 1]))) --digits;
    const std::string base = semantic.substr(0, digits), index = semantic.substr(digits);
    static const std::pair<const char*, const char*> aliases[] = {
        {"POS", "POSITION"}, {"TEXTURE", "TEXCOORD"}, {"TEX", "TEXCOORD"}, {"NORM", "NORMAL"}, {"BITANGENT", "BINORMAL"}};
    for (const auto& [alias, standard] : aliases)
        if (base == alias && mesh.hasStream(standard + index)) return standard + index;
    return {};
}

bool Pass::bindVertexArray(const Mesh& mesh) {
    Device& device = *m_effect->m_device;
    GLuint vao = mesh.cachedVertexArray(m_layoutId);
    if (!vao) {
        const Functions& gl = device.functions();
        Object obj = device.createVertexArray();
        uint32_t binding = 0;
        for (const Input& in : m_inputs) {
            const std::string semantic = streamFor(mesh, in.semantic);
            if (semantic.empty()) {
                // D3D9 draws with an element missing from the declaration, and drivers read
                // (0,0,0,1) there; GL's disabled attribute gives the same. Said, never silent.
                std::string has;
                for (const auto& s : mesh.streams()) has += (has.empty() ? "" : ", ") + s.semantic;
                reportOnce(m_effect->m_diagnostics, Severity::Warning, m_desc->location,
                           fmt::format("{} reads vertex input {} which the mesh does not have (it has {}); it reads "
                                       "(0, 0, 0, 1) there",
                                       where(), in.semantic, has.empty() ? "no vertex streams" : has));
                continue;
            }
            for (const auto& s : mesh.streams()) {
                if (s.semantic != semantic) continue;
                gl.VertexArrayVertexBuffer(obj.name(), binding, s.buffer.name(), 0, GLsizei(s.components * sizeof(float)));
                gl.VertexArrayAttribFormat(obj.name(), in.location, GLint(s.components), GL_FLOAT, GL_FALSE, 0);
                gl.VertexArrayAttribBinding(obj.name(), in.location, binding);
                gl.EnableVertexArrayAttrib(obj.name(), in.location);
                ++binding;
                break;
            }
        }
        if (mesh.indexBuffer()) gl.VertexArrayElementBuffer(obj.name(), mesh.indexBuffer());
        vao = obj.name();
        mesh.cacheVertexArray(m_layoutId, std::move(obj));
    }
    device.state().bindVertexArray(vao);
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
    if (mesh.topology() == PrimitiveTopology::Patches3) {
        reportOnce(m_effect->m_diagnostics, Severity::Error, m_desc->location,
                   fmt::format("{}: patch meshes (tessellation) are not supported by the GL runtime yet", where()));
        return false;
    }
    commit();
    if (!bindVertexArray(mesh)) return false;
    const Functions& gl = m_effect->m_device->functions();
    if (mesh.indexCount()) gl.DrawElements(glTopology(mesh.topology()), GLsizei(mesh.indexCount()), GL_UNSIGNED_INT, nullptr);
    else gl.DrawArrays(glTopology(mesh.topology()), 0, GLsizei(mesh.vertexCount()));
    return afterDraw("draw");
}

bool Pass::drawVertices(uint32_t vertexCount) {
    if (!runnable()) return false;
    commit();
    Device& device = *m_effect->m_device;
    // An attribute-less draw still needs a bound VAO in core GL.
    if (!m_emptyVao) m_emptyVao = device.createVertexArray();
    device.state().bindVertexArray(m_emptyVao.name());
    device.functions().DrawArrays(GL_TRIANGLES, 0, GLsizei(vertexCount));
    return afterDraw("drawVertices");
}

bool Pass::afterDraw(const char* what) {
    Device& device = *m_effect->m_device;
    if (!device.debug()) return true;
    return device.checkErrors(where() + " " + what, m_effect->m_diagnostics);
}

}  // namespace fxrt::gl
