#include "render_session.h"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <sstream>

#include <glm/glm.hpp>
#include <glm/gtc/matrix_transform.hpp>

#include "fxrt/core/path_sandbox.h"
#include "fxrt/gl/device.h"
#include "fxrt/gl/effect.h"
#include "fxrt/gl/host_target.h"
#include "fxrt/gl/mesh.h"
#include "fxrt/gl/texture_loader.h"
#include "fxrt/image/test_card.h"
#include "fxrt/pipeline/build_effect.h"
#include "fxrt/scene/mesh_file.h"
#include "fxrt/scene/primitives.h"
#include "fxrt/scene/transforms.h"

namespace fxrt::cli {

namespace {

constexpr uint32_t kMaxRenderSide = 16384;

std::optional<MeshData> sceneMesh(const std::string& scene) {
    if (scene == "sphere") return makeUvSphere(SphereOptions{});
    if (scene == "cube") return makeCube(0.75f);
    if (scene == "plane") return makePlane(2.0f, 2.0f, 8);
    if (scene == "fullscreen") return makeFullscreenTriangle();
    return std::nullopt;
}

glm::vec3 defaultEye(const std::string& scene) {
    if (scene == "plane") return {0.0f, 2.2f, 2.2f};
    if (scene == "cube") return {1.6f, 1.4f, 2.6f};
    return {0.0f, 0.0f, 3.0f};
}

double msSince(std::chrono::steady_clock::time_point start) {
    return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
}

}  // namespace

const std::vector<std::string>& sceneNames() {
    static const std::vector<std::string> names = {"sphere", "cube", "plane", "fullscreen"};
    return names;
}

std::optional<std::vector<double>> parseValueList(const std::string& text) {
    std::string t = text;
    // Brackets and braces are accepted so values can be pasted from JSON or HLSL.
    for (char& c : t)
        if (c == '[' || c == ']' || c == '{' || c == '}' || c == ',') c = ' ';
    std::istringstream in(t);
    std::vector<double> out;
    std::string word;
    while (in >> word) {
        if (word == "true") {
            out.push_back(1.0);
            continue;
        }
        if (word == "false") {
            out.push_back(0.0);
            continue;
        }
        char* end = nullptr;
        const double v = std::strtod(word.c_str(), &end);
        if (end == word.c_str() || *end != '\0' || !std::isfinite(v)) return std::nullopt;
        out.push_back(v);
    }
    if (out.empty()) return std::nullopt;
    return out;
}

struct RenderSession::Impl {
    std::unique_ptr<GraphicsContext> context;
    std::unique_ptr<gl::Device> device;
};

RenderSession::~RenderSession() {
    if (m_impl) {
        // GL objects die while their context is current, then the context.
        m_impl->device.reset();
        m_impl->context.reset();
    }
}

std::unique_ptr<RenderSession> RenderSession::create(ContextKind kind, Diagnostics& diagnostics) {
    ContextResult ctx = createHeadlessContext(kind, 16, 16);
    diagnostics.append(ctx.diagnostics);
    if (!ctx.context) return nullptr;
    GraphicsContext* raw = ctx.context.get();
    gl::DeviceResult dev = gl::Device::create([raw](const char* name) { return raw->getProcAddress(name); });
    diagnostics.append(dev.diagnostics);
    if (!dev.device) return nullptr;
    std::unique_ptr<RenderSession> session(new RenderSession());
    session->m_impl = std::make_unique<Impl>();
    session->m_impl->context = std::move(ctx.context);
    session->m_impl->device = std::move(dev.device);
    return session;
}

std::string RenderSession::renderer() const { return m_impl->context->renderer(); }

// Parameters the technique reads that nothing sets (no semantic or name the host binds, no
// default, no --set) are zero in HLSL: a zero matrix puts every vertex on one point, a zero
// colour draws black. A previewing host fills in what the application would have set
// (model/host_semantics.h previewValue: the identity, or 1 for colours and factors) and says
// so: a warning for each matrix (the issue is usually a semantic the host does not know), one
// note listing the rest. Without previews (--no-preview-values) the zeros stay and the
// matrices are still reported.
static void fillUnsetParameters(gl::Effect& effect, const gl::Technique& technique, const RenderRequest& request,
                                RenderOutput& out) {
    const auto& params = effect.desc().parameters;
    std::string filled;
    for (uint32_t i = 0; i < params.size(); ++i) {
        const ParameterDesc& p = params[i];
        const gl::ParameterHandle h = effect.parameter(p.name);
        // A macro's binding of some components (`#define ViewportSize P.xy`) leaves the rest unset.
        const auto binding = effect.hostBinding(h);
        if (!p.type.isNumeric() || p.defaultValue || (binding && binding->wholeParameter())) continue;
        if (std::any_of(request.parameters.begin(), request.parameters.end(),
                        [&](const ParameterSetting& s) { return s.name == p.name; }))
            continue;
        bool used = false;
        for (uint32_t pi = 0; pi < technique.passCount() && !used; ++pi) {
            const auto& flags = technique.pass(pi).compiled().parameterUsed;
            used = i < flags.size() && flags[i];
        }
        if (!used) continue;
        const auto preview = request.previewValues ? previewValue(p) : std::nullopt;
        if (preview) {
            std::vector<float> v(preview->begin(), preview->end());
            if (p.type.base == BaseType::Float || p.type.base == BaseType::Half) {
                effect.set(h, std::span<const float>(v));
            } else {
                std::vector<int32_t> iv(preview->begin(), preview->end());
                effect.set(h, std::span<const int32_t>(iv));
            }
        }
        if (p.type.isMatrix()) {
            out.unsetMatrices.push_back(p.name);
            out.diagnostics.warning(
                p.location, fmt::format("matrix '{}' is never set: {}no default value and no --set, so it is {} (the README's "
                                        "semantic table lists what the host binds)",
                                        p.name,
                                        p.semantic.empty() ? "no semantic, "
                                                           : fmt::format("semantic '{}' is not one the host binds, ", p.semantic),
                                        preview ? "drawn with the identity" : "all zeros"));
        } else if (preview) {
            filled += fmt::format("{}{} = {}", filled.empty() ? "" : ", ", p.name, (*preview)[0]);
        }
    }
    if (!filled.empty())
        out.diagnostics.note(request.origin, fmt::format("parameters nothing sets are drawn with preview values instead of "
                                                         "zeros: {} (--set NAME=VALUE to choose; --no-preview-values keeps "
                                                         "the zeros)",
                                                         filled));
}

// Draws the technique's geometry passes on the request's mesh and the scene image where a
// SAS script asks for the scene (ScriptExternal).
class FrameHost final : public gl::ScriptHost {
public:
    FrameHost(const gl::Mesh& mesh, gl::Device& device, const gl::LoadedTexture& scene)
        : m_mesh(mesh), m_device(device), m_scene(scene) {}
    bool drawGeometry(gl::Pass& pass) override {
        ++m_meshDraws;
        return pass.drawHostMesh(m_mesh);
    }
    uint32_t meshDraws() const { return m_meshDraws; }
    bool drawScene(const gl::DrawTarget& target) override {
        if (m_scene.texture)
            m_device.blitTexture(m_scene.texture.name(), m_scene.width, m_scene.height, target.framebuffer, target.width,
                                 target.height);
        return true;
    }

private:
    const gl::Mesh& m_mesh;
    gl::Device& m_device;
    const gl::LoadedTexture& m_scene;
    uint32_t m_meshDraws = 0;
};

namespace {

// " did you mean" for a name the effect does not have: "" when nothing is close.
std::string didYouMean(std::string_view word, const std::vector<std::string_view>& names) {
    const std::string best = closestMatch(word, names);
    return best.empty() ? "" : fmt::format("; did you mean '{}'?", best);
}

bool imageSizeInRange(const RenderRequest& request, Diagnostics& d) {
    if (request.width == 0 || request.height == 0 || request.width > kMaxRenderSide || request.height > kMaxRenderSide) {
        d.error(request.origin, fmt::format("image size {}x{} is out of range (1..{} a side)", request.width,
                                            request.height, kMaxRenderSide));
        return false;
    }
    return true;
}

struct SceneMesh {
    MeshData data;
    glm::mat4 framing{1.0f};  // the world matrix it is drawn with
};

// A mesh file is framed like the built-in sphere: its bounding sphere at the origin, radius 1.
std::optional<SceneMesh> loadMeshFileScene(const RenderRequest& request, RenderOutput& out) {
    Diagnostics& d = out.diagnostics;
    // The mesh is the user's; the files a glTF names are the file's and stay in its sandbox.
    const PathSandbox sandbox(request.meshPath, request.loadOptions.root, {}, request.loadOptions.allowPathsOutside);
    MeshFileResult file = loadMeshFile(request.meshPath, &sandbox);
    d.append(file.diagnostics);
    if (!file.mesh) {
        if (!file.diagnostics.hasErrors()) d.error(request.origin, fmt::format("cannot load mesh '{}'", request.meshPath));
        return std::nullopt;
    }
    const glm::mat4 framing = glm::scale(glm::mat4(1.0f), glm::vec3(file.radius > 0.0f ? 1.0f / file.radius : 1.0f)) *
                              glm::translate(glm::mat4(1.0f), -file.center);
    out.inputs.push_back(request.meshPath);
    return SceneMesh{std::move(*file.mesh), framing};
}

// The request's mesh file, else its built-in scene; nullopt after an error.
std::optional<SceneMesh> loadSceneMesh(const RenderRequest& request, RenderOutput& out) {
    if (!request.meshPath.empty()) return loadMeshFileScene(request, out);
    std::optional<MeshData> builtIn = sceneMesh(request.scene);
    if (!builtIn) {
        std::vector<std::string_view> names(sceneNames().begin(), sceneNames().end());
        out.diagnostics.error(request.origin, fmt::format("unknown scene '{}'{} (scenes: sphere, cube, plane, fullscreen)",
                                                          request.scene, didYouMean(request.scene, names)));
        return std::nullopt;
    }
    return SceneMesh{std::move(*builtIn), glm::mat4(1.0f)};
}

// The files the effect's model names: its includes and its textures' resource files.
void addModelInputs(const RenderRequest& request, const EffectDesc& model, std::vector<std::string>& inputs) {
    inputs.insert(inputs.end(), model.hlsl.files.begin(), model.hlsl.files.end());
    const std::filesystem::path dir = std::filesystem::path(request.effectPath).parent_path();
    for (const auto& t : model.textures)
        if (!t.resourceFile.empty()) inputs.push_back((dir / t.resourceFile).string());
}

// The technique named, else the one a SAS effect names, else the runnable one that previews
// best on the mesh (gl::PreviewFit: writes colour, draws on screen, has the mesh's data), the
// first in the file among equals; null after an error. A note says which were passed over.
gl::Technique* chooseTechnique(gl::Effect& effect, const gl::Mesh& mesh, const RenderRequest& request, Diagnostics& d) {
    if (!request.technique.empty()) {
        gl::Technique* named = effect.findTechnique(request.technique);
        if (!named) {
            std::vector<std::string_view> names;
            for (const auto& t : effect.desc().techniques) names.push_back(t.name);
            d.error(request.origin, fmt::format("effect has no technique '{}'{}", request.technique,
                                                didYouMean(request.technique, names)));
        }
        return named;
    }
    // A SAS effect names the technique its host runs (STANDARDSGLOBAL's Technique=).
    if (const auto& sas = effect.desc().sas;
        sas && sas->technique < effect.techniqueCount() && effect.technique(sas->technique).runnable())
        return &effect.technique(sas->technique);
    std::vector<std::pair<gl::Technique*, gl::PreviewFit>> candidates;
    for (uint32_t i = 0; i < effect.techniqueCount(); ++i)
        if (gl::Technique& t = effect.technique(i); t.runnable()) candidates.emplace_back(&t, t.previewFit(mesh));
    if (candidates.empty()) {
        d.error(request.origin, "effect has no runnable technique");
        return nullptr;
    }
    size_t best = 0;
    for (size_t i = 1; i < candidates.size(); ++i)
        if (candidates[i].second.score() > candidates[best].second.score()) best = i;
    std::vector<std::string> passedOver;  // the runnable ones before it in the file
    for (size_t i = 0; i < best; ++i)
        passedOver.push_back(fmt::format("'{}' {}", candidates[i].first->name(), candidates[i].second.reasons()));
    if (!passedOver.empty())
        d.note(request.origin, fmt::format("drawing technique '{}' (-t NAME draws another): {}",
                                           candidates[best].first->name(), fmt::join(passedOver, "; ")));
    return candidates[best].first;
}

// One --set: the value, or an error saying why it cannot be set.
void applyParameterSetting(gl::Effect& effect, const ParameterSetting& p, Diagnostics& d) {
    gl::ParameterHandle h = effect.parameter(p.name);
    if (!h) {
        std::vector<std::string_view> names;
        for (const auto& desc : effect.desc().parameters) names.push_back(desc.name);
        d.error(p.location, fmt::format("effect has no parameter '{}'{}", p.name, didYouMean(p.name, names)));
        return;
    }
    // Semantic parameters are rebound from the frame by every Pass::apply: a value set
    // here would be silently replaced, so say so instead. A binding made only by the
    // parameter's name gives way to the value the user sets.
    if (const auto binding = effect.hostBinding(h)) {
        if (binding->source == HostBindingSource::Semantic) {
            d.error(p.location, fmt::format("parameter '{}' is bound from the camera/scene by its semantic '{}' on every "
                                            "draw; it cannot be set by hand",
                                            p.name, effect.parameterDesc(h).semantic));
            return;
        }
        effect.releaseHostBinding(h);
    }
    const ValueType& type = effect.parameterDesc(h).type;
    if (!type.isNumeric()) {
        d.error(p.location, fmt::format("parameter '{}' is not numeric; use --texture for textures", p.name));
        return;
    }
    if (p.values.size() != type.componentCount()) {
        d.error(p.location, fmt::format("parameter '{}' takes {} value(s), got {}", p.name, type.componentCount(),
                                        p.values.size()));
        return;
    }
    bool ok = false;
    if (type.base == BaseType::Int || type.base == BaseType::UInt || type.base == BaseType::Bool) {
        std::vector<int32_t> v;
        for (double x : p.values) v.push_back(int32_t(std::llround(x)));
        ok = effect.set(h, std::span<const int32_t>(v));
    } else {
        std::vector<float> v(p.values.begin(), p.values.end());
        ok = effect.set(h, std::span<const float>(v));
    }
    if (!ok) d.error(p.location, fmt::format("could not set parameter '{}'", p.name));
}

void applyTextureSettings(gl::Effect& effect, const RenderRequest& request, Diagnostics& d) {
    for (const TextureSetting& t : request.textures)
        // Relative to where the user is (the command line, the manifest resolves its own), not to the effect.
        if (!effect.setTexture(t.name, std::filesystem::absolute(t.path).string()))
            d.error(t.location, fmt::format("could not set texture '{}' from '{}'", t.name, t.path));
}

gl::FrameContext frameFor(const RenderRequest& request, const gl::HostTarget& target, const glm::mat4& world) {
    gl::FrameContext frame;
    const CameraSpec& camera = request.camera;
    const glm::vec3 eye = camera.eye ? glm::vec3((*camera.eye)[0], (*camera.eye)[1], (*camera.eye)[2])
                                     : defaultEye(request.scene);
    frame.view = lookAt(eye, glm::vec3(camera.target[0], camera.target[1], camera.target[2]),
                        glm::vec3(camera.up[0], camera.up[1], camera.up[2]));
    frame.projection = perspectiveD3D(glm::radians(camera.fovYDegrees), float(request.width) / float(request.height),
                                      frame.nearPlane, frame.farPlane);
    frame.target = &target;
    frame.time = request.time;
    frame.world = world;
    frame.nearPlane = 0.1f;
    frame.farPlane = 100.0f;
    return frame;
}

// The textures the host fills with the scene image, less those a --texture sets.
std::vector<std::string> sceneTexturesToFill(const gl::Effect& effect, const SceneInputs& sceneInputs,
                                             const RenderRequest& request) {
    std::vector<std::string> sceneTextures;
    for (uint32_t i : sceneInputs.textures) {
        const std::string& name = effect.desc().textures[i].name;
        if (std::none_of(request.textures.begin(), request.textures.end(), [&](const TextureSetting& s) { return s.name == name; }))
            sceneTextures.push_back(name);
    }
    return sceneTextures;
}

// The scene a post-process effect reads (ScriptExternal=color, or a texture the host fills
// with the frame before: isSceneInputTexture): --input, else the test card. A --texture the
// user gives for one of them wins. False after an error that stops the render.
bool bindSceneImage(gl::Device& device, gl::Effect& effect, const gl::Technique& technique,
                    const RenderRequest& request, gl::LoadedTexture& sceneImage, Diagnostics& d) {
    const SourceLocation& origin = request.origin;
    const SceneInputs sceneInputs = sceneInputsOf(effect.desc(), technique.desc());
    const std::vector<std::string> sceneTextures = sceneTexturesToFill(effect, sceneInputs, request);
    const bool texturelessSamplers = technique.readsSceneThroughTexturelessSamplers();
    const bool readsScene = sceneInputs.scriptDrawsScene || !sceneTextures.empty() || texturelessSamplers;
    if (!request.inputImage.empty()) {
        sceneImage = gl::loadTextureFile(device, request.inputImage, TextureKind::Texture2D);
        if (!sceneImage.texture) {
            d.error(origin, fmt::format("--input: {}", sceneImage.error));
            return false;
        }
        if (!readsScene)
            d.warning(origin, fmt::format("--input '{}' is not used: technique '{}' has no ScriptExternal=color step and the "
                                          "effect no scene texture (bind the image to one of its textures with --texture "
                                          "NAME=PATH)",
                                          request.inputImage, technique.name()));
    } else if (readsScene) {
        sceneImage = gl::uploadImage(device, makeTestCard(request.width, request.height));
    }
    if (texturelessSamplers) effect.setTexturelessSamplerImage(sceneImage.texture.name());
    for (const std::string& name : sceneTextures)
        if (!effect.setTexture(name, sceneImage.texture.name()))
            d.error(origin, fmt::format("could not bind the scene image to texture '{}'", name));
    return true;
}

// Draws the technique into the host target, frame after frame, and reads it back.
class FrameDrawer {
public:
    FrameDrawer(GraphicsContext& context, gl::Technique& technique, gl::HostTarget& target, gl::FrameContext& frame,
                FrameHost& host)
        : m_context(context), m_technique(technique), m_target(target), m_frame(frame), m_host(host) {}

    bool draw() {
        m_target.clear({0.0f, 0.0f, 0.0f, 1.0f}, 1.0f, 0);  // opaque black, far depth
        const bool ok = m_technique.run(m_frame, m_host);
        m_context.swapBuffers();  // headless: glFinish, so the time covers the GPU work
        return ok;
    }

    // The first frame, then request.timedFrames more for the median frame time; whether the first drew.
    bool drawTimed(const RenderRequest& request, RenderOutput& out) {
        auto start = std::chrono::steady_clock::now();
        const bool drawn = draw();
        out.firstFrameMs = msSince(start);
        out.drewMesh = m_host.meshDraws() > 0;
        std::vector<double> times;
        for (uint32_t i = 0; drawn && i < request.timedFrames; ++i) {
            start = std::chrono::steady_clock::now();
            draw();
            times.push_back(msSince(start));
        }
        if (!times.empty()) {
            std::sort(times.begin(), times.end());
            out.medianFrameMs = times[times.size() / 2];
        }
        return drawn;
    }

    // An image sequence: TIME advances by 1/fps a frame, ELAPSEDTIME is 1/fps.
    void drawSequence(const RenderRequest& request, RenderOutput& out) {
        for (uint32_t i = 1; i < request.frameCount; ++i) {
            m_frame.time = request.time + float(i) / request.fps;
            m_frame.elapsedTime = 1.0f / request.fps;
            if (!draw()) break;
            auto image = readBack(request, out.diagnostics);
            if (!image) break;
            out.sequence.push_back(std::move(*image));
        }
    }

    std::optional<Image> readBack(const RenderRequest& request, Diagnostics& d) const {
        std::vector<uint8_t> pixels = m_target.readRgba8();
        Image image(request.width, request.height, ImageFormat::RGBA8);
        if (pixels.size() != image.bytes().size()) {
            d.error(request.origin, "reading the rendered image back failed");
            return std::nullopt;
        }
        std::memcpy(image.bytes().data(), pixels.data(), pixels.size());
        return image;
    }

private:
    GraphicsContext& m_context;
    gl::Technique& m_technique;
    gl::HostTarget& m_target;
    gl::FrameContext& m_frame;
    FrameHost& m_host;
};

void reportMissingTextures(const gl::Effect& effect, const RenderRequest& request, RenderOutput& out) {
    for (uint32_t t : effect.texturesMissingTheirFile()) {
        const TextureDesc& td = effect.desc().textures[t];
        out.missingTextures.push_back(td.name);
        if (!request.allowMissingTextures)
            out.diagnostics.error(td.location, fmt::format("texture '{}' was drawn with the error texture (its file could "
                                                           "not be used, see above); --allow-missing-textures accepts that",
                                                           td.name));
    }
}

}  // namespace

RenderOutput RenderSession::render(const RenderRequest& request) {
    RenderOutput out;
    Diagnostics& d = out.diagnostics;
    if (!imageSizeInRange(request, d)) return out;
    std::optional<SceneMesh> scene = loadSceneMesh(request, out);
    if (!scene) return out;

    out.inputs.push_back(request.effectPath);
    if (!request.inputImage.empty()) out.inputs.push_back(request.inputImage);
    for (const auto& t : request.textures) out.inputs.push_back(t.path);
    m_impl->context->makeCurrent();
    gl::Device& device = *m_impl->device;
    BuildOptions buildOptions;
    buildOptions.load = request.loadOptions;  // the sandbox holds for the includes and the textures alike
    BuildResult built = buildEffect(request.effectPath, buildOptions, &device);
    d.append(built.diagnostics);
    if (const EffectDesc* model = built.model()) addModelInputs(request, *model, out.inputs);
    if (!built.succeeded()) return out;
    gl::Effect& effect = *built.effect;

    gl::Mesh mesh = gl::Mesh::create(device, scene->data);
    gl::Technique* technique = chooseTechnique(effect, mesh, request, d);
    if (!technique) return out;
    out.technique = technique->name();
    if (!technique->runnable()) {
        d.error(request.origin,
                fmt::format("technique '{}' cannot run on OpenGL (see `fxrt reflect` for why)", technique->name()));
        return out;
    }
    for (const ParameterSetting& p : request.parameters) applyParameterSetting(effect, p, d);
    fillUnsetParameters(effect, *technique, request, out);
    applyTextureSettings(effect, request, d);
    d.append(effect.takeDiagnostics());
    if (d.hasErrors()) return out;

    gl::HostTarget target = gl::HostTarget::create(device, request.width, request.height);
    gl::FrameContext frame = frameFor(request, target, scene->framing);
    gl::LoadedTexture sceneImage;
    if (!bindSceneImage(device, effect, *technique, request, sceneImage, d)) return out;
    FrameHost host(mesh, device, sceneImage);
    FrameDrawer drawer(*m_impl->context, *technique, target, frame, host);

    const bool drawn = drawer.drawTimed(request, out);
    d.append(effect.takeDiagnostics());
    if (!drawn || d.hasErrors()) {
        if (!d.hasErrors()) d.error(request.origin, fmt::format("drawing technique '{}' failed", technique->name()));
        return out;
    }
    out.image = drawer.readBack(request, d);
    if (!out.image) return out;
    drawer.drawSequence(request, out);
    d.append(effect.takeDiagnostics());
    reportMissingTextures(effect, request, out);
    return out;
}

}  // namespace fxrt::cli
