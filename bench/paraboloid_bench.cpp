// paraboloid_bench: the dual paraboloid showcase's figures, in one run.
//
//   paraboloid_bench [--quick] [--frames K]
//
// Speed: map generation and whole-frame time for every method (paraboloid two-pass as in
// the article, with host hemisphere culling, with the guard band, GS-subdivided, one-pass
// atlas; cube six-pass, with host face culling, one-pass GS layered; sphere map) at equal
// worst-case angular resolution (N = 2M) and at equal texel count (2N^2 = 6M^2), ratios
// against the six-pass cube from the same run, and the article's two-pass paraboloid and
// the six-pass cube redone by hand-written GL (through the same GL function table) for
// the fxrt/hand ratio. Quality: angular error (mean/p99/max, centre and rim bands, holes)
// through every method against a direction-encoding environment, swept over its
// tessellation; seam metrics; sampling-density ratios. Conditions are pinned and printed:
// Mesa's shader cache off, LP_NUM_THREADS, malloc thresholds (mallopt), page faults.
#include <malloc.h>
#include <sys/resource.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <functional>
#include <string>
#include <vector>

#include <glm/gtc/type_ptr.hpp>

#include "fxrt/gl/mesh.h"
#include "fxrt/scene/environment_mapping.h"
#include "fxrt/scene/orbit_camera.h"
#include "fxrt/scene/primitives.h"
#include "fxrt/scene/transforms.h"
#include "probe_stats.h"
#include "showcase_renderer.h"

using namespace fxrt;
using namespace fxrt::showcase;

namespace {

long minorFaults() {
    rusage u{};
    getrusage(RUSAGE_SELF, &u);
    return u.ru_minflt + u.ru_majflt;
}

struct Timing {
    double ms = 0.0;      // median
    double faults = 0.0;  // page faults per repetition
};

Timing measure(ShowcaseRenderer& r, const std::function<void()>& work, uint32_t repeats) {
    r.finish();
    work();  // warm-up: llvmpipe JIT-compiles shaders on first draw
    r.finish();
    std::vector<double> t;
    long f0 = minorFaults();
    for (uint32_t i = 0; i < repeats; ++i) {
        auto a = std::chrono::steady_clock::now();
        work();
        r.finish();
        t.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - a).count());
    }
    long f1 = minorFaults();
    std::sort(t.begin(), t.end());
    return {t[t.size() / 2], double(f1 - f0) / repeats};
}

// fxrt and hand-written GL alternated frame by frame in one loop, so drift of the machine
// (other processes, llvmpipe thread scheduling) lands on both sides alike; the ratio is the
// median of the per-pair ratios.
struct PairTiming {
    double fxrtMs = 0.0, handMs = 0.0, ratio = 0.0;
};

PairTiming measureAlternated(ShowcaseRenderer& r, const std::function<void()>& fxrtWork,
                             const std::function<void()>& handWork, uint32_t pairs) {
    auto timeOnce = [&](const std::function<void()>& work) {
        auto a = std::chrono::steady_clock::now();
        work();
        r.finish();
        return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - a).count();
    };
    r.finish();
    fxrtWork(); handWork();  // warm-up: llvmpipe JIT-compiles shaders on first draw
    r.finish();
    std::vector<double> f, h, ratio;
    for (uint32_t i = 0; i < pairs; ++i) {
        // Alternate which side goes first, so neither always follows the other.
        double tf, th;
        if (i % 2 == 0) { tf = timeOnce(fxrtWork); th = timeOnce(handWork); }
        else { th = timeOnce(handWork); tf = timeOnce(fxrtWork); }
        f.push_back(tf); h.push_back(th); ratio.push_back(tf / th);
    }
    auto median = [](std::vector<double> v) { std::sort(v.begin(), v.end()); return v[v.size() / 2]; };
    return {median(f), median(h), median(ratio)};
}

// ---------------------------------------------------------------------------------------
// Hand-written GL baseline: the article's two-pass paraboloid and the six-pass cube, and
// the frame around each, with the same meshes, the same shading and one uniform buffer
// update per draw, through fxrt's GL function table (the benchmark is the one place
// outside src/fxrt/gl that issues GL calls, to have something to compare with).
const char* kCommonGlsl = R"(#version 450
layout(std140, binding = 0) uniform Object { mat4 world; mat4 wvp; vec4 material; vec4 emissiveFarDirFace; mat4 basis; vec4 camera; };
vec3 shade(vec4 c, vec3 n) {
    vec3 L = normalize(vec3(0.4, 0.8, 0.45));
    vec3 lit = vec3(0.18, 0.2, 0.24) + vec3(1.0, 0.97, 0.9) * clamp(dot(normalize(n), L), 0.0, 1.0);
    return (c * material).rgb * mix(lit, vec3(1.0), emissiveFarDirFace.x);
}
)";
const char* kParaboloidVs = R"(
layout(location = 0) in vec3 position; layout(location = 1) in vec3 normal; layout(location = 3) in vec4 color;
layout(location = 0) out vec4 vColor; layout(location = 1) out vec3 vNormal; layout(location = 2) out float vHemi;
void main() {
    vec4 P = basis * (world * vec4(position, 1.0));
    P /= P.w;
    P.z *= emissiveFarDirFace.z;
    float L = length(P.xyz);
    P.xyz /= L;
    vHemi = P.z;
    P.z += 1.0;
    P.xy /= P.z;
    gl_Position = vec4(P.xy, L / emissiveFarDirFace.y, 1.0);
    vColor = color;
    vNormal = normalize(mat3(world) * normal);
})";
const char* kCubeVs = R"(
layout(location = 0) in vec3 position; layout(location = 1) in vec3 normal; layout(location = 3) in vec4 color;
layout(location = 0) out vec4 vColor; layout(location = 1) out vec3 vNormal; layout(location = 2) out float vHemi;
const vec3 R[6] = vec3[](vec3(0,0,-1), vec3(0,0,1), vec3(1,0,0), vec3(1,0,0), vec3(1,0,0), vec3(-1,0,0));
const vec3 U[6] = vec3[](vec3(0,1,0), vec3(0,1,0), vec3(0,0,-1), vec3(0,0,1), vec3(0,1,0), vec3(0,1,0));
const vec3 F[6] = vec3[](vec3(1,0,0), vec3(-1,0,0), vec3(0,1,0), vec3(0,-1,0), vec3(0,0,1), vec3(0,0,-1));
void main() {
    int face = int(emissiveFarDirFace.w);
    vec3 p = (basis * (world * vec4(position, 1.0))).xyz;
    vec3 f = vec3(dot(p, R[face]), dot(p, U[face]), dot(p, F[face]));
    float n = 0.05, fa = emissiveFarDirFace.y, a = fa / (fa - n);
    gl_Position = vec4(f.x, f.y, f.z * a - n * a, f.z);
    vColor = color;
    vNormal = normalize(mat3(world) * normal);
    vHemi = 1.0;
})";
const char* kSceneVs = R"(
layout(location = 0) in vec3 position; layout(location = 1) in vec3 normal; layout(location = 3) in vec4 color;
layout(location = 0) out vec4 vColor; layout(location = 1) out vec3 vNormal; layout(location = 2) out float vHemi;
void main() { gl_Position = wvp * vec4(position, 1.0); vColor = color; vNormal = normalize(mat3(world) * normal); vHemi = 1.0; })";
const char* kShadeFs = R"(
layout(location = 0) in vec4 vColor; layout(location = 1) in vec3 vNormal; layout(location = 2) in float vHemi;
layout(location = 0) out vec4 outColor;
void main() { if (vHemi < 0.0) discard; outColor = vec4(shade(vColor, vNormal), (vColor * material).a); })";
const char* kReflectVs = R"(
layout(location = 0) in vec3 position; layout(location = 1) in vec3 normal;
layout(location = 0) out vec3 vNormal; layout(location = 1) out vec3 vEye;
void main() { vec4 w = world * vec4(position, 1.0); gl_Position = wvp * vec4(position, 1.0);
              vNormal = normalize(mat3(world) * normal); vEye = w.xyz - camera.xyz; })";
const char* kParaboloidFs = R"(
layout(location = 0) in vec3 vNormal; layout(location = 1) in vec3 vEye; layout(location = 0) out vec4 outColor;
layout(binding = 0) uniform sampler2D frontMap; layout(binding = 1) uniform sampler2D backMap;
void main() {
    vec3 R = mat3(basis) * reflect(normalize(vEye), normalize(vNormal));
    vec2 f = vec2(R.x / (2.0 * (1.0 + R.z)) + 0.5, 1.0 - (R.y / (2.0 * (1.0 + R.z)) + 0.5));
    vec2 b = vec2(R.x / (2.0 * (1.0 - R.z)) + 0.5, 1.0 - (R.y / (2.0 * (1.0 - R.z)) + 0.5));
    outColor = max(texture(frontMap, f), texture(backMap, b));
})";
const char* kCubeFs = R"(
layout(location = 0) in vec3 vNormal; layout(location = 1) in vec3 vEye; layout(location = 0) out vec4 outColor;
layout(binding = 0) uniform samplerCube envMap;
void main() { outColor = texture(envMap, mat3(basis) * reflect(normalize(vEye), normalize(vNormal))); })";

struct ObjectBlock {
    float world[16], wvp[16], material[4], emissiveFarDirFace[4], basis[16], camera[4];
};

class HandWrittenGl {
public:
    HandWrittenGl(gl::Device& device, const SampleScene& scene, uint32_t n, uint32_t m, uint32_t w, uint32_t h)
        : m_gl(device.functions()), m_device(device), m_scene(scene), m_n(n), m_m(m), m_w(w), m_h(h) {
        const gl::Functions& g = m_gl;
        m_paraboloid = program(kParaboloidVs, kShadeFs);
        m_cube = program(kCubeVs, kShadeFs);
        m_sceneProgram = program(kSceneVs, kShadeFs);
        m_reflectParaboloid = program(kReflectVs, kParaboloidFs);
        m_reflectCube = program(kReflectVs, kCubeFs);
        for (const MeshData& mesh : scene.meshes) m_meshes.push_back(upload(mesh));
        g.CreateBuffers(1, &m_ubo);
        g.NamedBufferData(m_ubo, sizeof(ObjectBlock), nullptr, GL_DYNAMIC_DRAW);
        auto tex2d = [&](GLenum format, uint32_t a, uint32_t b) {
            GLuint t; g.CreateTextures(GL_TEXTURE_2D, 1, &t); g.TextureStorage2D(t, 1, format, a, b); return t; };
        m_front = tex2d(GL_RGBA8, n, n);
        m_back = tex2d(GL_RGBA8, n, n);
        m_pdepth = tex2d(GL_DEPTH24_STENCIL8, n, n);
        g.CreateTextures(GL_TEXTURE_CUBE_MAP, 1, &m_cubeTex);
        g.TextureStorage2D(m_cubeTex, 1, GL_RGBA8, m, m);
        m_cdepth = tex2d(GL_DEPTH24_STENCIL8, m, m);
        m_frameColor = tex2d(GL_RGBA8, w, h);
        m_frameDepth = tex2d(GL_DEPTH24_STENCIL8, w, h);
        auto fbo = [&](GLuint color, GLint layer, GLuint depth) {
            GLuint f; g.CreateFramebuffers(1, &f);
            if (layer < 0) g.NamedFramebufferTexture(f, GL_COLOR_ATTACHMENT0, color, 0);
            else g.NamedFramebufferTextureLayer(f, GL_COLOR_ATTACHMENT0, color, 0, layer);
            g.NamedFramebufferTexture(f, GL_DEPTH_STENCIL_ATTACHMENT, depth, 0);
            return f; };
        m_fboFront = fbo(m_front, -1, m_pdepth);
        m_fboBack = fbo(m_back, -1, m_pdepth);
        for (int f = 0; f < 6; ++f) m_fboCube[f] = fbo(m_cubeTex, f, m_cdepth);
        m_fboFrame = fbo(m_frameColor, -1, m_frameDepth);
        g.CreateSamplers(1, &m_border);
        g.SamplerParameteri(m_border, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
        g.SamplerParameteri(m_border, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
        g.SamplerParameteri(m_border, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_BORDER);
        g.SamplerParameteri(m_border, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_BORDER);
        const float black[4] = {0, 0, 0, 0};
        g.SamplerParameterfv(m_border, GL_TEXTURE_BORDER_COLOR, black);
        g.CreateSamplers(1, &m_clamp);
        g.SamplerParameteri(m_clamp, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
        g.SamplerParameteri(m_clamp, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
        g.SamplerParameteri(m_clamp, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
        g.SamplerParameteri(m_clamp, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
        g.SamplerParameteri(m_clamp, GL_TEXTURE_WRAP_R, GL_CLAMP_TO_EDGE);
        m_device.state().invalidate();
    }

    bool ok() const { return m_ok; }
    const std::string& error() const { return m_error; }

    void generateParaboloid(const glm::mat4& basis) {
        for (int pass = 0; pass < 2; ++pass) {
            begin(pass == 0 ? m_fboFront : m_fboBack, m_n, m_n, m_paraboloid, pass == 0 ? GL_BACK : GL_FRONT);
            drawEnvironment(basis, nullptr, pass == 0 ? 1.0f : -1.0f, 0.0f);
        }
        m_device.state().invalidate();
    }
    void generateCube(const glm::mat4& basis) {
        for (int face = 0; face < 6; ++face) {
            begin(m_fboCube[face], m_m, m_m, m_cube, GL_BACK);
            drawEnvironment(basis, nullptr, 1.0f, float(face));
        }
        m_device.state().invalidate();
    }
    void drawFrame(bool paraboloid, const glm::mat4& basis, const glm::mat4& vp, const glm::mat4& reflector, glm::vec3 eye) {
        const gl::Functions& g = m_gl;
        begin(m_fboFrame, m_w, m_h, m_sceneProgram, GL_FRONT);
        drawEnvironment(basis, &vp, 1.0f, 0.0f);
        g.UseProgram(paraboloid ? m_reflectParaboloid : m_reflectCube);
        if (paraboloid) {
            g.BindTextureUnit(0, m_front); g.BindSampler(0, m_border);
            g.BindTextureUnit(1, m_back); g.BindSampler(1, m_border);
        } else {
            g.BindTextureUnit(0, m_cubeTex); g.BindSampler(0, m_clamp);
        }
        ObjectBlock b = block(reflector, vp * reflector, glm::vec4(1.0f), 0.0f, 1.0f, 0.0f, basis, eye);
        g.NamedBufferSubData(m_ubo, 0, sizeof b, &b);
        drawMesh(m_meshes[m_scene.reflector.mesh]);
        m_device.state().invalidate();
    }

private:
    struct GpuMesh { GLuint vao = 0; GLsizei count = 0; std::vector<GLuint> buffers; };

    GLuint program(const char* vs, const char* fs) {
        const gl::Functions& g = m_gl;
        auto shader = [&](GLenum type, const char* body) {
            GLuint s = g.CreateShader(type);
            const char* parts[2] = {kCommonGlsl, body};
            g.ShaderSource(s, 2, parts, nullptr);
            g.CompileShader(s);
            GLint okv = 0;
            g.GetShaderiv(s, GL_COMPILE_STATUS, &okv);
            if (!okv) { char log[2048]; g.GetShaderInfoLog(s, sizeof log, nullptr, log); m_ok = false; m_error += log; }
            return s; };
        GLuint p = g.CreateProgram();
        GLuint a = shader(GL_VERTEX_SHADER, vs), b = shader(GL_FRAGMENT_SHADER, fs);
        g.AttachShader(p, a);
        g.AttachShader(p, b);
        g.LinkProgram(p);
        GLint okv = 0;
        g.GetProgramiv(p, GL_LINK_STATUS, &okv);
        if (!okv) { char log[2048]; g.GetProgramInfoLog(p, sizeof log, nullptr, log); m_ok = false; m_error += log; }
        g.DeleteShader(a);
        g.DeleteShader(b);
        return p;
    }
    GpuMesh upload(const MeshData& mesh) {
        const gl::Functions& g = m_gl;
        GpuMesh out;
        g.CreateVertexArrays(1, &out.vao);
        const char* semantics[4] = {"POSITION0", "NORMAL0", "TEXCOORD0", "COLOR0"};
        for (GLuint loc = 0; loc < 4; ++loc) {
            const VertexStream* s = mesh.stream(semantics[loc]);
            if (!s) continue;
            GLuint buf;
            g.CreateBuffers(1, &buf);
            g.NamedBufferStorage(buf, s->data.size() * sizeof(float), s->data.data(), 0);
            g.VertexArrayVertexBuffer(out.vao, loc, buf, 0, GLsizei(s->components * sizeof(float)));
            g.VertexArrayAttribFormat(out.vao, loc, GLint(s->components), GL_FLOAT, GL_FALSE, 0);
            g.VertexArrayAttribBinding(out.vao, loc, loc);
            g.EnableVertexArrayAttrib(out.vao, loc);
            out.buffers.push_back(buf);
        }
        GLuint ibo;
        g.CreateBuffers(1, &ibo);
        g.NamedBufferStorage(ibo, mesh.indices.size() * sizeof(uint32_t), mesh.indices.data(), 0);
        g.VertexArrayElementBuffer(out.vao, ibo);
        out.buffers.push_back(ibo);
        out.count = GLsizei(mesh.indices.size());
        return out;
    }
    void begin(GLuint fbo, uint32_t w, uint32_t h, GLuint program, GLenum cull) {
        const gl::Functions& g = m_gl;
        g.BindFramebuffer(GL_DRAW_FRAMEBUFFER, fbo);
        g.Viewport(0, 0, GLsizei(w), GLsizei(h));
        g.Disable(GL_SCISSOR_TEST);
        g.Disable(GL_BLEND);
        g.ColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
        g.DepthMask(GL_TRUE);
        const float clear[4] = {0, 0, 0, 0};
        const float depth = 1.0f;
        g.ClearNamedFramebufferfv(fbo, GL_COLOR, 0, clear);
        g.ClearNamedFramebufferfv(fbo, GL_DEPTH, 0, &depth);
        g.Enable(GL_DEPTH_TEST);
        g.DepthFunc(GL_LEQUAL);
        g.Enable(GL_CULL_FACE);
        g.CullFace(cull);
        g.UseProgram(program);
        g.BindBufferBase(GL_UNIFORM_BUFFER, 0, m_ubo);
    }
    static ObjectBlock block(const glm::mat4& world, const glm::mat4& wvp, glm::vec4 material, float emissive, float direction,
                             float face, const glm::mat4& basis, glm::vec3 eye) {
        ObjectBlock b;
        std::memcpy(b.world, glm::value_ptr(world), 64);
        std::memcpy(b.wvp, glm::value_ptr(wvp), 64);
        std::memcpy(b.material, glm::value_ptr(material), 16);
        b.emissiveFarDirFace[0] = emissive;
        b.emissiveFarDirFace[1] = 200.0f;
        b.emissiveFarDirFace[2] = direction;
        b.emissiveFarDirFace[3] = face;
        std::memcpy(b.basis, glm::value_ptr(basis), 64);
        b.camera[0] = eye.x; b.camera[1] = eye.y; b.camera[2] = eye.z; b.camera[3] = 1.0f;
        return b;
    }
    void drawEnvironment(const glm::mat4& basis, const glm::mat4* vp, float direction, float face) {
        for (const SceneObject& o : m_scene.environment) {
            ObjectBlock b = block(o.world, vp ? *vp * o.world : glm::mat4(1.0f), o.color, o.emissive, direction, face, basis, {});
            m_gl.NamedBufferSubData(m_ubo, 0, sizeof b, &b);
            drawMesh(m_meshes[o.mesh]);
        }
    }
    void drawMesh(const GpuMesh& m) {
        m_gl.BindVertexArray(m.vao);
        m_gl.DrawElements(GL_TRIANGLES, m.count, GL_UNSIGNED_INT, nullptr);
    }

    const gl::Functions& m_gl;
    gl::Device& m_device;
    const SampleScene& m_scene;
    uint32_t m_n, m_m, m_w, m_h;
    bool m_ok = true;
    std::string m_error;
    GLuint m_paraboloid = 0, m_cube = 0, m_sceneProgram = 0, m_reflectParaboloid = 0, m_reflectCube = 0, m_ubo = 0;
    GLuint m_front = 0, m_back = 0, m_pdepth = 0, m_cubeTex = 0, m_cdepth = 0, m_frameColor = 0, m_frameDepth = 0;
    GLuint m_fboFront = 0, m_fboBack = 0, m_fboCube[6] = {}, m_fboFrame = 0, m_border = 0, m_clamp = 0;
    std::vector<GpuMesh> m_meshes;
};

// ---------------------------------------------------------------------------------------
std::unique_ptr<ShowcaseRenderer> makeRenderer(uint32_t n, uint32_t m, bool floatMaps, uint32_t w, uint32_t h) {
    RendererOptions o;
    o.effectsDir = std::string(FXRT_SOURCE_DIR) + "/effects";
    o.paraboloidSize = n;
    o.cubeSize = m;
    o.sphereSize = n;
    o.floatMaps = floatMaps;
    o.width = w;
    o.height = h;
    Diagnostics d;
    auto r = ShowcaseRenderer::create(o, d);
    for (const auto& x : d.items()) std::fprintf(stderr, "%s\n", formatGcc(x).c_str());
    return r;
}

void speedTable(uint32_t n, uint32_t m, const char* title, uint32_t repeats) {
    const uint32_t w = 960, h = 640;
    auto r = makeRenderer(n, m, false, w, h);
    if (!r) { std::printf("  (renderer failed)\n"); return; }
    OrbitCamera cam(glm::vec3(0.0f), 3.6f, 0.5f, 0.25f);
    r->setCamera(cam.view(), cam.projection(float(w) / h), cam.position());
    r->setReflectorWorld(r->scene().reflectorWorld(1.0f));
    const glm::mat4 basis = paraboloidBasis(r->scene().reflectorWorld(1.0f));

    std::printf("\n== speed: %s (paraboloid N=%u: %u texels; cube M=%u: %u texels; frame %ux%u; %u triangles a pass)\n", title,
                n, 2 * n * n, m, 6 * m * m, w, h, r->scene().environmentTriangles());
    struct Row { std::string name; std::function<void()> gen; std::function<void()> frame; bool cull; };
    std::vector<Row> rows = {
        {"paraboloid two-pass (article)", [&] { r->generateParaboloid(ParaboloidGeneration::Seed); },
         [&] { r->drawFrame(Method::Paraboloid, ParaboloidLookup::Seed); }, false},
        {"paraboloid two-pass + host hemisphere cull", [&] { r->generateParaboloid(ParaboloidGeneration::Seed); },
         [&] { r->drawFrame(Method::Paraboloid, ParaboloidLookup::Seed); }, true},
        {"paraboloid two-pass + guard band (seam fix)", [&] { r->generateParaboloid(ParaboloidGeneration::Seamless); },
         [&] { r->drawFrame(Method::Paraboloid, ParaboloidLookup::Seamless); }, true},
        {"paraboloid GS-subdivided (rim fix)", [&] { r->generateParaboloid(ParaboloidGeneration::Subdivided); },
         [&] { r->drawFrame(Method::Paraboloid, ParaboloidLookup::Seamless); }, true},
        {"paraboloid one pass (GS atlas)", [&] { r->generateParaboloid(ParaboloidGeneration::Atlas); },
         [&] { r->drawFrame(Method::Paraboloid, ParaboloidLookup::Atlas); }, false},
        {"cube six-pass", [&] { r->generateCube(CubeGeneration::SixPass); }, [&] { r->drawFrame(Method::Cube); }, false},
        {"cube six-pass + host face cull", [&] { r->generateCube(CubeGeneration::SixPass); }, [&] { r->drawFrame(Method::Cube); }, true},
        {"cube one pass (GS layered)", [&] { r->generateCube(CubeGeneration::Layered); }, [&] { r->drawFrame(Method::Cube); }, false},
        {"sphere map one pass", [&] { r->generateSphere(); }, [&] { r->drawFrame(Method::Sphere); }, false},
    };
    std::vector<Timing> gens, frames;
    std::vector<uint32_t> draws;
    for (Row& row : rows) {
        r->setHostCulling(row.cull);
        gens.push_back(measure(*r, row.gen, repeats));
        draws.push_back(r->lastDrawCount());
        frames.push_back(measure(*r, [&] { row.gen(); row.frame(); }, repeats));
    }
    r->setHostCulling(false);
    const double cubeGen = gens[5].ms, cubeFrame = frames[5].ms;
    std::printf("  %-46s %9s %7s %9s %7s %6s %9s\n", "method", "maps ms", "/cube6", "frame ms", "/cube6", "draws", "faults/fr");
    for (size_t i = 0; i < rows.size(); ++i)
        std::printf("  %-46s %9.2f %7.2f %9.2f %7.2f %6u %9.0f\n", rows[i].name.c_str(), gens[i].ms, gens[i].ms / cubeGen,
                    frames[i].ms, frames[i].ms / cubeFrame, draws[i], frames[i].faults);

    // Hand-written GL, same run, same scene.
    HandWrittenGl hand(r->device(), r->scene(), n, m, w, h);
    if (!hand.ok()) { std::printf("  hand-written GL failed: %s\n", hand.error().c_str()); return; }
    const glm::mat4 vp = cam.projection(float(w) / h) * cam.view();
    const glm::mat4 reflector = r->scene().reflectorWorld(1.0f);
    auto handParaboloid = [&] { hand.generateParaboloid(basis); };
    auto handCube = [&] { hand.generateCube(basis); };
    auto handParaboloidFrame = [&] { hand.generateParaboloid(basis); hand.drawFrame(true, basis, vp, reflector, cam.position()); };
    auto handCubeFrame = [&] { hand.generateCube(basis); hand.drawFrame(false, basis, vp, reflector, cam.position()); };
    const uint32_t pairs = std::max(repeats, 5u) * 2 + 1;
    PairTiming pm = measureAlternated(*r, rows[0].gen, handParaboloid, pairs);
    PairTiming pf = measureAlternated(*r, [&] { rows[0].gen(); rows[0].frame(); }, handParaboloidFrame, pairs);
    PairTiming cm = measureAlternated(*r, rows[5].gen, handCube, pairs);
    PairTiming cf = measureAlternated(*r, [&] { rows[5].gen(); rows[5].frame(); }, handCubeFrame, pairs);
    std::printf("  hand-written GL vs fxrt (same work, alternated frame by frame, %u pairs):\n", pairs);
    std::printf("  %-46s %9s %9s %9s\n", "", "hand ms", "fxrt ms", "fxrt/hand");
    std::printf("  %-46s %9.2f %9.2f %9.3f\n", "paraboloid two-pass maps", pm.handMs, pm.fxrtMs, pm.ratio);
    std::printf("  %-46s %9.2f %9.2f %9.3f\n", "paraboloid frame (maps + scene + reflector)", pf.handMs, pf.fxrtMs, pf.ratio);
    std::printf("  %-46s %9.2f %9.2f %9.3f\n", "cube six-pass maps", cm.handMs, cm.fxrtMs, cm.ratio);
    std::printf("  %-46s %9.2f %9.2f %9.3f\n", "cube frame (maps + scene + reflector)", cf.handMs, cf.fxrtMs, cf.ratio);
    std::printf("  hand-written paraboloid two-pass / cube six-pass: %.3f\n", pm.handMs / cm.handMs);
    Diagnostics d = r->takeDiagnostics();
    for (const auto& x : d.items()) std::fprintf(stderr, "%s\n", formatGcc(x).c_str());
}

void useEnvironment(ShowcaseRenderer& r, MeshData mesh) {
    SampleScene s = r.scene();
    SceneObject o;
    o.mesh = 0;
    o.emissive = 1.0f;
    o.boundsRadius = 50.0f;
    s.meshes = {std::move(mesh), makeUvSphere({1.0f, 64, 32})};
    s.environment = {o};
    s.reflector.mesh = 1;
    r.setScene(s);
    r.setReflectorWorld(composeTransform(glm::vec3(0.0f), glm::vec3(0.3f, 1.0f, 0.2f), 0.9f, 1.0f));
}

void qualityTables(uint32_t n, uint32_t m, bool quick) {
    auto r = makeRenderer(n, m, true, 64, 64);
    if (!r) { std::printf("  (renderer failed)\n"); return; }
    r->setSphereMapViewAligned(false);
    const uint32_t pw = 1024, ph = 1024;
    std::printf("\n== quality: angular error against a direction-encoding environment (float maps, N=%u, M=%u, sphere %u;"
                " %ux%u probe directions, equal-area)\n", n, m, n, pw, ph);
    std::printf("  bounds: paraboloid rim texel 2/N = %.2f mrad, centre texel 4/N = %.2f mrad; cube centre texel 2/M = %.2f mrad\n",
                paraboloidRimTexelAngle(n) * 1e3, paraboloidCentreTexelAngle(n) * 1e3, cubeCentreTexelAngle(m) * 1e3);
    std::printf("  bands: centre |z| >= 0.9, rim |z| <= 0.05 in the paraboloid basis\n");
    struct Variant { const char* name; std::function<void()> gen; Method method; ParaboloidLookup lookup; };
    std::vector<Variant> variants = {
        {"paraboloid article (gen + border/max lookup)", [&] { r->generateParaboloid(ParaboloidGeneration::Seed); }, Method::Paraboloid, ParaboloidLookup::Seed},
        {"paraboloid plain gen + guard band + select", [&] { r->generateParaboloid(ParaboloidGeneration::Seamless); }, Method::Paraboloid, ParaboloidLookup::Seamless},
        {"paraboloid GS-subdivided + guard + select", [&] { r->generateParaboloid(ParaboloidGeneration::Subdivided); }, Method::Paraboloid, ParaboloidLookup::Seamless},
        {"paraboloid one-pass atlas", [&] { r->generateParaboloid(ParaboloidGeneration::Atlas); }, Method::Paraboloid, ParaboloidLookup::Atlas},
        {"cube six-pass", [&] { r->generateCube(CubeGeneration::SixPass); }, Method::Cube, ParaboloidLookup::Seed},
        {"sphere map", [&] { r->generateSphere(); }, Method::Sphere, ParaboloidLookup::Seed},
    };
    std::vector<std::pair<uint32_t, uint32_t>> sweep = {{16, 8}, {32, 16}, {64, 32}, {128, 64}, {256, 128}};
    if (quick) sweep = {{16, 8}, {256, 128}};
    for (auto [sl, st] : sweep) {
        useEnvironment(*r, makeDirectionSphere(50.0f, sl, st));
        std::printf("  -- environment tessellation %ux%u\n", sl, st);
        for (const Variant& v : variants) {
            v.gen();
            ProbeImage p = r->probe(v.method, v.lookup, ProbeKind::Error, pw, ph);
            if (p.rgba.empty()) { std::printf("  %-46s probe failed\n", v.name); continue; }
            ErrorReport e = errorReport(p.rgba, pw, ph);
            std::printf("  %-46s centre %s\n  %-46s rim    %s\n", v.name, formatStats(e.centre).c_str(), "", formatStats(e.rim).c_str());
        }
    }

    std::printf("\n== seam (N=%u): white environment 256x128, luminance within |z| < 0.002 of the front/back boundary;"
                " step = mean |dL| between adjacent probe rows (z step 1/1024) across the boundary vs 0.02 < |z| < 0.1, sky environment\n", n);
    std::printf("  %-46s %9s %9s %12s %12s\n", "lookup", "mean", "min", "step across", "step else");
    struct SeamVariant { const char* name; ParaboloidGeneration gen; ParaboloidLookup lookup; };
    std::vector<SeamVariant> seams = {
        {"article (border black + max)", ParaboloidGeneration::Seed, ParaboloidLookup::Seed},
        {"guard band + hemisphere select", ParaboloidGeneration::Seamless, ParaboloidLookup::Seamless},
        {"GS-subdivided + guard + select", ParaboloidGeneration::Subdivided, ParaboloidLookup::Seamless},
        {"one-pass atlas", ParaboloidGeneration::Atlas, ParaboloidLookup::Atlas},
    };
    for (const SeamVariant& s : seams) {
        useEnvironment(*r, makeUvSphere({50.0f, 256, 128, glm::vec4(1.0f), true}));
        r->generateParaboloid(s.gen);
        ProbeImage white = r->probe(Method::Paraboloid, s.lookup, ProbeKind::Luminance, 1024, 2048);
        useEnvironment(*r, makeSkySphere(50.0f, 256, 128));
        r->generateParaboloid(s.gen);
        ProbeImage sky = r->probe(Method::Paraboloid, s.lookup, ProbeKind::Luminance, 1024, 2048);
        if (white.rgba.empty() || sky.rgba.empty()) { std::printf("  %-46s probe failed\n", s.name); continue; }
        SeamReport w = seamReport(white.rgba, white.width, white.height);
        SeamReport k = seamReport(sky.rgba, sky.width, sky.height);
        std::printf("  %-46s %9.4f %9.4f %12.5f %12.5f\n", s.name, w.meanNearSeam, w.minNearSeam, k.stepAcrossSeam, k.stepElsewhere);
    }
    Diagnostics d = r->takeDiagnostics();
    for (const auto& x : d.items()) std::fprintf(stderr, "%s\n", formatGcc(x).c_str());
}

}  // namespace

int main(int argc, char** argv) {
    bool quick = false;
    uint32_t repeats = 7;
    for (int i = 1; i < argc; ++i) {
        if (!std::strcmp(argv[i], "--quick")) { quick = true; repeats = 3; }
        else if (!std::strcmp(argv[i], "--frames") && i + 1 < argc) repeats = uint32_t(std::max(1, std::atoi(argv[++i])));
        else { std::fprintf(stderr, "usage: paraboloid_bench [--quick] [--frames K]\n"); return 2; }
    }
    // Pinned conditions: cold shader compiles, fixed rasterizer threads, no malloc
    // trimming/mmap churn (glibc's defaults make llvmpipe page-fault heavily).
    setenv("MESA_SHADER_CACHE_DISABLE", "true", 0);
    setenv("LP_NUM_THREADS", "2", 0);
    mallopt(M_MMAP_THRESHOLD, 256 << 20);
    mallopt(M_TRIM_THRESHOLD, 512 << 20);
    mallopt(M_TOP_PAD, 64 << 20);
    std::printf("paraboloid_bench: MESA_SHADER_CACHE_DISABLE=%s LP_NUM_THREADS=%s, mallopt M_MMAP_THRESHOLD=256MiB "
                "M_TRIM_THRESHOLD=512MiB M_TOP_PAD=64MiB; times are medians of %u after one warm-up; ratios from this run\n",
                getenv("MESA_SHADER_CACHE_DISABLE"), getenv("LP_NUM_THREADS"), repeats);
    std::printf("sampling density (max/min texel solid angle): paraboloid %.3f:1 (N=512), cube %.3f:1 (M=256)\n",
                paraboloidDensityRatio(512), cubeDensityRatio(256));

    speedTable(512, 256, "equal worst-case angular resolution (N = 2M)", repeats);
    if (!quick) speedTable(444, 256, "equal texel count (2N^2 ~ 6M^2)", repeats);
    qualityTables(512, 256, quick);
    return 0;
}
