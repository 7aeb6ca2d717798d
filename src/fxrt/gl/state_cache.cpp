#include "fxrt/gl/state_cache.h"

#include <algorithm>

namespace fxrt::gl {

void StateCache::setCap(std::optional<bool>& cached, GLenum cap, bool on) {
    set(cached, on, [&] { on ? m_gl.Enable(cap) : m_gl.Disable(cap); });
}

void StateCache::setFrontFace(GLenum winding) {
    set(m_e.m_frontFace, winding, [&] { m_gl.FrontFace(winding); });
}

void StateCache::setPipeline(const PipelineState& p) {
    setCap(m_e.m_cullEnable, GL_CULL_FACE, p.cullEnable);
    if (p.cullEnable) set(m_e.m_cullFace, p.cullFace, [&] { m_gl.CullFace(p.cullFace); });
    setFrontFace(d3dFrontFaceWinding());
    set(m_e.m_polygonMode, p.polygonMode, [&] { m_gl.PolygonMode(GL_FRONT_AND_BACK, p.polygonMode); });

    setCap(m_e.m_depthTest, GL_DEPTH_TEST, p.depthTest);
    // GL ignores depth writes with the test off, as D3D does with ZEnable false.
    set(m_e.m_depthWrite, p.depthWrite, [&] { m_gl.DepthMask(p.depthWrite ? GL_TRUE : GL_FALSE); });
    if (p.depthTest) set(m_e.m_depthFunc, p.depthFunc, [&] { m_gl.DepthFunc(p.depthFunc); });
    setCap(m_e.m_depthClamp, GL_DEPTH_CLAMP, p.depthClamp);
    set(m_e.m_clipDistances, p.clipDistances, [&] {
        for (uint32_t i = 0; i < kMaxClipDistances; ++i)
            i < p.clipDistances ? m_gl.Enable(GL_CLIP_DISTANCE0 + i) : m_gl.Disable(GL_CLIP_DISTANCE0 + i);
    });

    const bool offset = p.polygonOffsetFactor != 0.0f || p.polygonOffsetUnits != 0.0f;
    setCap(m_e.m_polygonOffsetFill, GL_POLYGON_OFFSET_FILL, offset);
    setCap(m_e.m_polygonOffsetLine, GL_POLYGON_OFFSET_LINE, offset);
    setCap(m_e.m_polygonOffsetPoint, GL_POLYGON_OFFSET_POINT, offset);
    if (offset)
        set(m_e.m_polygonOffset, std::array<float, 2>{p.polygonOffsetFactor, p.polygonOffsetUnits},
            [&] { m_gl.PolygonOffset(p.polygonOffsetFactor, p.polygonOffsetUnits); });

    setCap(m_e.m_scissorTest, GL_SCISSOR_TEST, p.scissorTest);

    // Every draw buffer alike with the unindexed calls; the indexed ones where targets differ.
    set(m_e.m_blend, p.blend, [&] {
        if (std::all_of(p.blend.begin(), p.blend.end(), [&](bool b) { return b == p.blend[0]; })) {
            p.blend[0] ? m_gl.Enable(GL_BLEND) : m_gl.Disable(GL_BLEND);
        } else {
            for (GLuint i = 0; i < p.blend.size(); ++i) p.blend[i] ? m_gl.Enablei(GL_BLEND, i) : m_gl.Disablei(GL_BLEND, i);
        }
    });
    if (p.anyBlend()) {
        set(m_e.m_blendFunc, std::array<GLenum, 4>{p.srcRgb, p.dstRgb, p.srcAlpha, p.dstAlpha},
            [&] { m_gl.BlendFuncSeparate(p.srcRgb, p.dstRgb, p.srcAlpha, p.dstAlpha); });
        set(m_e.m_blendEquation, std::array<GLenum, 2>{p.equationRgb, p.equationAlpha},
            [&] { m_gl.BlendEquationSeparate(p.equationRgb, p.equationAlpha); });
        set(m_e.m_blendColor, p.blendColor,
            [&] { m_gl.BlendColor(p.blendColor[0], p.blendColor[1], p.blendColor[2], p.blendColor[3]); });
    }
    set(m_e.m_colorMask, p.colorMask, [&] {
        auto bit = [](uint8_t mask, int b) -> GLboolean { return (mask & (1 << b)) != 0; };
        if (std::all_of(p.colorMask.begin(), p.colorMask.end(), [&](uint8_t m) { return m == p.colorMask[0]; })) {
            m_gl.ColorMask(bit(p.colorMask[0], 0), bit(p.colorMask[0], 1), bit(p.colorMask[0], 2), bit(p.colorMask[0], 3));
        } else {
            for (GLuint i = 0; i < p.colorMask.size(); ++i)
                m_gl.ColorMaski(i, bit(p.colorMask[i], 0), bit(p.colorMask[i], 1), bit(p.colorMask[i], 2), bit(p.colorMask[i], 3));
        }
    });
    setCap(m_e.m_alphaToCoverage, GL_SAMPLE_ALPHA_TO_COVERAGE, p.alphaToCoverage);

    setCap(m_e.m_stencilTest, GL_STENCIL_TEST, p.stencilTest);
    // The write mask also governs clears, so it is set even with the test off.
    set(m_e.m_stencilWriteFront, p.stencilFront.writeMask, [&] { m_gl.StencilMaskSeparate(GL_FRONT, p.stencilFront.writeMask); });
    set(m_e.m_stencilWriteBack, p.stencilBack.writeMask, [&] { m_gl.StencilMaskSeparate(GL_BACK, p.stencilBack.writeMask); });
    if (p.stencilTest) {
        auto face = [&](GLenum glFace, const StencilFaceState& f, std::optional<StencilFunc>& func, std::optional<StencilOps>& ops) {
            set(func, StencilFunc{f.func, f.ref, f.mask}, [&] { m_gl.StencilFuncSeparate(glFace, f.func, f.ref, f.mask); });
            set(ops, StencilOps{f.fail, f.depthFail, f.pass}, [&] { m_gl.StencilOpSeparate(glFace, f.fail, f.depthFail, f.pass); });
        };
        face(GL_FRONT, p.stencilFront, m_e.m_stencilFuncFront, m_e.m_stencilOpFront);
        face(GL_BACK, p.stencilBack, m_e.m_stencilFuncBack, m_e.m_stencilOpBack);
    }
    setCap(m_e.m_framebufferSrgb, GL_FRAMEBUFFER_SRGB, p.framebufferSrgb);
}

void StateCache::prepareForClear() {
    set(m_e.m_colorMask, PipelineState{}.colorMask, [&] { m_gl.ColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE); });
    set(m_e.m_depthWrite, true, [&] { m_gl.DepthMask(GL_TRUE); });
    set(m_e.m_stencilWriteFront, 0xFFFFFFFFu, [&] { m_gl.StencilMaskSeparate(GL_FRONT, 0xFFFFFFFFu); });
    set(m_e.m_stencilWriteBack, 0xFFFFFFFFu, [&] { m_gl.StencilMaskSeparate(GL_BACK, 0xFFFFFFFFu); });
    setCap(m_e.m_scissorTest, GL_SCISSOR_TEST, false);
    setCap(m_e.m_framebufferSrgb, GL_FRAMEBUFFER_SRGB, false);
}

void StateCache::useProgram(GLuint program) {
    set(m_e.m_program, program, [&] { m_gl.UseProgram(program); });
}

void StateCache::bindVertexArray(GLuint vao) {
    set(m_e.m_vao, vao, [&] { m_gl.BindVertexArray(vao); });
}

void StateCache::bindDrawFramebuffer(GLuint fbo) {
    set(m_e.m_drawFramebuffer, fbo, [&] { m_gl.BindFramebuffer(GL_DRAW_FRAMEBUFFER, fbo); });
}

void StateCache::bindReadFramebuffer(GLuint fbo) {
    set(m_e.m_readFramebuffer, fbo, [&] { m_gl.BindFramebuffer(GL_READ_FRAMEBUFFER, fbo); });
}

void StateCache::setViewport(GLint x, GLint y, GLsizei width, GLsizei height) {
    set(m_e.m_viewport, std::array<GLint, 4>{x, y, width, height}, [&] { m_gl.Viewport(x, y, width, height); });
}

void StateCache::bindTexture(uint32_t unit, GLuint texture) {
    set(m_e.m_textures[unit], texture, [&] { m_gl.BindTextureUnit(unit, texture); });
}

void StateCache::bindSampler(uint32_t unit, GLuint sampler) {
    set(m_e.m_samplers[unit], sampler, [&] { m_gl.BindSampler(unit, sampler); });
}

void StateCache::bindUniformBuffer(uint32_t binding, GLuint buffer, GLintptr offset, GLsizeiptr size) {
    set(m_e.m_uniformBuffers[binding], BufferRange{buffer, offset, size},
        [&] { m_gl.BindBufferRange(GL_UNIFORM_BUFFER, binding, buffer, offset, size); });
}

void StateCache::invalidate() { m_e = Entries{}; }

template <class A>
static void forgetIn(A& entries, GLuint name) {
    for (auto& e : entries)
        if (e && *e == name) e.reset();
}

void StateCache::forgetTexture(GLuint name) { forgetIn(m_e.m_textures, name); }
void StateCache::forgetSampler(GLuint name) { forgetIn(m_e.m_samplers, name); }
void StateCache::forgetBuffer(GLuint name) {
    for (auto& e : m_e.m_uniformBuffers)
        if (e && e->buffer == name) e.reset();
}
void StateCache::forgetFramebuffer(GLuint name) {
    if (m_e.m_drawFramebuffer == name) m_e.m_drawFramebuffer.reset();
    if (m_e.m_readFramebuffer == name) m_e.m_readFramebuffer.reset();
}
void StateCache::forgetVertexArray(GLuint name) {
    if (m_e.m_vao == name) m_e.m_vao.reset();
}
void StateCache::forgetProgram(GLuint name) {
    if (m_e.m_program == name) m_e.m_program.reset();
}

}  // namespace fxrt::gl
