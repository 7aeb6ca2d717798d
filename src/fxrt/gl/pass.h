// fxrt gl: one pass of a technique: its linked program and its whole resolved state.
//
// apply(frame) sets EVERYTHING the pass depends on through the state cache: program, every
// render state (unset = D3D9 default), sampler objects and textures per unit, parameter
// block buffers, render target (the pass's PassTargets FBO, cleared as declared, layered
// when layer = -1 on an array/cube target) or the host target, and the viewport; so nothing
// leaks from a previous pass. It also binds semantic parameters from the frame.
// draw(mesh) uploads changed parameters, binds the mesh's VAO for this pass's vertex
// inputs and draws. Problems (not runnable, missing mesh semantic, GL errors in debug
// mode) are returned as false and recorded in the Effect's diagnostics, naming the pass.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include <glm/vec2.hpp>

#include "fxrt/compile/compiled_effect.h"
#include "fxrt/gl/frame_context.h"
#include "fxrt/gl/gl_object.h"

namespace fxrt::gl {

class Effect;
class Mesh;
// gl/pipeline_state.h: the resolved GL state, kept out of this header so that the effect
// API (gl/effect.h) does not bring the GL headers to every host.
struct PipelineState;

class Pass {
public:
    const std::string& name() const { return m_desc->name; }
    const PassDesc& desc() const { return *m_desc; }
    const CompiledPass& compiled() const { return *m_compiled; }
    bool runnable() const { return m_program && m_program->name() != 0; }
    // The GL program (0 when the pass did not link); shared with other effects' passes that
    // link the same shaders with the same bindings (Device::sharedProgram).
    uint32_t program() const { return m_program ? m_program->name() : 0; }
    const PipelineState& pipelineState() const { return *m_pipeline; }
    // What Device::sharedProgram knows its program by ("" when the pass has no shaders).
    const std::string& programKey() const { return m_programKey; }

    bool apply(const FrameContext& frame);
    // As apply(frame), drawing into `inherited` (a technique Script's current targets) when
    // the pass declares no targets of its own; nullptr: the frame's host target.
    bool apply(const FrameContext& frame, const PassTargets* inherited);
    // The targets this pass names itself (pass Script), else nullptr (it draws where it is told).
    const PassTargets* ownTargets() const {
        return m_desc->targets && !m_desc->targets->keepCurrentTargets ? &*m_desc->targets : nullptr;
    }
    // Uploads changed parameters (draw() does this itself; call it after setting
    // parameters between apply() and foreign draws).
    void commit();
    bool draw(const Mesh& mesh);
    // Whether an int/uint vertex input reads a texture coordinate (D3D10's `uint2 tex :
    // TEXTURE0`): a full-screen quad then feeds it texel coordinates (Device::texelQuad).
    bool readsIntegerTexcoords() const;
    // The size of what the last apply() bound to draw into (its targets, else the host's).
    glm::uvec2 targetSize() const { return m_targetSize; }
    // Draws vertexCount vertices with no vertex inputs (shaders using SV_VertexID).
    bool drawVertices(uint32_t vertexCount);
    // Four attribute-less vertices as a triangle strip: what a host draws for a vertex shader
    // that makes a full-screen quad from SV_VertexID (CompiledPass::ScreenSpace::FromVertexId).
    bool drawVertexIdQuad();

    Pass(Pass&&) noexcept;
    Pass& operator=(Pass&&) noexcept;
    ~Pass();

private:
    friend class Effect;
    friend class Technique;
    Pass();
    bool bindVertexArray(const Mesh& mesh);
    bool afterDraw(const char* what);
    bool drawAttributeless(uint32_t glMode, uint32_t vertexCount, const char* what);
    std::string where() const;

    Effect* m_effect = nullptr;
    const PassDesc* m_desc = nullptr;
    const CompiledPass* m_compiled = nullptr;
    std::string m_techniqueName;
    std::shared_ptr<Object> m_program;
    std::string m_programKey;     // Device::sharedProgram key ("" when the pass has no shaders)
    bool m_linkedHere = false;    // m_program was linked by this effect's create()
    Object m_emptyVao;
    std::unique_ptr<PipelineState> m_pipeline;  // never null
    uint32_t m_layoutId = 0;
    struct Input { uint32_t location; std::string semantic; ValueType type; std::string name; };
    std::vector<Input> m_inputs;
    struct SamplerUnit { uint32_t unit; uint32_t sampler; uint32_t texture; TextureKind kind; };
    std::vector<SamplerUnit> m_samplerUnits;
    std::vector<uint32_t> m_blocks;  // ParameterBlockLayout indices this program uses
    glm::uvec2 m_targetSize{0, 0};
    bool m_badTargets = false;  // a declared target is not a render target (reported at create)
};

}  // namespace fxrt::gl
