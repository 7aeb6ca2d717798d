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
#include <array>
#include <memory>
#include <optional>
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
    // The vertex inputs (semantics) `mesh` has no data for and that a host can only feed
    // D3D9's constant (0,0,0,1): not a matrix, skinning data, a colour or a point size, and
    // no stream a previewing host substitutes (bindVertexArray). A technique whose geometry
    // depends on them (a morph-target index, a sprite stream) draws nothing recognisable.
    std::vector<std::string> inputsWithoutData(const Mesh& mesh) const;
    // Uploads changed parameters (draw() does this itself; call it after setting
    // parameters between apply() and foreign draws).
    void commit();
    bool draw(const Mesh& mesh);
    // Draws the host's mesh for Draw=Geometry (ScriptHost::drawGeometry) the way the
    // application would have supplied it. The built-in meshes and --mesh files are wound
    // outward; content drawn from inside its mesh (a skybox, a room, a cube-map capture)
    // ships an inward-wound one. So the first draw of a pass that culls faces with the stencil
    // test off (z-fail shadow volumes rely on both windings as they are) and a depth test that
    // passes nearer fragments (not an x-ray pass's GREATER) counts its samples:
    // when none passes and the same draw with the front face flipped passes some, every
    // triangle faced away from the camera, which is inside the mesh, and the pass draws it
    // with the front face flipped from then on (a note says so). Decided once per pass; later
    // frames cost no query.
    bool drawHostMesh(const Mesh& mesh);
    // Whether an int/uint vertex input reads a texture coordinate (D3D10's `uint2 tex :
    // TEXTURE0`): a full-screen quad then feeds it texel coordinates (Device::texelQuad).
    bool readsIntegerTexcoords() const { return m_readsIntegerTexcoords; }
    // Whether the host draws this pass a full-screen quad (Draw=Buffer, or a vertex shader
    // that transforms nothing: CompiledPass::screenSpace) rather than its mesh.
    bool drawsHostQuad() const;
    // Whether it samples a 2D sampler that names no texture (Effect::setTexturelessSamplerImage).
    bool samplesWithoutTexture() const;
    // The size of what the last apply() bound to draw into (its targets, else the host's).
    glm::uvec2 targetSize() const { return m_targetSize; }
    // Draws vertexCount vertices with no vertex inputs (shaders using SV_VertexID).
    bool drawVertices(uint32_t vertexCount);
    // The full-screen quad of a pass whose vertex shader transforms nothing
    // (CompiledPass::ScreenSpace::ClipSpace), in the space that vertex shader takes its
    // positions in: measured once by transform feedback of three probe positions through it.
    // A shader written for a fixed pixel space (`(Pos.x - 640) / 640`, XNA's SpaceWar) gets
    // its quad in those pixels; one that passes positions through gets the device's quad.
    const Mesh& screenQuad();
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
    bool findIntegerTexcoords() const;  // from the inputs, once at load (readsIntegerTexcoords)
    bool drawAttributeless(uint32_t glMode, uint32_t vertexCount, const char* what);
    // Where the vertex shader puts probe positions (0,0), (1,0), (0,1), (1,1) in normalised
    // device coordinates (x, y after the divide by w); nullopt when it cannot be measured.
    std::optional<std::array<float, 8>> probeScreenMapping();
    // Whether a draw of this pass that passes no samples may be one seen from inside its mesh.
    bool mayBeSeenFromInside(const Mesh& mesh) const;
    // draw(mesh) inside an occlusion query; anySamples: whether a sample passed.
    bool drawCountingSamples(const Mesh& mesh, const Object& query, bool& anySamples);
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
    std::unique_ptr<Mesh> m_screenQuad;  // screenQuad() in the vertex shader's space, once measured
    bool m_screenQuadProbed = false;
    glm::uvec2 m_targetSize{0, 0};
    bool m_readsIntegerTexcoords = false;
    bool m_badTargets = false;  // a declared target is not a render target (reported at create)
    enum class HostMeshFacing : uint8_t { Undecided, Outward, Inward };
    HostMeshFacing m_hostMeshFacing = HostMeshFacing::Undecided;  // drawHostMesh's decision
};

}  // namespace fxrt::gl
