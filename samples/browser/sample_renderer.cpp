#include "samples/browser/sample_renderer.h"

#include <algorithm>

#include <GL/glcorearb.h>

#include <glm/gtc/matrix_transform.hpp>

#include "fxrt/core/path_sandbox.h"
#include "fxrt/gl/pipeline_state.h"
#include "fxrt/image/test_card.h"
#include "fxrt/model/host_semantics.h"
#include "fxrt/scene/mesh_file.h"
#include "fxrt/scene/primitives.h"
#include "fxrt/scene/transforms.h"

namespace fxrt::samples {

void SampleRenderer::setSample(const SampleDefinition& sample, Diagnostics& diagnostics) {
    m_sample = sample;
    m_meshFile.reset();
    m_meshWorld = glm::mat4(1.0f);
    if (sample.scene == SceneKind::Mesh && sample.mesh == MeshKind::File) {
        // As `fxrt render --mesh` frames it: its bounding sphere at the origin, radius 1; the
        // files a glTF names stay in the mesh's folder.
        const PathSandbox sandbox(sample.meshFile, PathSandbox::folderOf(sample.meshFile), {}, false);
        MeshFileResult file = loadMeshFile(sample.meshFile, &sandbox);
        diagnostics.append(file.diagnostics);
        if (file.mesh) {
            m_meshFile = std::move(file.mesh);
            m_meshWorld = glm::scale(glm::mat4(1.0f), glm::vec3(file.radius > 0.0f ? 1.0f / file.radius : 1.0f)) *
                          glm::translate(glm::mat4(1.0f), -file.center);
        } else if (!file.diagnostics.hasErrors()) {
            diagnostics.error({sample.meshFile, 0, 0}, "cannot load the mesh");
        }
    }
    setTessellation(sample.tessellation);
}

void SampleRenderer::setTessellation(uint32_t slices) {
    m_tessellation = std::max(3u, slices);
    m_meshes.clear();
    m_scene.reset();
    if (m_sample.scene == SceneKind::Environment) {
        SampleSceneOptions options;
        options.objectCount = m_sample.objectCount;
        options.objectSlices = m_tessellation;
        options.objectStacks = std::max(2u, m_tessellation / 2);
        m_scene = SampleScene::build(options);
        for (const MeshData& data : m_scene->meshes) m_meshes.push_back(gl::Mesh::create(m_device, data));
        return;
    }
    MeshData data;
    switch (m_sample.mesh) {
        case MeshKind::Sphere: {
            SphereOptions o;
            o.slices = m_tessellation;
            o.stacks = std::max(2u, m_tessellation / 2);
            data = makeUvSphere(o);
            break;
        }
        case MeshKind::Cube: data = makeCube(1.0f); break;
        case MeshKind::Plane: data = makePlane(2.0f, 2.0f, std::max(1u, m_tessellation / 4)); break;
        case MeshKind::File:
            if (!m_meshFile) return;  // reported by setSample: nothing to draw
            data = *m_meshFile;
            break;
    }
    m_meshes.push_back(gl::Mesh::create(m_device, data));
}

uint32_t SampleRenderer::environmentTriangles() const { return m_scene ? m_scene->environmentTriangles() : 0; }

SampleRenderer::Handles SampleRenderer::resolve(gl::Effect& effect) {
    return {effect.parameter("MaterialColor"), effect.parameter("Emissive")};
}

void SampleRenderer::drawObject(gl::Effect& effect, const Handles& handles, gl::Pass& pass, gl::FrameContext& frame,
                                const SceneObject& object, FrameStats& stats) {
    frame.world = object.world;
    effect.bindSemantics(frame);
    if (handles.material) effect.set(handles.material, object.color);
    if (handles.emissive) effect.set(handles.emissive, object.emissive);
    if (object.mesh < m_meshes.size() && pass.draw(m_meshes[object.mesh])) ++stats.draws;
}

FrameStats SampleRenderer::draw(const Effects& effects, const FrameSettings& settings, const gl::HostTarget& target,
                                Diagnostics& diagnostics) {
    FrameStats stats;
    gl::FrameContext frame;
    frame.view = settings.camera.view();
    frame.projection = settings.camera.projection(float(target.width()) / float(std::max(1u, target.height())));
    frame.cameraPosition = settings.camera.position();
    frame.time = settings.time;
    frame.target = &target;
    if (m_scene) frame.reflectorTransform = m_scene->reflectorWorld(settings.reflectorSeconds);

    if (gl::Effect* clear = effects.clear; clear && clear->techniqueCount() > 0 && clear->technique(0).passCount() > 0) {
        clear->technique(0).pass(0).apply(frame);
        diagnostics.append(clear->takeDiagnostics());
    }
    if (!effects.effect || !effects.which) return stats;
    if (m_sample.scene == SceneKind::Environment && m_scene) {
        drawEnvironment(effects, settings, frame, stats);
        if (effects.environment && effects.environment != effects.effect)
            diagnostics.append(effects.environment->takeDiagnostics());
    } else {
        drawMesh(*effects.effect, settings.technique.empty() ? effects.which->technique : settings.technique, frame,
                 stats);
    }
    diagnostics.append(effects.effect->takeDiagnostics());
    return stats;
}

void SampleRenderer::drawMesh(gl::Effect& effect, const std::string& technique, gl::FrameContext& frame,
                              FrameStats& stats) {
    gl::Technique* t = technique.empty() ? (effect.techniqueCount() ? &effect.technique(0) : nullptr)
                                         : effect.findTechnique(technique);
    if (!t || !t->compiled() || m_meshes.empty()) return;  // not compiled: its rebuild is on the way
    frame.world = m_meshWorld;
    const gl::LoadedTexture* scene = sceneInput(effect, *t, frame);
    // As a SAS host runs it: the technique's Script (targets, clears, Pass=, loops) and each
    // pass's Draw= (the mesh, or a full-screen quad for post-processing passes); the scene a
    // post-process effect reads is the test card, as in `fxrt render` without --input.
    class MeshHost final : public gl::ScriptHost {
    public:
        MeshHost(const gl::Mesh& mesh, gl::Device& device, const gl::LoadedTexture* scene, FrameStats& stats)
            : m_mesh(mesh), m_device(device), m_scene(scene), m_stats(stats) {}
        bool drawGeometry(gl::Pass& pass) override {
            const bool ok = pass.drawHostMesh(m_mesh);
            if (ok) ++m_stats.draws;
            return ok;
        }
        bool drawScene(const gl::DrawTarget& target) override {
            if (m_scene)
                m_device.blitTexture(m_scene->texture.name(), m_scene->width, m_scene->height, target.framebuffer,
                                     target.width, target.height);
            return true;
        }

    private:
        const gl::Mesh& m_mesh;
        gl::Device& m_device;
        const gl::LoadedTexture* m_scene;
        FrameStats& m_stats;
    } host(m_meshes[0], m_device, scene, stats);
    t->run(frame, host);
}

const gl::LoadedTexture* SampleRenderer::sceneInput(gl::Effect& effect, const gl::Technique& technique,
                                                    const gl::FrameContext& frame) {
    const SceneInputs inputs = sceneInputsOf(effect.desc(), technique.desc());
    const bool texturelessSamplers = technique.readsSceneThroughTexturelessSamplers();
    if (!inputs.any() && !texturelessSamplers) return nullptr;
    const uint32_t width = frame.target ? frame.target->width() : 1, height = frame.target ? frame.target->height() : 1;
    if (!m_sceneCard.texture || m_sceneCard.width != width || m_sceneCard.height != height)
        m_sceneCard = gl::uploadImage(m_device, makeTestCard(width, height));
    // Every frame: a reload swaps in a new effect whose textures start unbound.
    for (uint32_t i : inputs.textures) effect.setTexture(effect.texture(i), m_sceneCard.texture.name());
    if (texturelessSamplers) effect.setTexturelessSamplerImage(m_sceneCard.texture.name());
    return &m_sceneCard;
}

void SampleRenderer::drawEnvironment(const Effects& effects, const FrameSettings& settings, gl::FrameContext& frame,
                                     FrameStats& stats) {
    const SampleScene& scene = *m_scene;
    gl::Effect& effect = *effects.effect;
    const SampleEffect& which = *effects.which;
    const Handles handles = resolve(effect);
    const glm::mat4 reflectorWorld = frame.reflectorTransform;

    // The sphere map looks from the reflector towards the camera (+z of its basis).
    if (gl::ParameterHandle sphereBasis = effect.parameterBySemantic("SPHEREMAPBASIS")) {
        const glm::vec3 centre(reflectorWorld[3]);
        glm::vec3 toCamera = settings.camera.position() - centre;
        if (glm::length(toCamera) < 1e-4f) toCamera = glm::vec3(0, 0, 1);
        const glm::vec3 up = std::abs(glm::normalize(toCamera).y) > 0.99f ? glm::vec3(1, 0, 0) : glm::vec3(0, 1, 0);
        effect.set(sphereBasis, glm::lookAt(centre, centre - toCamera, up));
    }

    // 1. The maps: every generation pass draws the whole environment (the sky included).
    gl::Technique* generate = which.techniques.generate.empty() ? nullptr : effect.findTechnique(which.techniques.generate);
    if (generate && generate->compiled()) {
        const bool paraboloid = m_sample.mapping == EnvironmentMapping::Paraboloid && generate->passCount() == 2;
        const glm::mat4 basis = paraboloidBasis(reflectorWorld);
        for (uint32_t p = 0; p < generate->passCount(); ++p) {
            gl::Pass& pass = generate->pass(p);
            frame.world = glm::mat4(1.0f);
            if (!pass.apply(frame)) continue;
            if (settings.wireframe) {
                // The article's Figure 4: the environment's triangles as the map sees them.
                gl::PipelineState lines = pass.pipelineState();
                lines.polygonMode = GL_LINE;
                lines.cullEnable = false;
                m_device.state().setPipeline(lines);
            }
            const float direction = p == 0 ? 1.0f : -1.0f;
            for (const SceneObject& object : scene.environment) {
                if (paraboloid && object.boundsRadius > 0.0f &&
                    sphereBehindHemisphere(basis, object.boundsCentre, object.boundsRadius, direction)) {
                    ++stats.culled;
                    continue;
                }
                drawObject(effect, handles, pass, frame, object, stats);
            }
        }
    }

    // 2. The environment in the frame.
    if (gl::Effect* envEffect = effects.environment) {
        const Handles envHandles = envEffect == &effect ? handles : resolve(*envEffect);
        gl::Technique* env = envEffect->findTechnique(effects.environmentTechnique);
        if (env && env->compiled()) {
            for (uint32_t p = 0; p < env->passCount(); ++p) {
                gl::Pass& pass = env->pass(p);
                frame.world = glm::mat4(1.0f);
                if (!pass.apply(frame)) continue;
                for (const SceneObject& object : scene.environment)
                    drawObject(*envEffect, envHandles, pass, frame, object, stats);
            }
        }
    }
    // 3. The reflector, sampling the maps.
    gl::Technique* reflector = effect.findTechnique(which.techniques.reflector);
    if (reflector && reflector->compiled()) {
        SceneObject r = scene.reflector;
        r.world = reflectorWorld;
        for (uint32_t p = 0; p < reflector->passCount(); ++p) {
            gl::Pass& pass = reflector->pass(p);
            frame.world = r.world;
            if (!pass.apply(frame)) continue;
            drawObject(effect, handles, pass, frame, r, stats);
        }
    }
}

}  // namespace fxrt::samples
