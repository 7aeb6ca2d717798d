#include "fxrt/gl/effect.h"

#include <fmt/format.h>

#include <algorithm>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <map>

#include "fxrt/core/path_sandbox.h"
#include "fxrt/model/pixel_formats.h"
#include "fxrt/model/semantics.h"
#include "fxrt/gl/effect_impl.h"
#include "fxrt/gl/host_target.h"
#include "fxrt/gl/mesh.h"
#include "fxrt/gl/pipeline_state.h"
#include "fxrt/gl/texture_loader.h"

namespace fxrt::gl {
namespace fs = std::filesystem;

void reportOnce(Diagnostics& diagnostics, Severity severity, const SourceLocation& location, std::string message) {
    if (diagnostics.items().size() >= 256) return;
    for (const auto& d : diagnostics.items())
        if (d.message == message) return;
    diagnostics.add({severity, location, std::move(message)});
}

namespace {

GLenum shaderType(ShaderStage stage) {
    switch (stage) {
        case ShaderStage::Vertex: return GL_VERTEX_SHADER;
        case ShaderStage::Pixel: return GL_FRAGMENT_SHADER;
        case ShaderStage::Geometry: return GL_GEOMETRY_SHADER;
        case ShaderStage::Hull: return GL_TESS_CONTROL_SHADER;
        case ShaderStage::Domain: return GL_TESS_EVALUATION_SHADER;
        case ShaderStage::Compute: return GL_COMPUTE_SHADER;
    }
    return GL_VERTEX_SHADER;
}

struct FormatInfo { GLenum internal; bool depth; };
FormatInfo glFormat(PixelFormat f) {
    switch (f) {
        case PixelFormat::RGBA8: return {GL_RGBA8, false};
        case PixelFormat::RGBA8_SRGB: return {GL_SRGB8_ALPHA8, false};
        case PixelFormat::RGBA16F: return {GL_RGBA16F, false};
        case PixelFormat::RGBA32F: return {GL_RGBA32F, false};
        case PixelFormat::R32F: return {GL_R32F, false};
        case PixelFormat::RG16F: return {GL_RG16F, false};
        case PixelFormat::RG32F: return {GL_RG32F, false};
        case PixelFormat::Depth16: return {GL_DEPTH_COMPONENT16, true};
        case PixelFormat::Depth24Stencil8: return {GL_DEPTH24_STENCIL8, true};
        case PixelFormat::Depth32F: return {GL_DEPTH_COMPONENT32F, true};
        case PixelFormat::R8: return {GL_R8, false};
        case PixelFormat::RG8: return {GL_RG8, false};
        case PixelFormat::R16: return {GL_R16, false};
        case PixelFormat::RG16: return {GL_RG16, false};
        case PixelFormat::RGBA16: return {GL_RGBA16, false};
        case PixelFormat::RGB10A2: return {GL_RGB10_A2, false};
        case PixelFormat::R16F: return {GL_R16F, false};
        case PixelFormat::RG11B10F: return {GL_R11F_G11F_B10F, false};
    }
    return {GL_RGBA8, false};
}

std::string programLog(const Functions& gl, GLuint program) {
    GLint length = 0;
    gl.GetProgramiv(program, GL_INFO_LOG_LENGTH, &length);
    std::string log(size_t(std::max(length, 1)), '\0');
    gl.GetProgramInfoLog(program, GLsizei(log.size()), nullptr, log.data());
    log.resize(std::strlen(log.c_str()));
    while (!log.empty() && (log.back() == '\n' || log.back() == ' ')) log.pop_back();
    return log;
}

std::string shaderLog(const Functions& gl, GLuint shader) {
    GLint length = 0;
    gl.GetShaderiv(shader, GL_INFO_LOG_LENGTH, &length);
    std::string log(size_t(std::max(length, 1)), '\0');
    gl.GetShaderInfoLog(shader, GLsizei(log.size()), nullptr, log.data());
    log.resize(std::strlen(log.c_str()));
    while (!log.empty() && (log.back() == '\n' || log.back() == ' ')) log.pop_back();
    return log;
}

}  // namespace

void Effect::Impl::createRenderTarget(Device& device, TextureSlot& slot) {
    const Functions& gl = device.functions();
    slot.own = device.createTexture(slot.target);
    const GLsizei w = GLsizei(std::max(1u, slot.width)), h = GLsizei(std::max(1u, slot.height));
    if (slot.target == GL_TEXTURE_2D_ARRAY)
        gl.TextureStorage3D(slot.own.name(), GLsizei(slot.levels), slot.format, w, h, GLsizei(slot.layers));
    else
        gl.TextureStorage2D(slot.own.name(), GLsizei(slot.levels), slot.format, w, h);
    // A render target is sampled by later passes through sampler objects, which override
    // these; they only matter for a host that samples textureObject() itself.
    gl.TextureParameteri(slot.own.name(), GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    framebuffers.clear();  // attachments changed
}

bool Effect::Impl::sizeRenderTargets(Device& device, const EffectDesc& desc, glm::uvec2 viewport, std::string& error) {
    if (viewport == renderTargetViewport) return true;
    // Every target at this viewport, layers and mips included, before any is created: a
    // ViewportRatio target with a large ArraySize is as costly as a fixed one.
    uint64_t total = 0;
    for (const auto& t : desc.textures)
        if (t.renderTarget) total += renderTargetBytes(*t.renderTarget, viewport.x, viewport.y);
    if (total > renderTargetBudget) {
        error = fmt::format("the effect's render targets need {} bytes at a {}x{} viewport, more than the limit of {} "
                            "(EffectOptions::maxRenderTargetBytes)",
                            total, viewport.x, viewport.y, renderTargetBudget);
        return false;
    }
    renderTargetViewport = viewport;
    for (size_t i = 0; i < desc.textures.size(); ++i) {
        const auto& rt = desc.textures[i].renderTarget;
        if (!rt || !rt->sizeFromViewport) continue;
        TextureSlot& slot = textures[i];
        const uint32_t w = std::max(1u, uint32_t(std::lround(viewport.x * rt->viewportRatio[0])));
        const uint32_t h = std::max(1u, uint32_t(std::lround(viewport.y * rt->viewportRatio[1])));
        if (slot.own && slot.width == w && slot.height == h) continue;
        slot.width = w;
        slot.height = h;
        createRenderTarget(device, slot);
    }
    return true;
}

GLuint Effect::Impl::framebufferFor(Device& device, const PassTargets& targets, Diagnostics& diagnostics,
                                    const std::string& where) {
    std::vector<int64_t> key;
    for (const auto& b : targets.colorTargets) key.insert(key.end(), {int64_t(b.texture), b.layer});
    if (targets.depthTarget) key.insert(key.end(), {-1, int64_t(targets.depthTarget->texture), targets.depthTarget->layer});
    for (const auto& [k, fbo] : framebuffers)
        if (k == key) return fbo.name();
    const Functions& gl = device.functions();
    Object fbo = device.createFramebuffer();
    auto attach = [&](GLenum attachment, const TargetBinding& b) {
        const TextureSlot& slot = textures[b.texture];
        const GLuint tex = slot.host ? slot.host : slot.own.name();
        const bool layeredTexture = slot.target == GL_TEXTURE_CUBE_MAP || slot.target == GL_TEXTURE_2D_ARRAY;
        if (b.layer >= 0 && layeredTexture)
            gl.NamedFramebufferTextureLayer(fbo.name(), attachment, tex, 0, b.layer);
        else
            gl.NamedFramebufferTexture(fbo.name(), attachment, tex, 0);  // layered for cube/array
    };
    std::vector<GLenum> drawBuffers;
    for (size_t i = 0; i < targets.colorTargets.size(); ++i) {
        attach(GLenum(GL_COLOR_ATTACHMENT0 + i), targets.colorTargets[i]);
        drawBuffers.push_back(GLenum(GL_COLOR_ATTACHMENT0 + i));
    }
    if (targets.depthTarget) {
        const TextureSlot& slot = textures[targets.depthTarget->texture];
        attach(slot.format == GL_DEPTH24_STENCIL8 ? GL_DEPTH_STENCIL_ATTACHMENT : GL_DEPTH_ATTACHMENT, *targets.depthTarget);
    }
    if (drawBuffers.empty()) gl.NamedFramebufferDrawBuffers(fbo.name(), 1, std::array<GLenum, 1>{GL_NONE}.data());
    else gl.NamedFramebufferDrawBuffers(fbo.name(), GLsizei(drawBuffers.size()), drawBuffers.data());
    const GLenum status = gl.CheckNamedFramebufferStatus(fbo.name(), GL_DRAW_FRAMEBUFFER);
    if (status != GL_FRAMEBUFFER_COMPLETE) {
        reportOnce(diagnostics, Severity::Error, {},
                   fmt::format("{}: render targets do not form a complete framebuffer (status 0x{:X}; sizes, formats "
                               "or layered/non-layered attachments differ)", where, status));
        return UINT32_MAX;
    }
    const GLuint name = fbo.name();
    framebuffers.emplace_back(std::move(key), std::move(fbo));
    return name;
}

bool Effect::Impl::bindTargets(Device& device, const FrameContext& frame, const PassTargets* targets,
                               Diagnostics& diagnostics, const std::string& where, GLuint& fbo, glm::uvec2& size) {
    fbo = frame.target ? frame.target->framebuffer() : 0;
    size = frame.target ? glm::uvec2(frame.target->width(), frame.target->height())
                        : glm::uvec2(device.defaultFramebufferWidth(), device.defaultFramebufferHeight());
    if (targets && (!targets->colorTargets.empty() || targets->depthTarget)) {
        fbo = framebufferFor(device, *targets, diagnostics, where);
        if (fbo == UINT32_MAX) return false;
        const TargetBinding& first = targets->colorTargets.empty() ? *targets->depthTarget : targets->colorTargets[0];
        size = {textures[first.texture].width, textures[first.texture].height};
    }
    device.state().bindDrawFramebuffer(fbo);
    device.state().setViewport(0, 0, GLsizei(size.x), GLsizei(size.y));
    return true;
}

void Effect::Impl::clear(Device& device, GLuint fbo, size_t colorTargets, const std::optional<std::array<float, 4>>& color,
                         std::optional<float> depth, std::optional<uint32_t> stencil) {
    if (!color && !depth && !stencil) return;
    const Functions& gl = device.functions();
    device.state().prepareForClear();
    if (color)
        for (size_t i = 0; i < std::max<size_t>(1, colorTargets); ++i) gl.ClearNamedFramebufferfv(fbo, GL_COLOR, GLint(i), color->data());
    const float d = depth.value_or(1.0f);
    const GLint st = GLint(stencil.value_or(0));
    if (depth && stencil) gl.ClearNamedFramebufferfi(fbo, GL_DEPTH_STENCIL, 0, d, st);
    else if (depth) gl.ClearNamedFramebufferfv(fbo, GL_DEPTH, 0, &d);
    else if (stencil) gl.ClearNamedFramebufferiv(fbo, GL_STENCIL, 0, &st);
}

// How many clip distances the last stage before the rasteriser (geometry, else domain, else
// vertex) writes: the size of its gl_ClipDistance declaration in the generated GLSL.
static uint8_t clipDistancesOf(const CompiledEffect& ce, const CompiledPass& cp) {
    const CompiledShader* last = nullptr;
    int rank = -1;
    for (uint32_t si : cp.shaders) {
        if (si >= ce.shaders.size()) continue;
        const CompiledShader& cs = ce.shaders[si];
        const int r = cs.stage == ShaderStage::Geometry ? 3 : cs.stage == ShaderStage::Domain ? 2 : cs.stage == ShaderStage::Vertex ? 1 : -1;
        if (r > rank) { rank = r; last = &cs; }
    }
    if (!last) return 0;
    const char* key = "float gl_ClipDistance[";
    const size_t at = last->glsl.find(key);
    if (at == std::string::npos) return 0;
    const unsigned long n = std::strtoul(last->glsl.c_str() + at + std::strlen(key), nullptr, 10);
    return uint8_t(std::min<unsigned long>(n, StateCache::kMaxClipDistances));
}

// create() in named stages, the way FX11's LoadEffect is staged: each makes one kind of GL
// object from the compiled effect and reports into the one result; the GL error check runs
// once, after all of them. The order is the order a pass needs them in: samplers and
// textures (a pass's targets must be declared render targets), then techniques and programs.
class Effect::Loader {
public:
    Loader(Device& device, Effect& effect, const EffectOptions& options, EffectResult& result)
        : m_device(device), m_effect(effect), m_impl(*effect.m_impl), m_desc(effect.m_compiled.desc),
          m_ce(effect.m_compiled), m_options(options), m_gl(device.functions()), m_result(result),
          m_diags(result.diagnostics) {}

    // Uniform buffers filled with the file's defaults, and which parameters the host binds.
    void createParameters() {
        m_impl.store.init(m_device, m_ce);
        for (uint32_t i = 0; i < m_desc.parameters.size(); ++i)
            if (const auto& b = m_desc.parameters[i].hostBinding) m_impl.semantics.emplace_back(i, *b);
        PixelToTexelConversions texels = pixelToTexelConversions(m_desc);
        m_impl.pixelToTexel = std::move(texels.conversions);
        for (const auto& [where, what] : texels.problems) m_diags.warning(where, what);
    }

    // Sampler objects: every sampler state, resolved to its D3D default when unset.
    void createSamplers() {
        for (const SamplerDesc& s : m_desc.samplers) {
            Object obj = m_device.createSampler();
            const SamplerState st = resolveSamplerState(s);
            const GLuint n = obj.name();
            m_gl.SamplerParameteri(n, GL_TEXTURE_MIN_FILTER, GLint(st.minFilter));
            m_gl.SamplerParameteri(n, GL_TEXTURE_MAG_FILTER, GLint(st.magFilter));
            m_gl.SamplerParameteri(n, GL_TEXTURE_WRAP_S, GLint(st.wrapS));
            m_gl.SamplerParameteri(n, GL_TEXTURE_WRAP_T, GLint(st.wrapT));
            m_gl.SamplerParameteri(n, GL_TEXTURE_WRAP_R, GLint(st.wrapR));
            m_gl.SamplerParameterfv(n, GL_TEXTURE_BORDER_COLOR, st.borderColor.data());
            m_gl.SamplerParameterf(n, 0x84FE /* GL_TEXTURE_MAX_ANISOTROPY */, st.maxAnisotropy);
            m_gl.SamplerParameterf(n, GL_TEXTURE_LOD_BIAS, st.lodBias);
            m_gl.SamplerParameterf(n, GL_TEXTURE_MIN_LOD, st.minLod);
            m_gl.SamplerParameteri(n, GL_TEXTURE_COMPARE_MODE, st.compare ? GL_COMPARE_REF_TO_TEXTURE : GL_NONE);
            m_gl.SamplerParameteri(n, GL_TEXTURE_COMPARE_FUNC, GLint(st.compareFunc));
            m_impl.samplers.push_back(std::move(obj));
        }
    }

    // Textures from their files (sandboxed) and render-target storage (fixed sizes now,
    // viewport-sized ones at the first frame).
    void createTextures() {
        const std::vector<TextureKind> kinds = textureKinds();
        const fs::path effectDir = m_desc.path.empty() ? fs::current_path() : fs::absolute(fs::path(m_desc.path)).parent_path();
        const PathSandbox sandbox(m_desc.path.empty() ? (effectDir / "effect").string() : m_desc.path, m_options.root,
                                  m_options.assetDirs, m_options.allowPathsOutside);
        m_impl.textures.resize(m_desc.textures.size());
        for (size_t i = 0; i < m_desc.textures.size(); ++i) {
            const TextureDesc& td = m_desc.textures[i];
            TextureSlot& slot = m_impl.textures[i];
            slot.kind = kinds[i] == TextureKind::Unspecified ? TextureKind::Texture2D : kinds[i];
            if (td.renderTarget) createRenderTarget(td, slot);
            else if (td.resourceFile.empty()) slot.error = true;  // until the host binds one
            else loadTextureFile(td, slot, effectDir, sandbox);
        }
    }

    // Techniques and their passes: pipeline state, targets, vertex layout, sampler units,
    // and the linked program.
    void createTechniques() {
        for (size_t t = 0; t < m_ce.techniques.size(); ++t) m_effect.m_techniques.push_back(Technique());
        for (size_t t = 0; t < m_ce.techniques.size() && t < m_desc.techniques.size(); ++t) {
            Technique& tech = m_effect.m_techniques[t];
            tech.m_desc = &m_desc.techniques[t];
            tech.m_compiledRunnable = m_ce.techniques[t].runnable;
            tech.m_compiled = m_ce.techniques[t].compiled;
            const auto& cpasses = m_ce.techniques[t].passes;
            for (size_t p = 0; p < cpasses.size(); ++p) tech.m_passes.push_back(Pass());
            for (size_t p = 0; p < cpasses.size() && p < m_desc.techniques[t].passes.size(); ++p) {
                Pass& pass = tech.m_passes[p];
                const PassDesc& pd = m_desc.techniques[t].passes[p];
                const CompiledPass& cp = cpasses[p];
                setUpPass(pass, tech, pd, cp);
                if (cp.runnable && !cp.shaders.empty()) createProgram(pass, pd, cp);
            }
        }
    }

    // One check for every GL call of the stages above.
    void verify() {
        if (GLenum e = m_gl.GetError(); e != GL_NO_ERROR)
            m_diags.error({m_desc.path, 0, 0}, fmt::format("GL error 0x{:X} while creating the effect's GL objects", e));
    }

private:
    // The kind the shaders sample each texture as, when its declaration does not say.
    std::vector<TextureKind> textureKinds() const {
        std::vector<TextureKind> kinds(m_desc.textures.size(), TextureKind::Unspecified);
        for (size_t i = 0; i < m_desc.textures.size(); ++i) kinds[i] = m_desc.textures[i].kind;
        for (const auto& t : m_ce.techniques)
            for (const auto& p : t.passes)
                for (const auto& sb : p.samplers) {
                    uint32_t tex = sb.texture != kNoIndex ? sb.texture
                                   : sb.sampler < m_desc.samplers.size() ? m_desc.samplers[sb.sampler].texture : kNoIndex;
                    if (tex < kinds.size() && kinds[tex] == TextureKind::Unspecified) kinds[tex] = sb.kind;
                }
        for (size_t i = 0; i < m_desc.samplers.size(); ++i) {
            const uint32_t tex = m_desc.samplers[i].texture;
            if (tex < kinds.size() && kinds[tex] == TextureKind::Unspecified && m_desc.samplers[i].kind != TextureKind::Unspecified)
                kinds[tex] = m_desc.samplers[i].kind;
        }
        return kinds;
    }

    void createRenderTarget(const TextureDesc& td, TextureSlot& slot) {
        const RenderTargetDesc& rt = *td.renderTarget;
        slot.renderTarget = true;
        const FormatInfo f = glFormat(rt.format);
        slot.format = f.internal;
        slot.depth = f.depth || rt.kind == RenderTargetKind::DepthStencil;
        slot.layers = std::max(1u, rt.layers);
        slot.levels = std::max(1u, rt.mipLevels);
        const bool cube = td.kind == TextureKind::TextureCube || (slot.layers == 6 && slot.kind == TextureKind::TextureCube);
        slot.target = cube ? GL_TEXTURE_CUBE_MAP : slot.layers > 1 ? GL_TEXTURE_2D_ARRAY : GL_TEXTURE_2D;
        slot.kind = cube ? TextureKind::TextureCube : slot.layers > 1 ? TextureKind::Texture2DArray : TextureKind::Texture2D;
        if (cube) slot.layers = 6;
        if (rt.sizeFromViewport) return;
        slot.width = rt.width;
        slot.height = rt.height;
        if (slot.width == 0 || slot.height == 0)
            m_diags.error(td.location, fmt::format("render target '{}' has no size (Dimensions or ViewportRatio)", td.name));
        else
            m_impl.createRenderTarget(m_device, slot);
    }

    // The file relative to the effect, else to an asset folder; a refused or unloadable file
    // leaves the slot on the error texture with a diagnostic.
    void loadTextureFile(const TextureDesc& td, TextureSlot& slot, const fs::path& effectDir, const PathSandbox& sandbox) {
        fs::path file(td.resourceFile);
        fs::path resolved = file.is_absolute() ? file : effectDir / file;
        if (!file.is_absolute() && !fs::exists(resolved))
            for (const auto& d : m_options.assetDirs)
                if (fs::exists(fs::path(d) / file)) { resolved = fs::path(d) / file; break; }
        resolved = fs::weakly_canonical(fs::absolute(resolved));
        if (!sandbox.allows(resolved.string())) {
            m_diags.error(td.location, fmt::format("texture '{}': '{}' is outside the sandbox root ({}) and the asset folders "
                                                   "(allow it explicitly to load it); using the error texture",
                                                   td.name, td.resourceFile, sandbox.root()));
            slot.error = true;
            slot.fileFailed = true;
            return;
        }
        if (!m_options.loadTextures) { slot.error = true; return; }
        LoadedTexture lt = gl::loadTextureFile(m_device, resolved.string(), slot.kind, &sandbox);
        if (!lt.texture) {
            m_diags.warning(td.location, fmt::format("texture '{}': {}; using the error texture", td.name, lt.error));
            slot.error = true;
            slot.fileFailed = true;
            return;
        }
        slot.own = std::move(lt.texture);
    }

    // Everything a pass needs besides its program.
    void setUpPass(Pass& pass, const Technique& tech, const PassDesc& pd, const CompiledPass& cp) {
        pass.m_effect = &m_effect;
        pass.m_desc = &pd;
        pass.m_compiled = &cp;
        pass.m_techniqueName = tech.m_desc->name;
        *pass.m_pipeline = resolvePipelineState(pd.renderState);
        if (pass.drawsHostQuad()) useHostQuadStates(*pass.m_pipeline, pd.renderState);
        pass.m_pipeline->clipDistances = clipDistancesOf(m_ce, cp);
        if (pd.targets && (!pd.targets->colorTargets.empty() || pd.targets->depthTarget)) {
            bool valid = true;
            for (const auto& b : pd.targets->colorTargets)
                valid = valid && b.texture < m_desc.textures.size() && m_impl.textures[b.texture].renderTarget;
            if (pd.targets->depthTarget)
                valid = valid && pd.targets->depthTarget->texture < m_desc.textures.size() &&
                        m_impl.textures[pd.targets->depthTarget->texture].renderTarget;
            if (!valid) pass.m_badTargets = true;
            if (!valid) m_diags.error(pd.location, fmt::format("{}: a target of this pass is not a declared render target", pass.where()));
        }
        // Vertex layout key: location, semantic, type and name of each input (type and name
        // decide what an input the mesh lacks reads).
        std::string signature;
        for (const auto& in : cp.vertexInputs) {
            pass.m_inputs.push_back({in.location, streamSemantic(in.semantic), in.type, in.name});
            signature += fmt::format("{}={}:{}{}x{}:{};", in.location, pass.m_inputs.back().semantic, toString(in.type.base),
                                     in.type.rows, in.type.columns, in.name);
        }
        pass.m_layoutId = m_device.internLayout(signature);
        pass.m_readsIntegerTexcoords = pass.findIntegerTexcoords();
        for (const auto& sb : cp.samplers) {
            uint32_t tex = sb.texture;
            if (tex == kNoIndex && sb.sampler < m_desc.samplers.size()) tex = m_desc.samplers[sb.sampler].texture;
            pass.m_samplerUnits.push_back({sb.textureUnit, sb.sampler, tex, sb.kind});
        }
    }

    // What the linked program is made of: another effect's program with this key is reused.
    // Each stage by the compiler's hash of its GLSL (CompiledShader::glslHash; the text itself
    // for a hand-made CompiledEffect that has none).
    std::string programKey(const CompiledPass& cp) const {
        std::string key;
        for (uint32_t si : cp.shaders) {
            if (si >= m_ce.shaders.size()) continue;
            const CompiledShader& shader = m_ce.shaders[si];
            if (!shader.glslHash.empty()) key += fmt::format("{}:{}\n", toString(shader.stage), shader.glslHash);
            else key += fmt::format("{}:{}\n{}\n", toString(shader.stage), shader.glsl.size(), shader.glsl);
        }
        for (const auto& block : m_ce.blocks) key += fmt::format("block {}={}\n", block.glslName, block.binding);
        for (const auto& sb : cp.samplers) key += fmt::format("sampler {}={}\n", sb.glslName, sb.textureUnit);
        return key;
    }

    // The pass's program: shared, skipped (warm-up) or linked here, then bound to the
    // effect's uniform blocks and texture units.
    void createProgram(Pass& pass, const PassDesc& pd, const CompiledPass& cp) {
        pass.m_programKey = programKey(cp);
        std::shared_ptr<Object> program = m_options.shareLinkedPrograms ? m_device.sharedProgram(pass.m_programKey) : nullptr;
        if (program) {
            ++m_result.programsReused;
        } else if (m_options.skipProgram && m_options.skipProgram(pass.m_programKey)) {
            return;  // the render context has it already (warm-up)
        } else {
            pass.m_linkedHere = true;
            program = std::make_shared<Object>(m_device, ObjectKind::Program, m_gl.CreateProgram());
            if (!linkProgram(*program, pass, pd, cp)) return;
            if (m_options.shareLinkedPrograms) m_device.shareProgram(pass.m_programKey, program);
            ++m_result.programsLinked;
        }
        // Bindings by name as well as by layout qualifier, so both GLSL styles work.
        for (uint32_t b = 0; b < m_ce.blocks.size(); ++b) {
            const GLuint index = m_gl.GetUniformBlockIndex(program->name(), m_ce.blocks[b].glslName.c_str());
            if (index != GL_INVALID_INDEX) {
                m_gl.UniformBlockBinding(program->name(), index, m_ce.blocks[b].binding);
                pass.m_blocks.push_back(b);
            }
        }
        for (const auto& sb : cp.samplers) {
            const GLint loc = m_gl.GetUniformLocation(program->name(), sb.glslName.c_str());
            if (loc >= 0) m_gl.ProgramUniform1i(program->name(), loc, GLint(sb.textureUnit));
            if (sb.textureUnit >= StateCache::kTextureUnits)
                m_diags.error(pd.location, fmt::format("{}: sampler '{}' uses texture unit {} (max {})", pass.where(),
                                                       sb.glslName, sb.textureUnit, StateCache::kTextureUnits - 1));
        }
        pass.m_program = std::move(program);
    }

    // Each shader compiles once for the whole effect; 0 when GL rejected it.
    GLuint shaderObject(uint32_t index) {
        if (auto it = m_shaderObjects.find(index); it != m_shaderObjects.end()) return it->second.name();
        if (m_shaderErrors.count(index)) return 0;
        const CompiledShader& cs = m_ce.shaders[index];
        Object sh(m_device, ObjectKind::Shader, m_gl.CreateShader(shaderType(cs.stage)));
        const char* src = cs.glsl.c_str();
        m_gl.ShaderSource(sh.name(), 1, &src, nullptr);
        m_gl.CompileShader(sh.name());
        GLint ok = 0;
        m_gl.GetShaderiv(sh.name(), GL_COMPILE_STATUS, &ok);
        if (!ok) {
            m_shaderErrors[index] = shaderLog(m_gl, sh.name());
            return 0;
        }
        return m_shaderObjects.emplace(index, std::move(sh)).first->second.name();
    }

    // Attaches a pass's shaders and links; false (with a diagnostic) when GL refuses.
    bool linkProgram(Object& program, const Pass& pass, const PassDesc& pd, const CompiledPass& cp) {
        bool compiledAll = true;
        for (uint32_t si : cp.shaders) {
            if (si >= m_ce.shaders.size()) { compiledAll = false; continue; }
            const GLuint sh = shaderObject(si);
            if (!sh) {
                compiledAll = false;
                const ShaderDesc* sd = pd.shader(m_ce.shaders[si].stage);
                m_diags.error(sd ? sd->location : pd.location,
                              fmt::format("{}: GL rejected the generated {} shader '{}': {}", pass.where(),
                                          toString(m_ce.shaders[si].stage), m_ce.shaders[si].entryPoint, m_shaderErrors[si]));
                continue;
            }
            m_gl.AttachShader(program.name(), sh);
        }
        if (!compiledAll) return false;
        m_gl.LinkProgram(program.name());
        GLint linked = 0;
        m_gl.GetProgramiv(program.name(), GL_LINK_STATUS, &linked);
        for (uint32_t si : cp.shaders)
            if (auto it = m_shaderObjects.find(si); it != m_shaderObjects.end()) m_gl.DetachShader(program.name(), it->second.name());
        if (!linked) {
            m_diags.error(pd.location, fmt::format("{}: GL link failed: {}", pass.where(), programLog(m_gl, program.name())));
            return false;
        }
        return true;
    }

    Device& m_device;
    Effect& m_effect;
    Impl& m_impl;
    const EffectDesc& m_desc;
    const CompiledEffect& m_ce;
    const EffectOptions& m_options;
    const Functions& m_gl;
    EffectResult& m_result;
    Diagnostics& m_diags;
    std::map<uint32_t, Object> m_shaderObjects;       // compiled shaders, shared by the passes' programs
    std::map<uint32_t, std::string> m_shaderErrors;  // GL's log for each shader it rejected
};

EffectResult Effect::create(Device& device, const CompiledEffect& compiled, const EffectOptions& options) {
    return create(device, CompiledEffect(compiled), options);
}

EffectResult Effect::create(Device& device, CompiledEffect&& compiled, const EffectOptions& options) {
    EffectResult result;
    std::unique_ptr<Effect> effect(new Effect(device, std::move(compiled)));
    effect->m_impl = std::make_unique<Impl>();
    effect->m_impl->renderTargetBudget = options.maxRenderTargetBytes;
    {
        Loader loader(device, *effect, options, result);
        loader.createParameters();
        loader.createSamplers();
        loader.createTextures();
        loader.createTechniques();
        loader.verify();
    }
    result.effect = std::move(effect);
    return result;
}

Effect::Effect(Device& device, CompiledEffect compiled) : m_device(&device), m_compiled(std::move(compiled)) {}
Effect::~Effect() = default;

Technique* Effect::findTechnique(std::string_view name) {
    for (auto& t : m_techniques)
        if (t.name() == name) return &t;
    return nullptr;
}

ParameterHandle Effect::parameter(std::string_view name) const {
    const uint32_t i = desc().findParameter(name);
    if (i == kNoIndex) return {};
    return {i, desc().parameters[i].type};
}

ParameterHandle Effect::parameterBySemantic(std::string_view semantic) const {
    const auto& params = desc().parameters;
    for (uint32_t i = 0; i < params.size(); ++i)
        if (!params[i].semantic.empty() && equalsIgnoreCase(params[i].semantic, semantic)) return {i, params[i].type};
    return {};
}

const ParameterDesc& Effect::parameterDesc(ParameterHandle h) const { return desc().parameters[h.index]; }
const std::vector<Annotation>& Effect::annotations(ParameterHandle h) const { return desc().parameters[h.index].annotations; }

namespace {
template <class T>
std::span<const uint32_t> asWords(const T* data, size_t count) {
    static_assert(sizeof(T) == 4);
    return {reinterpret_cast<const uint32_t*>(data), count};
}
}  // namespace

#define FXRT_CHECK_HANDLE(h)                                                                      \
    if (!(h).valid() || (h).index >= desc().parameters.size()) {                                  \
        reportOnce(m_diagnostics, Severity::Error, {}, "set: invalid parameter handle (name not found?)"); \
        return false;                                                                             \
    }

static bool storeResult(Diagnostics& diags, const ParameterDesc& p, const std::string& error) {
    if (error.empty()) return true;
    reportOnce(diags, Severity::Error, p.location, error);
    return false;
}

bool Effect::set(ParameterHandle h, std::span<const float> values) {
    FXRT_CHECK_HANDLE(h);
    return storeResult(m_diagnostics, desc().parameters[h.index],
                       m_impl->store.set(h.index, ParameterStore::Source::Float, asWords(values.data(), values.size())));
}
bool Effect::set(ParameterHandle h, std::span<const int32_t> values) {
    FXRT_CHECK_HANDLE(h);
    return storeResult(m_diagnostics, desc().parameters[h.index],
                       m_impl->store.set(h.index, ParameterStore::Source::Int, asWords(values.data(), values.size())));
}
bool Effect::set(ParameterHandle h, float v) { return set(h, std::span<const float>(&v, 1)); }
bool Effect::set(ParameterHandle h, const glm::vec2& v) { return set(h, std::span<const float>(&v[0], 2)); }
bool Effect::set(ParameterHandle h, const glm::vec3& v) { return set(h, std::span<const float>(&v[0], 3)); }
bool Effect::set(ParameterHandle h, const glm::vec4& v) { return set(h, std::span<const float>(&v[0], 4)); }
bool Effect::set(ParameterHandle h, const glm::mat4& m) {
    FXRT_CHECK_HANDLE(h);
    if (!(h.type.rows == 4 && h.type.columns == 4 && h.type.arraySize == 0))
        return storeResult(m_diagnostics, desc().parameters[h.index],
                           fmt::format("parameter '{}' is not a float4x4; a glm::mat4 does not fit", desc().parameters[h.index].name));
    return set(h, std::span<const float>(&m[0][0], 16));
}
bool Effect::set(ParameterHandle h, const glm::mat3& m) {
    FXRT_CHECK_HANDLE(h);
    if (!(h.type.rows == 3 && h.type.columns == 3 && h.type.arraySize == 0))
        return storeResult(m_diagnostics, desc().parameters[h.index],
                           fmt::format("parameter '{}' is not a float3x3; a glm::mat3 does not fit", desc().parameters[h.index].name));
    return set(h, std::span<const float>(&m[0][0], 9));
}
bool Effect::set(ParameterHandle h, int32_t v) { return set(h, std::span<const int32_t>(&v, 1)); }
bool Effect::set(ParameterHandle h, bool v) {
    FXRT_CHECK_HANDLE(h);
    if (h.type.base != BaseType::Bool)
        return storeResult(m_diagnostics, desc().parameters[h.index],
                           fmt::format("parameter '{}' is not a bool", desc().parameters[h.index].name));
    const int32_t i = v ? 1 : 0;
    return set(h, std::span<const int32_t>(&i, 1));
}

std::optional<Value> Effect::get(ParameterHandle h) const {
    if (!h.valid() || h.index >= desc().parameters.size()) return std::nullopt;
    return m_impl->store.get(h.index);
}

void Effect::bindSemantics(const FrameContext& frame) {
    const glm::uvec2 viewport = frameViewport(frame, *m_device);
    m_impl->lastViewport = viewport;
    for (const auto& [index, binding] : m_impl->semantics) {
        const std::vector<float> v =
            hostBoundValue(binding, desc().parameters[index].type, m_impl->store.words(index), frame, viewport);
        const std::string error = m_impl->store.set(index, ParameterStore::Source::Float, asWords(v.data(), v.size()));
        if (!error.empty()) reportOnce(m_diagnostics, Severity::Error, desc().parameters[index].location, "semantic binding: " + error);
    }
    for (const PixelToTexelConversion& c : m_impl->pixelToTexel) {
        const std::span<const uint32_t> pixels = m_impl->store.words(c.source);
        const uint32_t columns = desc().parameters[c.target].type.columns;
        std::vector<float> texels(pixels.size());
        for (size_t k = 0; k < pixels.size(); ++k) {
            std::memcpy(&texels[k], &pixels[k], 4);
            if (k % columns < 2) texels[k] /= float(std::max(1u, k % columns == 0 ? viewport.x : viewport.y));
        }
        m_impl->store.set(c.target, ParameterStore::Source::Float, asWords(texels.data(), texels.size()));
    }
}

std::optional<HostBinding> Effect::hostBinding(ParameterHandle handle) const {
    for (const auto& [index, binding] : m_impl->semantics)
        if (handle && index == handle.index) return binding;
    return std::nullopt;
}

bool Effect::releaseHostBinding(ParameterHandle handle) {
    auto& bound = m_impl->semantics;
    const auto it = std::find_if(bound.begin(), bound.end(), [&](const auto& s) { return handle && s.first == handle.index; });
    if (it == bound.end()) return false;
    bound.erase(it);
    return true;
}

std::vector<std::string> Effect::boundSemanticParameters() const {
    std::vector<std::string> names;
    for (const auto& s : m_impl->semantics) names.push_back(desc().parameters[s.first].name);
    return names;
}

uint32_t Effect::copyParameterValuesFrom(const Effect& previous) {
    uint32_t copied = 0;
    const auto& params = desc().parameters;
    for (uint32_t i = 0; i < params.size(); ++i) {
        const uint32_t j = previous.desc().findParameter(params[i].name);
        if (j == kNoIndex || !(previous.desc().parameters[j].type == params[i].type) || !params[i].type.isNumeric()) continue;
        const auto words = previous.m_impl->store.words(j);
        const bool isFloat = params[i].type.base == BaseType::Float || params[i].type.base == BaseType::Half;
        if (m_impl->store.set(i, isFloat ? ParameterStore::Source::Float : ParameterStore::Source::Int, words).empty()) ++copied;
    }
    for (size_t i = 0; i < previous.desc().textures.size(); ++i) {
        const TextureSlot& old = previous.m_impl->textures[i];
        const std::string& name = previous.desc().textures[i].name;
        if (old.host) copied += setTexture(name, old.host) ? 1 : 0;
        else if (!old.hostPath.empty()) copied += setTexture(name, old.hostPath) ? 1 : 0;
    }
    return copied;
}

static uint32_t textureIndexFor(const EffectDesc& desc, std::string_view name) {
    uint32_t t = desc.findTexture(name);
    if (t == kNoIndex) {
        const uint32_t s = desc.findSampler(name);
        if (s != kNoIndex) t = desc.samplers[s].texture;
    }
    return t;
}

std::vector<uint32_t> Effect::texturesMissingTheirFile() const {
    std::vector<uint32_t> missing;
    for (size_t i = 0; i < m_impl->textures.size(); ++i) {
        const TextureSlot& slot = m_impl->textures[i];
        if (slot.fileFailed && !slot.host && !slot.hostFile) missing.push_back(uint32_t(i));
    }
    return missing;
}

TextureHandle Effect::texture(std::string_view name) const { return TextureHandle{textureIndexFor(desc(), name)}; }

TextureHandle Effect::texture(uint32_t index) const {
    return TextureHandle{index < m_impl->textures.size() ? index : kNoIndex};
}

// The handle for a name-based call; a missing name is an error the host sees once.
TextureHandle Effect::textureOrReport(std::string_view name) {
    const TextureHandle h = texture(name);
    if (!h)
        reportOnce(m_diagnostics, Severity::Error, {}, fmt::format("setTexture: the effect has no texture or sampler '{}'", name));
    return h;
}

bool Effect::setTexture(std::string_view name, const std::string& path) {
    const TextureHandle h = textureOrReport(name);
    return h && setTexture(h, path);
}

bool Effect::setTexture(TextureHandle handle, const std::string& path) {
    if (!handle || handle.index >= m_impl->textures.size()) return false;
    const uint32_t t = handle.index;
    TextureSlot& slot = m_impl->textures[t];
    fs::path p(path);
    if (p.is_relative() && !desc().path.empty()) p = fs::absolute(fs::path(desc().path)).parent_path() / p;
    LoadedTexture lt = loadTextureFile(*m_device, p.string(), slot.kind);
    slot.hostPath = path;
    slot.host = 0;
    if (!lt.texture) {
        reportOnce(m_diagnostics, Severity::Error, desc().textures[t].location,
                   fmt::format("texture '{}': {}; using the error texture", desc().textures[t].name, lt.error));
        slot.hostFile.reset();
        slot.own.reset();
        slot.error = true;
        m_impl->framebuffers.clear();
        return false;
    }
    slot.hostFile = std::move(lt.texture);
    slot.error = false;
    return true;
}

bool Effect::setTexture(std::string_view name, uint32_t glTexture) {
    const TextureHandle h = textureOrReport(name);
    return h && setTexture(h, glTexture);
}

bool Effect::setTexture(TextureHandle handle, uint32_t glTexture) {
    if (!handle || handle.index >= m_impl->textures.size()) return false;
    TextureSlot& slot = m_impl->textures[handle.index];
    slot.host = glTexture;
    slot.hostPath.clear();
    slot.hostFile.reset();
    if (glTexture == 0) slot.error = !slot.own;
    else slot.error = false;
    if (slot.renderTarget) m_impl->framebuffers.clear();  // the host replaces a target
    return true;
}

void Effect::setTexturelessSamplerImage(uint32_t glTexture) { m_impl->texturelessSamplerImage = glTexture; }

uint32_t Effect::textureObject(std::string_view name) const {
    const uint32_t t = textureIndexFor(desc(), name);
    if (t == kNoIndex) return 0;
    return m_impl->textures[t].name(*m_device, m_impl->textures[t].kind);
}

bool Effect::usesErrorTexture(std::string_view name) const {
    const uint32_t t = textureIndexFor(desc(), name);
    if (t == kNoIndex) return false;
    const TextureSlot& s = m_impl->textures[t];
    return !s.host && !s.hostFile && !s.own;
}

std::vector<uint8_t> Effect::readRenderTarget(std::string_view name, uint32_t layer, uint32_t* width, uint32_t* height) {
    const uint32_t t = desc().findTexture(name);
    if (t == kNoIndex || !m_impl->textures[t].renderTarget || m_impl->textures[t].depth) return {};
    TextureSlot& slot = m_impl->textures[t];
    if (!slot.own && !slot.host) return {};
    const GLuint tex = slot.host ? slot.host : slot.own.name();
    const Functions& gl = m_device->functions();
    Object fbo = m_device->createFramebuffer();
    if (slot.target == GL_TEXTURE_2D) gl.NamedFramebufferTexture(fbo.name(), GL_COLOR_ATTACHMENT0, tex, 0);
    else gl.NamedFramebufferTextureLayer(fbo.name(), GL_COLOR_ATTACHMENT0, tex, 0, GLint(layer));
    if (width) *width = slot.width;
    if (height) *height = slot.height;
    return readFramebufferRgba8(*m_device, fbo.name(), slot.width, slot.height);
}

std::vector<std::string> Effect::programKeys() const {
    std::vector<std::string> keys;
    for (const Technique& t : m_techniques)
        for (const Pass& p : t.m_passes)
            if (p.runnable() && !p.m_programKey.empty() &&
                std::find(keys.begin(), keys.end(), p.m_programKey) == keys.end())
                keys.push_back(p.m_programKey);
    return keys;
}

std::vector<std::pair<std::string, uint32_t>> Effect::releaseLinkedPrograms() {
    std::vector<std::pair<std::string, uint32_t>> released;
    std::map<const Object*, long> uses;  // passes of this effect holding each program
    for (const Technique& t : m_techniques)
        for (const Pass& p : t.m_passes)
            if (p.m_program) ++uses[p.m_program.get()];
    for (Technique& t : m_techniques)
        for (Pass& p : t.m_passes) {
            if (!p.m_linkedHere || !p.m_program) continue;
            // Held by some other effect of this Device too: not this effect's to give away.
            if (p.m_program.use_count() != uses[p.m_program.get()]) continue;
            std::shared_ptr<Object> program = p.m_program;
            const uint32_t name = program->release();
            if (name) released.emplace_back(p.m_programKey, name);
            // Every pass of this effect sharing it stops using it.
            for (Technique& t2 : m_techniques)
                for (Pass& p2 : t2.m_passes)
                    if (p2.m_program == program) p2.m_program.reset();
        }
    return released;
}

Diagnostics Effect::takeDiagnostics() {
    Diagnostics d = std::move(m_diagnostics);
    m_diagnostics = Diagnostics();
    return d;
}

}  // namespace fxrt::gl
