#include "showcase_renderer.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>

#include <glm/gtc/matrix_transform.hpp>

#include "fxrt/pipeline/build_effect.h"
#include "fxrt/scene/environment_mapping.h"
#include "fxrt/scene/primitives.h"
#include "fxrt/scene/transforms.h"

namespace fxrt::showcase {

const char* toString(ParaboloidGeneration g) {
    switch (g) {
        case ParaboloidGeneration::Seed: return "two-pass (article)";
        case ParaboloidGeneration::Seamless: return "two-pass + guard band";
        case ParaboloidGeneration::Subdivided: return "two-pass GS-subdivided";
        case ParaboloidGeneration::Atlas: return "one pass (GS atlas)";
        case ParaboloidGeneration::Selective: return "two-pass, GS-subdivided where the warp bows";
        case ParaboloidGeneration::Clipped: return "two-pass + guard band cut by the clipper";
        case ParaboloidGeneration::Chunked: return "two-pass, GS-subdivided per chunk where the warp bows";
    }
    return "?";
}
const char* toString(CubeGeneration g) { return g == CubeGeneration::SixPass ? "six-pass" : "one pass (GS layered)"; }
const char* toString(Method m) {
    switch (m) {
        case Method::Paraboloid: return "paraboloid";
        case Method::Cube: return "cube";
        case Method::Sphere: return "sphere";
    }
    return "?";
}

// One loaded effect plus the handles the per-object loop sets.
struct ShowcaseRenderer::EffectSlot {
    std::unique_ptr<gl::Effect> effect;
    gl::ParameterHandle world, worldViewProjection, material, emissive, sphereBasis;
};

namespace {

const char* kEffectFiles[] = {"dual_paraboloid_environment_map.fx", "cube_environment_map.fx", "sphere_environment_map.fx"};

// A view-aligned basis for the sphere map: its +z (the map's centre) points at the camera,
// so the singular -z direction hides behind the reflector.
glm::mat4 viewAlignedBasis(glm::vec3 centre, glm::vec3 camera) {
    glm::vec3 z = glm::normalize(camera - centre);
    glm::vec3 up = std::abs(z.y) > 0.99f ? glm::vec3(1, 0, 0) : glm::vec3(0, 1, 0);
    glm::vec3 x = glm::normalize(glm::cross(up, z));
    glm::vec3 y = glm::cross(z, x);
    glm::mat4 m(1.0f);
    m[0] = glm::vec4(x, 0);
    m[1] = glm::vec4(y, 0);
    m[2] = glm::vec4(z, 0);
    m[3] = glm::vec4(centre, 1);
    return glm::inverse(m);
}


}  // namespace

std::unique_ptr<ShowcaseRenderer> ShowcaseRenderer::create(const RendererOptions& options, Diagnostics& diagnostics) {
    std::unique_ptr<ShowcaseRenderer> r(new ShowcaseRenderer());
    r->m_options = options;
    ContextResult ctx = createHeadlessContext(options.context, options.width, options.height);
    diagnostics.append(ctx.diagnostics);
    if (!ctx.context) return nullptr;
    r->m_context = std::move(ctx.context);
    GraphicsContext* context = r->m_context.get();
    gl::DeviceResult dev = gl::Device::create([context](const char* name) { return context->getProcAddress(name); });
    diagnostics.append(dev.diagnostics);
    if (!dev.device) return nullptr;
    r->m_device = std::move(dev.device);
    if (r->m_context->hasDefaultFramebuffer())
        r->m_device->setDefaultFramebufferSize(r->m_context->width(), r->m_context->height());
    r->m_frame = std::make_unique<gl::HostTarget>(gl::HostTarget::create(*r->m_device, options.width, options.height));
    r->m_fullscreen = std::make_unique<gl::Mesh>(gl::Mesh::create(*r->m_device, makeFullscreenTriangle()));
    if (!r->loadEffects(diagnostics)) return nullptr;
    r->setScene(SampleScene::build());
    // A default camera: outside the object shell, looking at the reflector.
    glm::vec3 eye(0.0f, 1.2f, 4.2f);
    r->setCamera(lookAt(eye, glm::vec3(0.0f), glm::vec3(0, 1, 0)),
                 perspectiveD3D(glm::radians(55.0f), float(options.width) / float(options.height), 0.05f, 200.0f), eye);
    return r;
}

ShowcaseRenderer::~ShowcaseRenderer() {
    // GL objects must die before the device and the context.
    m_effects.clear();
    m_meshes.clear();
    m_chunkMeshes.clear();
    m_fullscreen.reset();
    m_frame.reset();
    m_device.reset();
    m_context.reset();
}

bool ShowcaseRenderer::loadEffects(Diagnostics& diagnostics) {
    const uint32_t n = m_options.paraboloidSize;
    std::vector<std::vector<std::string>> defines = {
        {"PARABOLOID_SIZE=" + std::to_string(n), "PARABOLOID_ATLAS_WIDTH=" + std::to_string(2 * n)},
        {"CUBE_SIZE=" + std::to_string(m_options.cubeSize)},
        {"SPHERE_SIZE=" + std::to_string(m_options.sphereSize)}};
    if (m_options.floatMaps) {
        defines[0].push_back("PARABOLOID_FLOAT");
        defines[1].push_back("CUBE_FLOAT");
        defines[2].push_back("SPHERE_FLOAT");
    }
    bool ok = true;
    for (size_t i = 0; i < 3; ++i) {
        BuildOptions build;
        build.load.defines = defines[i];
        BuildResult built = buildEffect(m_options.effectsDir + "/" + kEffectFiles[i], build, m_device.get());
        diagnostics.append(built.diagnostics);
        if (!built.succeeded()) { ok = false; m_effects.push_back(nullptr); continue; }
        auto slot = std::make_unique<EffectSlot>();
        slot->effect = std::move(built.effect);
        slot->world = slot->effect->parameter("World");
        slot->worldViewProjection = slot->effect->parameter("WorldViewProjection");
        slot->material = slot->effect->parameter("MaterialColor");
        slot->emissive = slot->effect->parameter("Emissive");
        slot->sphereBasis = slot->effect->parameter("SphereMapBasis");
        m_effects.push_back(std::move(slot));
    }
    return ok;
}

gl::Effect& ShowcaseRenderer::effect(Method method) { return *m_effects[size_t(method)]->effect; }

void ShowcaseRenderer::setScene(const SampleScene& scene) {
    m_scene = scene;
    setEnvironment(scene.meshes, scene.environment);
    m_reflectorWorld = scene.reflector.world;
}

void ShowcaseRenderer::setEnvironment(const std::vector<MeshData>& meshes, const std::vector<SceneObject>& objects) {
    m_meshes.clear();
    m_longestEdge.clear();
    for (const MeshData& m : meshes) {
        m_meshes.push_back(gl::Mesh::create(*m_device, m));
        m_longestEdge.push_back(longestEdge(m));
    }
    m_scene.meshes = meshes;
    m_scene.environment = objects;
    splitChunks();
}

void ShowcaseRenderer::setChunkTriangles(uint32_t triangles) {
    m_options.chunkTriangles = triangles;
    splitChunks();
}

void ShowcaseRenderer::splitChunks() {
    m_chunks.clear();
    m_chunkMeshes.clear();
    for (const MeshData& m : m_scene.meshes) {
        m_chunks.push_back(splitMeshIntoChunks(m, m_options.chunkTriangles));
        m_chunkMeshes.emplace_back();
        if (m_chunks.back().size() > 1)
            for (MeshChunk& c : m_chunks.back()) {
                m_chunkMeshes.back().push_back(gl::Mesh::create(*m_device, c.mesh));
                c.mesh = MeshData();  // the bounds and points are what the host keeps
            }
    }
}

void ShowcaseRenderer::setReflectorWorld(const glm::mat4& world) {
    m_reflectorWorld = world;
    m_scene.reflector.world = world;
}

void ShowcaseRenderer::setCamera(const glm::mat4& view, const glm::mat4& projection, glm::vec3 position) {
    m_view = view;
    m_projection = projection;
    m_cameraPosition = position;
}

gl::FrameContext ShowcaseRenderer::frameContext(const gl::HostTarget* target) const {
    gl::FrameContext f;
    f.view = m_view;
    f.projection = m_projection;
    f.cameraPosition = m_cameraPosition;
    f.reflectorTransform = m_reflectorWorld;  // the runtime derives ParaboloidBasis from it
    f.target = target;
    return f;
}

namespace {
// The world matrix's largest axis scale: how much longer a mesh's edges are in the world.
float largestScale(const glm::mat4& world) {
    return std::max({glm::length(glm::vec3(world[0])), glm::length(glm::vec3(world[1])), glm::length(glm::vec3(world[2]))});
}
}  // namespace

bool ShowcaseRenderer::objectNeedsSubdivision(size_t index, float direction) const {
    const SceneObject& o = m_scene.environment[index];
    return boundsNeedSubdivision(o.boundsCentre, o.boundsRadius, m_longestEdge[o.mesh] * largestScale(o.world), direction);
}

float ShowcaseRenderer::guardBand() const {
    float guard = 0.02f;  // the effect's default, unless the effect says otherwise
    if (gl::ParameterHandle h = m_effects[size_t(Method::Paraboloid)]->effect->parameter("ParaboloidGuardBand"))
        if (auto v = m_effects[size_t(Method::Paraboloid)]->effect->get(h); v && !v->numbers.empty()) guard = float(v->numbers[0]);
    return guard;
}

bool ShowcaseRenderer::boundsNeedSubdivision(glm::vec3 centre, float radius, float edge, float direction) const {
    return sphereNeedsSubdivision(paraboloidBasis(m_reflectorWorld), centre, radius, edge, direction, m_options.paraboloidSize,
                                  guardBand(), m_options.subdivisionBowTexels);
}

bool ShowcaseRenderer::drawChunked(gl::Pass& pass, int direction, int subdivided) {
    EffectSlot& s = *m_effects[size_t(Method::Paraboloid)];
    const glm::mat4 basis = paraboloidBasis(m_reflectorWorld);
    const int map = direction > 0 ? 0 : 1;
    bool ok = true;
    auto setObject = [&](const SceneObject& o) {
        bool set = true;
        if (s.world) set = s.effect->set(s.world, o.world) && set;
        if (s.material) set = s.effect->set(s.material, o.color) && set;
        if (s.emissive) set = s.effect->set(s.emissive, o.emissive) && set;
        if (!set && ok) m_diagnostics.error({}, "showcase: per-object parameters of " + pass.name() + " could not be set");
        ok = set && ok;
    };
    for (size_t index : drawOrder()) {
        const SceneObject& o = m_scene.environment[index];
        if (m_options.hostCulling && sphereBehindHemisphere(basis, o.boundsCentre, o.boundsRadius, float(direction))) continue;
        const std::vector<uint8_t>& passes = m_chunkSubdivide[map][index];
        if (passes.empty()) {  // the whole object plainly
            if (subdivided == 1) continue;
            setObject(o);
            ok = pass.draw(m_meshes[o.mesh]) && ok;
            ++m_lastDraws;
            m_lastTriangles += triangleCount(m_scene.meshes[o.mesh]);
            continue;
        }
        bool objectSet = false;
        for (size_t c = 0; c < passes.size(); ++c) {
            if (passes[c] == 2 || passes[c] != uint8_t(subdivided)) continue;  // 2: culled
            if (!objectSet) { setObject(o); objectSet = true; }
            const bool whole = m_chunkMeshes[o.mesh].empty();
            ok = pass.draw(whole ? m_meshes[o.mesh] : m_chunkMeshes[o.mesh][c]) && ok;
            const uint64_t tris = whole ? triangleCount(m_scene.meshes[o.mesh]) : m_chunkMeshes[o.mesh][c].indexCount() / 3;
            ++m_lastDraws;
            m_lastTriangles += tris;
            if (subdivided == 1) { ++m_lastSubdividedDraws; m_lastSubdividedTriangles += tris; }
        }
    }
    return ok;
}

// Scene order, or nearest surface first (fxrt::frontToBackOrder).
std::vector<size_t> ShowcaseRenderer::drawOrder() const {
    if (m_options.frontToBack) return frontToBackOrder(m_scene.environment, glm::vec3(m_reflectorWorld[3]));
    std::vector<size_t> order(m_scene.environment.size());
    for (size_t i = 0; i < order.size(); ++i) order[i] = i;
    return order;
}

bool ShowcaseRenderer::drawEnvironment(Method method, gl::Pass& pass, const glm::mat4* viewProjection, int cullHemisphere,
                                       int cullFace, int subdivided) {
    EffectSlot& s = *m_effects[size_t(method)];
    const glm::mat4 basis = paraboloidBasis(m_reflectorWorld);
    bool ok = true;
    for (size_t index : drawOrder()) {
        const SceneObject& o = m_scene.environment[index];
        if (cullHemisphere != 0 && m_options.hostCulling &&
            sphereBehindHemisphere(basis, o.boundsCentre, o.boundsRadius, float(cullHemisphere)))
            continue;
        if (cullFace >= 0 && sphereOutsideCubeFace(basis, uint32_t(cullFace), o.boundsCentre, o.boundsRadius)) continue;
        if (subdivided >= 0 && m_subdivide[cullHemisphere > 0 ? 0 : 1][index] != (subdivided == 1)) continue;
        bool set = true;
        if (s.world) set = s.effect->set(s.world, o.world) && set;
        if (viewProjection && s.worldViewProjection) set = s.effect->set(s.worldViewProjection, *viewProjection * o.world) && set;
        if (s.material) set = s.effect->set(s.material, o.color) && set;
        if (s.emissive) set = s.effect->set(s.emissive, o.emissive) && set;
        if (!set && ok) m_diagnostics.error({}, "showcase: per-object parameters of " + pass.name() + " could not be set");
        ok = set && ok;
        ok = pass.draw(m_meshes[o.mesh]) && ok;
        ++m_lastDraws;
        if (subdivided == 1) {
            ++m_lastSubdividedDraws;
            m_lastSubdividedTriangles += triangleCount(m_scene.meshes[o.mesh]);
        }
        m_lastTriangles += triangleCount(m_scene.meshes[o.mesh]);
    }
    return ok;
}

// cullKind: 0 none, 1 per-hemisphere (pass 0 front, pass 1 back), 2 per cube face (pass i),
// 3 selective (passes front plain, front subdivided, back plain, back subdivided; the
// hemisphere's host culling applies when enabled).
bool ShowcaseRenderer::runTechnique(Method method, const char* name, const gl::FrameContext& frame, int cullKind) {
    gl::Effect& e = effect(method);
    gl::Technique* t = e.findTechnique(name);
    if (!t) {
        m_diagnostics.error({}, std::string("showcase: technique '") + name + "' missing from " + kEffectFiles[size_t(method)]);
        return false;
    }
    m_lastDraws = 0;
    m_lastTriangles = 0;
    m_lastSubdividedDraws = 0;
    m_lastSubdividedTriangles = 0;
    bool ok = true;
    if (cullKind == 4) {
        // Per map and object: no entry where the whole object is drawn plainly; else per
        // chunk 0 plain, 1 subdivided, 2 culled (behind the hemisphere, with host culling).
        const glm::mat4 basis = paraboloidBasis(m_reflectorWorld);
        for (int map = 0; map < 2; ++map) {
            const float direction = map == 0 ? 1.0f : -1.0f;
            m_chunkSubdivide[map].assign(m_scene.environment.size(), {});
            for (size_t k = 0; k < m_scene.environment.size(); ++k) {
                if (!objectNeedsSubdivision(k, direction)) continue;
                const SceneObject& o = m_scene.environment[k];
                const float scale = largestScale(o.world);
                const glm::mat4 toParaboloid = basis * o.world;
                for (const MeshChunk& c : m_chunks[o.mesh]) {
                    const glm::vec3 centre(o.world * glm::vec4(c.centre, 1.0f));
                    const float radius = c.radius * scale;
                    // Two bounds on every edge's own bound (what the GS tests): take the smaller.
                    const float bow = std::min(chunkBowTexels(toParaboloid, c.points, c.longestEdge * scale, direction,
                                                              m_options.paraboloidSize, guardBand()),
                                               paraboloidBowTexels(basis, centre, radius, c.longestEdge * scale, direction,
                                                                   m_options.paraboloidSize, guardBand()));
                    uint8_t v = bow > m_options.subdivisionBowTexels ? 1 : 0;
                    if (m_options.hostCulling && sphereBehindHemisphere(basis, centre, radius, direction)) v = 2;
                    m_chunkSubdivide[map][k].push_back(v);
                }
            }
        }
        if (gl::ParameterHandle h = e.parameter("SubdivisionBowTexels")) e.set(h, m_options.shaderBowTexels > 0.0f ? m_options.shaderBowTexels : m_options.subdivisionBowTexels);
    }
    if (cullKind == 3)
        for (int map = 0; map < 2; ++map) {
            m_subdivide[map].assign(m_scene.environment.size(), false);
            for (size_t k = 0; k < m_scene.environment.size(); ++k)
                m_subdivide[map][k] = objectNeedsSubdivision(k, map == 0 ? 1.0f : -1.0f);
        }
    for (uint32_t i = 0; i < t->passCount(); ++i) {
        gl::Pass& p = t->pass(i);
        if (!p.apply(frame)) { ok = false; continue; }
        if (cullKind == 3) {
            ok = drawEnvironment(method, p, nullptr, i < 2 ? 1 : -1, -1, int(i % 2)) && ok;
            continue;
        }
        if (cullKind == 4) {
            ok = drawChunked(p, i < 2 ? 1 : -1, int(i % 2)) && ok;
            continue;
        }
        int hemisphere = cullKind == 1 && m_options.hostCulling ? (i == 0 ? 1 : -1) : 0;
        int face = cullKind == 2 && m_options.hostCulling ? int(i) : -1;
        ok = drawEnvironment(method, p, nullptr, hemisphere, face) && ok;
    }
    return ok;
}

bool ShowcaseRenderer::generateParaboloid(ParaboloidGeneration g) {
    const gl::FrameContext frame = frameContext(m_frame.get());
    switch (g) {
        case ParaboloidGeneration::Seed: return runTechnique(Method::Paraboloid, "GenerateParaboloidMaps", frame, 1);
        case ParaboloidGeneration::Seamless: return runTechnique(Method::Paraboloid, "GenerateParaboloidMapsSeamless", frame, 1);
        case ParaboloidGeneration::Subdivided: return runTechnique(Method::Paraboloid, "GenerateParaboloidMapsSubdivided", frame, 1);
        case ParaboloidGeneration::Atlas: return runTechnique(Method::Paraboloid, "GenerateParaboloidAtlas", frame, 0);
        case ParaboloidGeneration::Selective: return runTechnique(Method::Paraboloid, "GenerateParaboloidMapsSelective", frame, 3);
        case ParaboloidGeneration::Clipped: return runTechnique(Method::Paraboloid, "GenerateParaboloidMapsClipped", frame, 1);
        case ParaboloidGeneration::Chunked: return runTechnique(Method::Paraboloid, "GenerateParaboloidMapsChunked", frame, 4);
    }
    return false;
}

bool ShowcaseRenderer::generateCube(CubeGeneration g) {
    const gl::FrameContext frame = frameContext(m_frame.get());
    return g == CubeGeneration::SixPass ? runTechnique(Method::Cube, "GenerateCubeMap", frame, 2)
                                        : runTechnique(Method::Cube, "GenerateCubeMapLayered", frame, 0);
}

bool ShowcaseRenderer::generateSphere() {
    EffectSlot& s = *m_effects[size_t(Method::Sphere)];
    // Probes need the same basis as the other methods; pictures want it facing the camera.
    glm::mat4 basis = m_sphereViewAligned ? viewAlignedBasis(glm::vec3(m_reflectorWorld[3]), m_cameraPosition)
                                          : paraboloidBasis(m_reflectorWorld);
    if (s.sphereBasis) s.effect->set(s.sphereBasis, basis);
    return runTechnique(Method::Sphere, "GenerateSphereMap", frameContext(m_frame.get()), 0);
}

bool ShowcaseRenderer::drawFrame(Method method, ParaboloidLookup lookup) {
    const gl::FrameContext frame = frameContext(m_frame.get());
    const glm::mat4 viewProjection = m_projection * m_view;
    // The environment, through the paraboloid effect's RenderScene (it clears the frame).
    gl::Technique* scene = effect(Method::Paraboloid).findTechnique("RenderScene");
    if (!scene) return false;
    gl::Pass& envPass = scene->pass(0);
    bool ok = envPass.apply(frame);
    const uint32_t draws = m_lastDraws;
    const uint64_t triangles = m_lastTriangles;
    if (ok) ok = drawEnvironment(Method::Paraboloid, envPass, &viewProjection, 0, -1);
    m_lastDraws = draws;
    m_lastTriangles = triangles;

    const char* technique = "ParaboloidReflection";
    if (method == Method::Paraboloid && lookup == ParaboloidLookup::Seamless) technique = "ParaboloidReflectionSeamless";
    if (method == Method::Paraboloid && lookup == ParaboloidLookup::Atlas) technique = "ParaboloidReflectionAtlas";
    if (method == Method::Cube) technique = "CubeReflection";
    if (method == Method::Sphere) technique = "SphereReflection";
    EffectSlot& s = *m_effects[size_t(method)];
    gl::Technique* t = s.effect->findTechnique(technique);
    if (!t) return false;
    gl::Pass& p = t->pass(0);
    if (!p.apply(frame)) return false;
    if (s.world) s.effect->set(s.world, m_reflectorWorld);
    if (s.worldViewProjection) s.effect->set(s.worldViewProjection, viewProjection * m_reflectorWorld);
    if (s.material) s.effect->set(s.material, glm::vec4(1.0f));
    return p.draw(m_meshes[m_scene.reflector.mesh]) && ok;
}

ProbeImage ShowcaseRenderer::probe(Method method, ParaboloidLookup lookup, ProbeKind kind, uint32_t width, uint32_t height) {
    ProbeImage out;
    gl::HostTarget target = gl::HostTarget::create(*m_device, width, height);
    std::string name = kind == ProbeKind::Error ? "ProbeError" : "ProbeLuminance";
    if (method == Method::Paraboloid)
        name += lookup == ParaboloidLookup::Seed ? "Seed" : lookup == ParaboloidLookup::Seamless ? "Seamless" : "Atlas";
    gl::Technique* t = effect(method).findTechnique(name);
    if (!t) {
        m_diagnostics.error({}, "showcase: probe technique '" + name + "' missing");
        return out;
    }
    gl::Pass& p = t->pass(0);
    if (!p.apply(frameContext(&target)) || !p.draw(*m_fullscreen)) return out;
    out.width = width;
    out.height = height;
    out.rgba = target.readRgba8();
    return out;
}

void ShowcaseRenderer::finish() { m_context->swapBuffers(); }

Image ShowcaseRenderer::frameImage() const {
    Image img(m_frame->width(), m_frame->height());
    img.bytes() = m_frame->readRgba8();
    return img;
}

Image ShowcaseRenderer::mapImage(Method method, const std::string& texture, uint32_t layer) {
    uint32_t w = 0, h = 0;
    std::vector<uint8_t> bytes = effect(method).readRenderTarget(texture, layer, &w, &h);
    if (bytes.empty()) return {};
    Image img(w, h);
    img.bytes() = std::move(bytes);
    return img;
}

Image ShowcaseRenderer::cubeCrossImage() {
    const uint32_t m = m_options.cubeSize;
    Image cross(4 * m, 3 * m);
    // Horizontal cross: -X +Z +X -Z in the middle row, +Y above +Z, -Y below.
    const uint32_t cells[6][2] = {{2, 1}, {0, 1}, {1, 0}, {1, 2}, {1, 1}, {3, 1}};
    for (uint32_t f = 0; f < 6; ++f) {
        Image face = mapImage(Method::Cube, "EnvCube", f);
        if (face.width() != m || face.height() != m) continue;
        for (uint32_t y = 0; y < m; ++y)
            std::memcpy(&cross.bytes()[((size_t(cells[f][1]) * m + y) * 4 * m + size_t(cells[f][0]) * m) * 4],
                        &face.bytes()[size_t(y) * m * 4], size_t(m) * 4);
    }
    return cross;
}

Diagnostics ShowcaseRenderer::takeDiagnostics() {
    Diagnostics d = std::move(m_diagnostics);
    m_diagnostics = Diagnostics();
    for (auto& s : m_effects)
        if (s) d.append(s->effect->takeDiagnostics());
    return d;
}

void useMixedDirectionEnvironment(ShowcaseRenderer& r, const glm::mat4& reflector, uint32_t skySlices, uint32_t skyStacks) {
    const glm::mat4 toWorld = glm::inverse(paraboloidBasis(reflector));
    std::vector<glm::vec3> centres;
    for (int k = 0; k < 8; ++k) {
        const float a = 0.785398f * float(k) + 0.2f;
        centres.push_back({3.0f * std::cos(a), 3.0f * std::sin(a), 0.0f});
    }
    for (int k = 0; k < 4; ++k) {
        const float a = 1.570796f * float(k) + 0.6f;
        centres.push_back({3.2f * std::cos(a), 3.2f * std::sin(a), k % 2 ? 0.25f : -0.25f});
    }
    for (float z : {1.0f, -1.0f}) {
        centres.push_back({0.0f, 0.0f, 3.0f * z});
        centres.push_back({0.9f, -0.7f, 2.6f * z});
    }
    SampleScene s = r.scene();
    s.meshes.clear();
    s.environment.clear();
    s.meshes.push_back(makeDirectionSphere(50.0f, skySlices, skyStacks));
    SceneObject sky;
    sky.mesh = 0;
    sky.emissive = 1.0f;
    sky.boundsRadius = 50.0f;
    s.environment.push_back(sky);
    const float radius = 0.4f;
    for (const glm::vec3& c : centres) {
        const glm::vec3 world(toWorld * glm::vec4(c, 1.0f));
        MeshData m = makeUvSphere({radius, 32, 16, glm::vec4(1.0f), false});
        for (VertexStream& st : m.streams)
            if (st.semantic == "POSITION0")
                for (size_t v = 0; v + 2 < st.data.size(); v += 3)
                    for (int k = 0; k < 3; ++k) st.data[v + k] += world[k];
        const VertexStream* pos = m.stream("POSITION0");
        for (VertexStream& st : m.streams)
            if (st.semantic == "COLOR0")
                for (size_t v = 0; v < m.vertexCount(); ++v) {
                    const glm::vec3 p(pos->data[3 * v], pos->data[3 * v + 1], pos->data[3 * v + 2]);
                    const glm::vec3 e = encodeDirection(glm::normalize(p));
                    for (int k = 0; k < 3; ++k) st.data[st.components * v + k] = e[k];
                }
        SceneObject o;
        o.mesh = uint32_t(s.meshes.size());
        o.emissive = 1.0f;
        o.boundsCentre = world;
        o.boundsRadius = radius;
        s.meshes.push_back(std::move(m));
        s.environment.push_back(o);
    }
    s.reflector.mesh = uint32_t(s.meshes.size());
    s.meshes.push_back(makeUvSphere({1.0f, 64, 32}));
    r.setScene(s);
    r.setReflectorWorld(reflector);
}

}  // namespace fxrt::showcase
