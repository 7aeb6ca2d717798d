// fxrt showcase: the dual paraboloid sample scene rendered through fxrt, headless.
//
// Owned by the showcase; used by the fxrt-showcase program (tools/demo.sh), the benchmark
// (bench/paraboloid_bench.cpp) and the GL tests (tests/showcase). It loads the three
// shipped effects (effects/dual_paraboloid_environment_map.fx, cube_..., sphere_...)
// through the whole pipeline (parse -> compile -> gl::Effect), uploads the scene's meshes
// once, and offers one call per step: generate a map (any technique), draw the frame with
// a method, run a probe, read pictures back. Errors (an effect that does not load,
// compile or run) come back as Diagnostics; nothing prints.
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "fxrt/context/graphics_context.h"
#include "fxrt/core/diagnostic.h"
#include "fxrt/gl/device.h"
#include "fxrt/gl/effect.h"
#include "fxrt/gl/host_target.h"
#include "fxrt/gl/mesh.h"
#include "fxrt/image/image.h"
#include "fxrt/scene/sample_scene.h"

namespace fxrt::showcase {

// Selective: per object, the plain vertex-shader pass (guard band) or the subdividing GS
// pass, by fxrt::sphereNeedsSubdivision (the warp's bow bound) for each map.
// Clipped: Seamless with the guard band cut by a clip distance instead of per pixel.
// Chunked: Selective decided per chunk of each mesh (fxrt::splitMeshIntoChunks, at most
// RendererOptions::chunkTriangles a chunk) for objects that need subdivision as a whole, with
// a GS that splits only the edges that bow (crack-free where plain and subdivided chunks meet).
enum class ParaboloidGeneration : uint8_t { Seed, Seamless, Subdivided, Atlas, Selective, Clipped, Chunked };
enum class ParaboloidLookup : uint8_t { Seed, Seamless, Atlas };
enum class CubeGeneration : uint8_t { SixPass, Layered };
enum class Method : uint8_t { Paraboloid, Cube, Sphere };
enum class ProbeKind : uint8_t { Error, Luminance };

const char* toString(ParaboloidGeneration g);
const char* toString(CubeGeneration g);
const char* toString(Method m);

struct RendererOptions {
    std::string effectsDir;  // folder with the shipped .fx files
    uint32_t width = 960, height = 640;  // the frame
    uint32_t paraboloidSize = 512, cubeSize = 256, sphereSize = 512;
    bool floatMaps = false;  // RGBA32F maps (direction-encoding measurements)
    bool hostCulling = false;  // skip objects wholly behind a hemisphere / outside a cube face
    bool frontToBack = false;  // draw map generations nearest object first (early depth rejection)
    float subdivisionBowTexels = 0.25f;  // Selective: subdivide where the warp may bow an edge further
    uint32_t chunkTriangles = 128;  // Chunked: triangles a chunk at most (read when the scene is set)
    // Chunked: the GS's edge threshold (SubdivisionBowTexels); 0: subdivisionBowTexels. Only
    // the crack test's negative control sets it below the host's (edges of plain chunks split).
    float shaderBowTexels = 0.0f;
    ContextKind context = ContextKind::OSMesa;
};

// A probe's read-back pixels.
struct ProbeImage {
    uint32_t width = 0, height = 0;
    std::vector<uint8_t> rgba;
};

class ShowcaseRenderer {
public:
    // The context is created here (headless) and owned by the renderer.
    static std::unique_ptr<ShowcaseRenderer> create(const RendererOptions& options, Diagnostics& diagnostics);
    ~ShowcaseRenderer();

    // Replaces the environment (meshes + objects; the sky is an object like any other) and
    // the reflector. The default is SampleScene::build().
    void setScene(const SampleScene& scene);
    void setEnvironment(const std::vector<MeshData>& meshes, const std::vector<SceneObject>& objects);
    void setReflectorWorld(const glm::mat4& world);
    void setCamera(const glm::mat4& view, const glm::mat4& projection, glm::vec3 position);
    void setHostCulling(bool enabled) { m_options.hostCulling = enabled; }
    void setFrontToBack(bool enabled) { m_options.frontToBack = enabled; }
    // Chunked: the largest chunk; re-splits the current scene's meshes.
    void setChunkTriangles(uint32_t triangles);
    void setSubdivisionBowTexels(float texels) { m_options.subdivisionBowTexels = texels; }
    void setShaderBowTexels(float texels) { m_options.shaderBowTexels = texels; }
    // true (default): the sphere map faces the camera (pictures); false: it uses the
    // paraboloid basis, so probes compare the same directions across methods.
    void setSphereMapViewAligned(bool enabled) { m_sphereViewAligned = enabled; }

    // Map generation. Return false (and add diagnostics) when a pass fails.
    bool generateParaboloid(ParaboloidGeneration generation);
    bool generateCube(CubeGeneration generation);
    bool generateSphere();
    // Environment + reflector into the frame target (the maps must have been generated).
    bool drawFrame(Method method, ParaboloidLookup lookup = ParaboloidLookup::Seed);
    // A probe of the current maps (W x H directions), read back.
    ProbeImage probe(Method method, ParaboloidLookup lookup, ProbeKind kind, uint32_t width, uint32_t height);

    // Waits for the GPU (glFinish through the context): call before reading a clock.
    void finish();
    Image frameImage() const;
    // "FrontMap", "BackMap", "ParaboloidAtlas", "SphereMap", or cube face 0..5 of "EnvCube".
    Image mapImage(Method method, const std::string& texture, uint32_t layer = 0);
    Image cubeCrossImage();  // the six faces in a horizontal cross (4M x 3M)

    // Draws of the last generation (after host culling), summed over its passes: objects, and
    // in the chunked generation the chunks of the objects it draws chunk by chunk.
    uint32_t lastDrawCount() const { return m_lastDraws; }
    uint64_t lastTriangleCount() const { return m_lastTriangles; }
    // Of lastDrawCount(), the draws that went through a subdividing GS pass.
    uint32_t lastSubdividedDrawCount() const { return m_lastSubdividedDraws; }
    // Of lastTriangleCount(), those drawn through the selective generations' subdividing pass.
    uint64_t lastSubdividedTriangleCount() const { return m_lastSubdividedTriangles; }
    // Whether the Selective generation sends environment object `index` through the
    // subdividing pass of the front (+1) or back (-1) map, for the current reflector.
    bool objectNeedsSubdivision(size_t index, float direction) const;
    const SampleScene& scene() const { return m_scene; }
    gl::Device& device() { return *m_device; }
    GraphicsContext& context() { return *m_context; }
    gl::Effect& effect(Method method);
    Diagnostics takeDiagnostics();

private:
    struct EffectSlot;
    ShowcaseRenderer() = default;
    bool loadEffects(Diagnostics& diagnostics);
    // subdivided: -1 every object, 0 only those the Selective generation draws plainly in
    // map cullHemisphere's direction, 1 only those it subdivides.
    bool drawEnvironment(Method method, gl::Pass& pass, const glm::mat4* viewProjection, int cullHemisphere, int cullFace,
                         int subdivided = -1);
    // Chunked: object by object, the whole mesh plainly where the object needs no subdivision
    // in this map, else chunk by chunk into the pass its own bounds pick (subdivided 0 or 1).
    bool drawChunked(gl::Pass& pass, int direction, int subdivided);
    bool boundsNeedSubdivision(glm::vec3 centre, float radius, float edge, float direction) const;
    float guardBand() const;  // the effect's ParaboloidGuardBand
    void splitChunks();
    std::vector<size_t> drawOrder() const;
    bool runTechnique(Method method, const char* technique, const gl::FrameContext& frame, int cullKind);
    gl::FrameContext frameContext(const gl::HostTarget* target) const;

    RendererOptions m_options;
    std::unique_ptr<GraphicsContext> m_context;
    std::unique_ptr<gl::Device> m_device;
    std::vector<std::unique_ptr<EffectSlot>> m_effects;  // indexed by Method
    std::unique_ptr<gl::HostTarget> m_frame;
    std::vector<gl::Mesh> m_meshes;
    std::unique_ptr<gl::Mesh> m_fullscreen;
    SampleScene m_scene;
    glm::mat4 m_reflectorWorld{1.0f};
    glm::mat4 m_view{1.0f}, m_projection{1.0f};
    glm::vec3 m_cameraPosition{0.0f};
    bool m_sphereViewAligned = true;
    uint32_t m_lastDraws = 0;
    uint64_t m_lastTriangles = 0;
    uint32_t m_lastSubdividedDraws = 0;
    uint64_t m_lastSubdividedTriangles = 0;
    std::vector<float> m_longestEdge;  // per mesh, in mesh units
    std::vector<bool> m_subdivide[2];   // Selective: per object, front and back map
    // Chunked: per mesh its chunks (bounds in mesh units) and their GL meshes (none where
    // the mesh is one chunk: the whole mesh is drawn), per map and object the chunks' passes.
    std::vector<std::vector<MeshChunk>> m_chunks;
    std::vector<std::vector<gl::Mesh>> m_chunkMeshes;
    std::vector<std::vector<uint8_t>> m_chunkSubdivide[2];
    Diagnostics m_diagnostics;
};

// A direction-encoding environment of several objects, so a generation that treats objects
// differently (the selective subdivision) is measured on a mix: mesh 0 the coarse sky
// (fxrt::makeDirectionSphere, radius 50), then small unlit spheres (radius 0.4, 32 x 16),
// each its own mesh in world space, coloured by the direction of each vertex from the
// reflector's centre (the origin) as the sky is, so the probe's error stays the lookup's.
// Their centres lie, in the reflector's paraboloid basis, on both hemispheres' rim ring
// (eight at z = 0, where the warp magnifies most, four straddling the plane) and near both
// map centres (four). Used by tests/showcase and the benchmark's quality tables.
void useMixedDirectionEnvironment(ShowcaseRenderer& r, const glm::mat4& reflector, uint32_t skySlices, uint32_t skyStacks);

}  // namespace fxrt::showcase
