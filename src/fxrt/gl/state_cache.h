// fxrt gl: the state cache, the only writer of GL state in fxrt.
//
// It remembers what is bound and set, and skips a call that would not change anything;
// callsIssued()/callsSkipped() count both (the benchmark's "redundant state calls on a
// repeated frame" is what reaches GL although nothing changed: target 0). After foreign GL
// code (ImGui, a host's own drawing) call invalidate(): every entry becomes unknown and the
// next set is issued. Owned by a Device; one per GL context.
#pragma once

#include <array>
#include <cstdint>
#include <optional>

#include "fxrt/gl/gl_functions.h"
#include "fxrt/gl/pipeline_state.h"

namespace fxrt::gl {

class StateCache {
public:
    static constexpr uint32_t kTextureUnits = 32;
    static constexpr uint32_t kUniformBufferBindings = 16;
    static constexpr uint32_t kMaxClipDistances = 8;  // GL's minimum GL_MAX_CLIP_DISTANCES

    explicit StateCache(const Functions& gl) : m_gl(gl) {}

    void setPipeline(const PipelineState& state);
    // GL's front-face winding: setPipeline sets D3D's (d3dFrontFaceWinding); a host mesh seen
    // from inside (Pass::drawHostMesh) is drawn with the other one.
    void setFrontFace(GLenum winding);
    void useProgram(GLuint program);
    void bindVertexArray(GLuint vao);
    void bindDrawFramebuffer(GLuint fbo);
    void bindReadFramebuffer(GLuint fbo);
    void setViewport(GLint x, GLint y, GLsizei width, GLsizei height);
    void bindTexture(uint32_t unit, GLuint texture);  // glBindTextureUnit
    void bindSampler(uint32_t unit, GLuint sampler);
    void bindUniformBuffer(uint32_t binding, GLuint buffer, GLintptr offset, GLsizeiptr size);
    // For clears: colour/depth/stencil writes fully on and scissor off (clears obey them).
    void prepareForClear();

    // Forget everything: the next set of each state is issued.
    void invalidate();
    // A deleted GL name must not stay "bound" here (GL reuses names).
    void forgetTexture(GLuint name);
    void forgetSampler(GLuint name);
    void forgetBuffer(GLuint name);
    void forgetFramebuffer(GLuint name);
    void forgetVertexArray(GLuint name);
    void forgetProgram(GLuint name);

    uint64_t callsIssued() const { return m_issued; }
    uint64_t callsSkipped() const { return m_skipped; }
    void resetCounters() { m_issued = m_skipped = 0; }

    GLuint boundDrawFramebuffer() const { return m_e.m_drawFramebuffer.value_or(0); }

private:
    template <class T, class F>
    void set(std::optional<T>& cached, const T& value, F&& issue) {
        if (cached && *cached == value) { ++m_skipped; return; }
        cached = value;
        ++m_issued;
        issue();
    }
    void setCap(std::optional<bool>& cached, GLenum cap, bool on);

    const Functions& m_gl;
    uint64_t m_issued = 0, m_skipped = 0;

    struct BufferRange { GLuint buffer; GLintptr offset; GLsizeiptr size; bool operator==(const BufferRange&) const = default; };
    struct StencilFunc { GLenum func; GLint ref; GLuint mask; bool operator==(const StencilFunc&) const = default; };
    struct StencilOps { GLenum fail, depthFail, pass; bool operator==(const StencilOps&) const = default; };
    struct Entries {
        std::optional<GLuint> m_program, m_vao, m_drawFramebuffer, m_readFramebuffer;
        std::optional<std::array<GLint, 4>> m_viewport;
        std::array<std::optional<GLuint>, kTextureUnits> m_textures{}, m_samplers{};
        std::array<std::optional<BufferRange>, kUniformBufferBindings> m_uniformBuffers{};

        std::optional<bool> m_cullEnable, m_depthTest, m_depthClamp, m_polygonOffsetFill, m_polygonOffsetLine,
            m_polygonOffsetPoint, m_scissorTest, m_alphaToCoverage, m_stencilTest, m_framebufferSrgb;
        std::optional<GLenum> m_cullFace, m_frontFace, m_polygonMode, m_depthFunc;
        std::optional<bool> m_depthWrite;
        std::optional<uint8_t> m_clipDistances;
        std::optional<std::array<float, 2>> m_polygonOffset;
        std::optional<std::array<GLenum, 4>> m_blendFunc;
        std::optional<std::array<GLenum, 2>> m_blendEquation;
        std::optional<std::array<float, 4>> m_blendColor;
        std::optional<std::array<bool, 8>> m_blend;
        std::optional<std::array<uint8_t, 8>> m_colorMask;
        std::optional<StencilFunc> m_stencilFuncFront, m_stencilFuncBack;
        std::optional<StencilOps> m_stencilOpFront, m_stencilOpBack;
        std::optional<GLuint> m_stencilWriteFront, m_stencilWriteBack;
    };
    Entries m_e;
};

}  // namespace fxrt::gl
