// fxrt samples: draws one frame of a sample with the GL runtime (no window, no UI), so the
// browser, its tests and the reload benchmark draw exactly the same thing.
//
// Mesh samples: every pass of the chosen technique on one mesh. Environment samples (the
// showcase): the generation technique's passes draw the environment into the effect's
// render targets, then the environment and the reflector are drawn into the frame. Per-object World, MaterialColor and Emissive are set
// before each draw; a SPHEREMAPBASIS parameter is pointed at the camera (the sphere map's
// good side). Problems are collected from the effects (Effect::takeDiagnostics).
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "fxrt/gl/device.h"
#include "fxrt/gl/effect.h"
#include "fxrt/gl/host_target.h"
#include "fxrt/gl/mesh.h"
#include "fxrt/gl/texture_loader.h"
#include "fxrt/scene/orbit_camera.h"
#include "fxrt/scene/sample_scene.h"
#include "samples/browser/sample_definition.h"

namespace fxrt::samples {

struct FrameSettings {
    OrbitCamera camera;
    float reflectorSeconds = 0.0f;  // the reflector's spin (SampleScene::reflectorWorld)
    float time = 0.0f;              // TIME semantic
    bool wireframe = false;         // environment generation drawn as lines (the article's Figure 4)
    std::string technique;          // mesh samples: overrides the sample's technique
};

struct FrameStats {
    uint32_t draws = 0;
    uint32_t culled = 0;  // environment objects skipped behind a paraboloid hemisphere
};

class SampleRenderer {
public:
    explicit SampleRenderer(gl::Device& device) : m_device(device) {}

    // Builds the sample's meshes (the sample scene for environment samples). A mesh file
    // that does not load is an error in `diagnostics` and leaves no mesh to draw.
    void setSample(const SampleDefinition& sample, Diagnostics& diagnostics);
    // Rebuilds the environment objects with `slices` x slices/2 tessellation.
    void setTessellation(uint32_t slices);
    uint32_t tessellation() const { return m_tessellation; }
    uint32_t environmentTriangles() const;

    // What one frame draws with. `clear` is the browser's clear effect
    // (samples/browser/clear.fx); `environment` draws the environment in the frame of an
    // environment sample (it may be `effect` itself).
    struct Effects {
        gl::Effect* clear = nullptr;
        gl::Effect* effect = nullptr;
        const SampleEffect* which = nullptr;
        gl::Effect* environment = nullptr;
        std::string environmentTechnique;
    };
    // Draws into `target`.
    FrameStats draw(const Effects& effects, const FrameSettings& settings, const gl::HostTarget& target,
                    Diagnostics& diagnostics);

private:
    // Looked up at the start of every draw: an effect swapped by a reload can reuse the
    // old one's address, so nothing is cached across frames.
    struct Handles {
        gl::ParameterHandle material, emissive;
    };
    static Handles resolve(gl::Effect& effect);
    void drawObject(gl::Effect& effect, const Handles& handles, gl::Pass& pass, gl::FrameContext& frame,
                    const SceneObject& object, FrameStats& stats);
    void drawMesh(gl::Effect& effect, const std::string& technique, gl::FrameContext& frame, FrameStats& stats);
    // The scene a post-process technique reads (ScriptExternal=color, or a texture the host
    // fills with the frame before: model isSceneInputTexture), bound to those textures; null
    // when the technique reads none.
    const gl::LoadedTexture* sceneInput(gl::Effect& effect, const gl::Technique& technique, const gl::FrameContext& frame);
    void drawEnvironment(const Effects& effects, const FrameSettings& settings, gl::FrameContext& frame,
                         FrameStats& stats);

    gl::Device& m_device;
    SampleDefinition m_sample;
    std::optional<SampleScene> m_scene;
    std::vector<gl::Mesh> m_meshes;
    std::optional<MeshData> m_meshFile;  // a mesh sample's file, framed, loaded once per sample
    glm::mat4 m_meshWorld{1.0f};
    gl::LoadedTexture m_sceneCard;  // the test card at the target's size
    uint32_t m_tessellation = 32;
};

}  // namespace fxrt::samples
