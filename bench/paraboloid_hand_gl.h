// paraboloid_bench's hand-written GL baseline: every map-generation method of the
// showcase, and the frame around it, issued by raw GL calls (through fxrt's GL function
// table; the benchmark is the one place outside src/fxrt/gl that issues GL calls, to have
// something to compare with) with the same meshes, targets, states, clears, draw order and
// per-draw uniform updates as fxrt.
//
// Two shader sources:
//   Own   GLSL written here, doing the same math as the effects' HLSL (the same shading
//         with the light read from uniforms, the same per-pixel hemisphere clip, per-pass
//         constants baked in as fxrt's uniform arguments are): fxrt / Own is the whole
//         cost of going through fxrt, cross-compiled shaders included.
//   OwnConstantLight  Own with the light baked in as constants instead of uniforms (the
//         first baseline did this): shows what per-pixel uniform light math costs.
//   Fxrt  the GLSL fxrt generated for the same passes, taken from the loaded effect, with
//         its uniform block filled by the compiled layout: fxrt / Fxrt is the runtime's
//         own overhead (apply, parameter upload, state cache) and nothing else.
#pragma once

#include <array>
#include <cstdint>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "fxrt/gl/device.h"
#include "fxrt/gl/effect.h"
#include "fxrt/scene/sample_scene.h"

namespace fxrt::showcase::bench {

enum class HandShaders : uint8_t { Own, OwnConstantLight, Fxrt };

// The showcase's generation methods (ShowcaseRenderer's techniques), one per row.
// ParaboloidClipped: the guard band cut by gl_ClipDistance instead of a discard.
// ParaboloidSelective: per object the guard-band pass or the subdividing pass, by
// fxrt::sphereNeedsSubdivision, as ShowcaseRenderer's Selective generation.
// ParaboloidChunked: ShowcaseRenderer's Chunked generation (the objects that need subdivision
// drawn chunk by chunk, fxrt::splitMeshIntoChunks at 128 triangles).
enum class HandMethod : uint8_t { ParaboloidTwoPass, ParaboloidGuard, ParaboloidSubdivided, ParaboloidAtlas, CubeSixPass, CubeLayered, Sphere,
                                  ParaboloidSelective, ParaboloidClipped, ParaboloidChunked };

struct HandSizes {
    uint32_t paraboloid = 512, cube = 256, sphere = 512, width = 960, height = 640;
};

// The fxrt effects whose GLSL (HandShaders::Fxrt) and parameter defaults the hand side uses.
struct HandEffects {
    const gl::Effect* paraboloid = nullptr;
    const gl::Effect* cube = nullptr;
    const gl::Effect* sphere = nullptr;
};

class HandGl {
public:
    // Empty (with `error` set) when a program does not compile or link.
    static std::unique_ptr<HandGl> create(gl::Device& device, const SampleScene& scene, const HandSizes& sizes,
                                          const HandEffects& effects, HandShaders shaders, std::string& error);
    ~HandGl();

    // hostCull: skip objects wholly behind a paraboloid hemisphere / outside a cube face,
    // with fxrt::scene's tests as the showcase renderer does.
    // Whether this side has programs for the method (all of them, today).
    bool supports(HandMethod method) const;
    void generate(HandMethod method, const glm::mat4& basis, bool hostCull);
    // Draw order of every pass: scene order, or fxrt::frontToBackOrder from the reflector.
    void setFrontToBack(bool enabled, glm::vec3 reflectorCentre) { m_frontToBack = enabled; m_centre = reflectorCentre; }
    // ParaboloidSelective's bow threshold (ShowcaseRenderer's RendererOptions::subdivisionBowTexels).
    void setSubdivisionBowTexels(float texels) { m_bowTexels = texels; }
    void drawFrame(HandMethod method, const glm::mat4& basis, const glm::mat4& viewProjection, const glm::mat4& reflectorWorld,
                   glm::vec3 eye);
    // RGBA8 of a generated map: "FrontMap", "BackMap", "ParaboloidAtlas", "SphereMap", "EnvCube" (layer = face).
    std::vector<uint8_t> readMap(const std::string& texture, uint32_t layer = 0) const;
    std::vector<uint8_t> readFrame() const;

private:
    struct Program;
    struct PassSpec;
    struct Block;
    struct GpuMesh;
    HandGl(gl::Device& device, const SampleScene& scene, const HandSizes& sizes, HandShaders shaders);
    bool build(const HandEffects& effects, std::string& error);
    std::vector<PassSpec> passes(HandMethod method) const;
    const Program& reflectorProgram(HandMethod method) const;
    void runPass(const PassSpec& pass, const glm::mat4& basis, const glm::mat4* viewProjection, int hemisphere, int face);
    void drawMesh(const Program& program, uint32_t mesh);
    uint32_t upload(const MeshData& mesh);  // a GpuMesh; its index in m_meshes
    GLuint framebuffer(const std::string& color, int layer);
    void bindTextures(const Program& program);

    const gl::Functions& m_gl;
    gl::Device& m_device;
    const SampleScene& m_scene;
    HandSizes m_sizes;
    HandShaders m_shaders;
    std::map<std::string, std::unique_ptr<Program>> m_programs;  // by "technique.pass"
    std::map<std::string, GLuint> m_textures;                    // by the effects' texture names
    std::map<std::string, GLuint> m_framebuffers;                // by "texture[layer]"
    std::vector<std::unique_ptr<GpuMesh>> m_meshes;
    std::unique_ptr<Block> m_blocks[3];                          // per effect (paraboloid, cube, sphere)
    GLuint m_border = 0, m_clamp = 0;
    bool m_frontToBack = false;
    glm::vec3 m_centre{0.0f};
    float m_bowTexels = 0.25f;
    std::vector<float> m_longestEdge;  // per mesh
    std::vector<std::vector<MeshChunk>> m_chunks;        // per mesh (ParaboloidChunked)
    std::vector<std::vector<uint32_t>> m_chunkMeshes;    // per mesh, its chunks' GpuMeshes (none: one chunk)
};

}  // namespace fxrt::showcase::bench
