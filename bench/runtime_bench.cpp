// runtime_bench: fxrt's per-draw overhead against hand-written GL, in the same run.
//
//   fxrt_runtime_bench [--benchmark_...]
//
// A frame draws 200 objects (one mesh, a different WORLD per draw) with one pass:
//   BM_FxrtFrame      pass.apply(frame) once, then per object frame.world = W,
//                     effect.bindSemantics(frame), pass.draw(mesh)
//   BM_HandWrittenGl  the same program, buffers and state set by hand through the same
//                     GL function table (glm math, glNamedBufferSubData, glDrawElements)
// Both finish the frame (glFinish), so times are whole frames. Counters per frame: GL calls
// (the function table's count), state calls the cache issued / skipped (fxrt; a frame that
// repeats the previous one must issue 0), page faults. Conditions pinned before the context
// exists: MESA_SHADER_CACHE_DISABLE=true, LP_NUM_THREADS (default 2), mallopt thresholds.
#include <benchmark/benchmark.h>
#include <malloc.h>
#include <sys/resource.h>

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <cstring>
#include <memory>

#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/type_ptr.hpp>

#include "fxrt/compile/compiler.h"
#include "fxrt/context/graphics_context.h"
#include "fxrt/gl/device.h"
#include "fxrt/gl/effect.h"
#include "fxrt/gl/host_target.h"
#include "fxrt/gl/mesh.h"
#include "fxrt/model/semantics.h"
#include "fxrt/scene/primitives.h"

using namespace fxrt;

namespace {

constexpr uint32_t kObjects = 200;
constexpr uint32_t kSize = 256;

const char* kHlsl = R"(
float4x4 WorldViewProjection : WORLDVIEWPROJECTION;
float4x4 World : WORLD;
float4 Tint = {0.8, 0.7, 0.6, 1.0};
struct VSOut { float4 pos : POSITION; float3 normal : TEXCOORD0; };
VSOut VS(float4 pos : POSITION, float3 normal : NORMAL) {
    VSOut o; o.pos = mul(pos, WorldViewProjection); o.normal = mul(normal, (float3x3)World); return o;
}
float4 PS(float3 normal : TEXCOORD0) : COLOR { return Tint * saturate(dot(normalize(normal), float3(0.3, 0.8, 0.5))); }
)";

ValueType matrix4() { ValueType t; t.rows = 4; t.columns = 4; return t; }
ValueType vec4() { ValueType t; t.columns = 4; return t; }

EffectDesc benchEffect() {
    EffectDesc d;
    d.path = "runtime_bench.fx";
    d.hlsl.text = kHlsl;
    d.hlsl.files = {d.path};
    d.parameters.push_back({"WorldViewProjection", matrix4(), "WORLDVIEWPROJECTION", {}, std::nullopt, false, "", {}});
    d.parameters.push_back({"World", matrix4(), "WORLD", {}, std::nullopt, false, "", {}});
    d.parameters.push_back({"Tint", vec4(), "", {}, Value{vec4(), {0.8, 0.7, 0.6, 1.0}, {}}, false, "", {}});
    TechniqueDesc t;
    t.name = "Lit";
    PassDesc p;
    p.name = "P";
    p.shaders.push_back({ShaderStage::Vertex, ShaderSourceKind::Hlsl, "VS", "vs_3_0", parseShaderProfile("vs_3_0"), {}, {}});
    p.shaders.push_back({ShaderStage::Pixel, ShaderSourceKind::Hlsl, "PS", "ps_3_0", parseShaderProfile("ps_3_0"), {}, {}});
    p.renderState.cullMode = CullMode::CCW;  // D3D's default: fxrt's meshes are wound as D3D content
    t.passes.push_back(p);
    d.techniques.push_back(t);
    return d;
}

long pageFaults() {
    rusage u{};
    getrusage(RUSAGE_SELF, &u);
    return u.ru_minflt + u.ru_majflt;
}

struct World {
    std::unique_ptr<GraphicsContext> context;
    std::unique_ptr<gl::Device> device;
    std::unique_ptr<gl::Effect> effect;
    std::unique_ptr<gl::HostTarget> target;
    std::unique_ptr<gl::Mesh> mesh;
    std::vector<glm::mat4> worlds;
    glm::mat4 view{1}, projection{1};
    std::string error;

    World() {
        setenv("MESA_SHADER_CACHE_DISABLE", "true", 1);
        setenv("LP_NUM_THREADS", getenv("LP_NUM_THREADS") ? getenv("LP_NUM_THREADS") : "2", 1);
        mallopt(M_MMAP_THRESHOLD, 256 << 20);
        mallopt(M_TRIM_THRESHOLD, 512 << 20);
        auto c = createHeadlessContext(ContextKind::OSMesa, kSize, kSize);
        if (!c.context) { error = "no OSMesa context"; return; }
        context = std::move(c.context);
        auto d = gl::Device::create([this](const char* n) { return context->getProcAddress(n); });
        if (!d.device) { error = "no GL device"; return; }
        device = std::move(d.device);
        CompileResult compiled = compileEffect(benchEffect());
        if (!compiled.effect || compiled.diagnostics.hasErrors()) {
            error = "compile failed";
            for (const auto& i : compiled.diagnostics.items()) error += "\n" + formatGcc(i);
            return;
        }
        auto e = gl::Effect::create(*device, *compiled.effect);
        if (!e.effect || e.diagnostics.hasErrors()) { error = "effect failed"; return; }
        effect = std::move(e.effect);
        target = std::make_unique<gl::HostTarget>(gl::HostTarget::create(*device, kSize, kSize));
        SphereOptions sphere;
        sphere.slices = 24;
        sphere.stacks = 12;
        mesh = std::make_unique<gl::Mesh>(gl::Mesh::create(*device, makeUvSphere(sphere)));
        for (uint32_t i = 0; i < kObjects; ++i) {
            const float a = float(i) * 0.7f, r = 2.0f + float(i % 10) * 0.4f;
            worlds.push_back(glm::translate(glm::mat4(1), glm::vec3(std::cos(a) * r, float(i % 7) - 3.0f, std::sin(a) * r)) *
                             glm::scale(glm::mat4(1), glm::vec3(0.3f)));
        }
        view = glm::lookAt(glm::vec3(0, 4, 12), glm::vec3(0), glm::vec3(0, 1, 0));
        projection = glm::perspectiveRH_ZO(glm::radians(60.0f), 1.0f, 0.1f, 100.0f);
    }
};

World& world() {
    static World w;
    return w;
}

void clearTarget(World& w) {
    w.target->clear({0, 0, 0, 1});
}

void fxrtFrame(World& w) {
    gl::Pass& pass = w.effect->technique(0).pass(0);
    gl::FrameContext frame;
    frame.view = w.view;
    frame.projection = w.projection;
    frame.target = w.target.get();
    clearTarget(w);
    pass.apply(frame);
    for (const glm::mat4& m : w.worlds) {
        frame.world = m;
        w.effect->bindSemantics(frame);
        pass.draw(*w.mesh);
    }
    w.device->functions().Finish();
}

// What a careful hand-written renderer does for the same frame: state once, then per draw
// the two matrices into the uniform buffer and the draw.
struct HandState {
    gl::Object ubo, vao;
    uint32_t program = 0, uboSize = 0, binding = 0;
    uint32_t wvpOffset = 0, worldOffset = 0, tintOffset = 0;
    uint32_t indexCount = 0;
};

HandState& handState(World& w) {
    static HandState h;
    if (h.program) return h;
    const gl::Functions& gl = w.device->functions();
    const CompiledEffect& ce = w.effect->compiled();
    h.program = w.effect->technique(0).pass(0).program();
    const ParameterBlockLayout& block = ce.blocks.at(0);
    h.uboSize = block.size;
    h.binding = block.binding;
    for (const auto& m : block.members) {
        if (m.name == "WorldViewProjection") h.wvpOffset = m.offset;
        if (m.name == "World") h.worldOffset = m.offset;
        if (m.name == "Tint") h.tintOffset = m.offset;
    }
    h.ubo = w.device->createBuffer();
    gl.NamedBufferData(h.ubo.name(), h.uboSize, nullptr, GL_DYNAMIC_DRAW);
    const float tint[4] = {0.8f, 0.7f, 0.6f, 1.0f};
    gl.NamedBufferSubData(h.ubo.name(), h.tintOffset, 16, tint);
    h.vao = w.device->createVertexArray();
    uint32_t binding = 0;
    for (const auto& in : ce.techniques[0].passes[0].vertexInputs)
        for (const auto& s : w.mesh->streams())
            if (s.semantic == streamSemantic(in.semantic)) {
                gl.VertexArrayVertexBuffer(h.vao.name(), binding, s.buffer.name(), 0, GLsizei(s.components * 4));
                gl.VertexArrayAttribFormat(h.vao.name(), in.location, GLint(s.components), GL_FLOAT, GL_FALSE, 0);
                gl.VertexArrayAttribBinding(h.vao.name(), in.location, binding++);
                gl.EnableVertexArrayAttrib(h.vao.name(), in.location);
            }
    gl.VertexArrayElementBuffer(h.vao.name(), w.mesh->indexBuffer());
    h.indexCount = w.mesh->indexCount();
    return h;
}

// The block is row_major: each HLSL matrix is stored transposed from GLM's memory. Both
// matrices are adjacent in the block, so a careful renderer uploads them in one call.
void uploadMatrices(const gl::Functions& gl, const HandState& h, const glm::mat4& vp, const glm::mat4& m) {
    const glm::mat4 wvp = glm::transpose(vp * m), world = glm::transpose(m);
    if (h.worldOffset == h.wvpOffset + 64) {
        glm::mat4 both[2] = {wvp, world};
        gl.NamedBufferSubData(h.ubo.name(), h.wvpOffset, 128, both);
    } else if (h.wvpOffset == h.worldOffset + 64) {
        glm::mat4 both[2] = {world, wvp};
        gl.NamedBufferSubData(h.ubo.name(), h.worldOffset, 128, both);
    } else {
        gl.NamedBufferSubData(h.ubo.name(), h.wvpOffset, 64, glm::value_ptr(wvp));
        gl.NamedBufferSubData(h.ubo.name(), h.worldOffset, 64, glm::value_ptr(world));
    }
}

// The hand-written frame's state and draws, issued identically by handFrame() and the
// submit-only benchmark so both measure the same GL work.
void issueHandDraws(const gl::Functions& gl, World& w, HandState& h) {
    gl.BindFramebuffer(GL_DRAW_FRAMEBUFFER, w.target->framebuffer());
    gl.Viewport(0, 0, kSize, kSize);
    gl.Enable(GL_DEPTH_TEST);
    gl.DepthFunc(GL_LEQUAL);
    gl.Enable(GL_CULL_FACE);
    gl.CullFace(GL_FRONT);
    gl.UseProgram(h.program);
    gl.BindBufferBase(GL_UNIFORM_BUFFER, h.binding, h.ubo.name());
    gl.BindVertexArray(h.vao.name());
    const glm::mat4 vp = w.projection * w.view;
    for (const glm::mat4& m : w.worlds) {
        uploadMatrices(gl, h, vp, m);
        gl.DrawElements(GL_TRIANGLES, GLsizei(h.indexCount), GL_UNSIGNED_INT, nullptr);
    }
}

void handFrame(World& w, HandState& h) {
    const gl::Functions& gl = w.device->functions();
    const float color[4] = {0, 0, 0, 1};
    gl.ClearNamedFramebufferfv(w.target->framebuffer(), GL_COLOR, 0, color);
    gl.ClearNamedFramebufferfi(w.target->framebuffer(), GL_DEPTH_STENCIL, 0, 1.0f, 0);
    issueHandDraws(gl, w, h);
    gl.Finish();
}

void BM_FxrtFrame(benchmark::State& state) {
    World& w = world();
    if (!w.error.empty()) { state.SkipWithError(w.error.c_str()); return; }
    w.device->state().invalidate();  // the hand-written benchmark may have run before
    fxrtFrame(w);  // warm-up: llvmpipe compiles shader variants on the first draw
    const uint64_t calls0 = w.device->functions().calls();
    const uint64_t issued0 = w.device->state().callsIssued(), skipped0 = w.device->state().callsSkipped();
    const long faults0 = pageFaults();
    for (auto _ : state) fxrtFrame(w);
    const double n = double(state.iterations());
    state.counters["gl_calls_per_frame"] = double(w.device->functions().calls() - calls0) / n;
    state.counters["state_calls_issued_per_frame"] = double(w.device->state().callsIssued() - issued0) / n;
    state.counters["state_calls_skipped_per_frame"] = double(w.device->state().callsSkipped() - skipped0) / n;
    state.counters["page_faults_per_frame"] = double(pageFaults() - faults0) / n;
    state.counters["draws"] = kObjects;
    state.SetLabel(w.context->renderer());
}

void BM_HandWrittenGl(benchmark::State& state) {
    World& w = world();
    if (!w.error.empty()) { state.SkipWithError(w.error.c_str()); return; }
    HandState& h = handState(w);
    handFrame(w, h);
    const uint64_t calls0 = w.device->functions().calls();
    const long faults0 = pageFaults();
    for (auto _ : state) handFrame(w, h);
    const double n = double(state.iterations());
    state.counters["gl_calls_per_frame"] = double(w.device->functions().calls() - calls0) / n;
    state.counters["page_faults_per_frame"] = double(pageFaults() - faults0) / n;
    state.counters["draws"] = kObjects;
    w.device->state().invalidate();  // foreign GL calls: the cache must forget
}

// The same two frames without glFinish: CPU submission cost only (the GPU work is still
// done, outside the timed region, so queues do not grow).
void BM_FxrtSubmitOnly(benchmark::State& state) {
    World& w = world();
    if (!w.error.empty()) { state.SkipWithError(w.error.c_str()); return; }
    w.device->state().invalidate();
    gl::Pass& pass = w.effect->technique(0).pass(0);
    gl::FrameContext frame;
    frame.view = w.view;
    frame.projection = w.projection;
    frame.target = w.target.get();
    for (auto _ : state) {
        pass.apply(frame);
        for (const glm::mat4& m : w.worlds) {
            frame.world = m;
            w.effect->bindSemantics(frame);
            pass.draw(*w.mesh);
        }
        state.PauseTiming();
        w.device->functions().Finish();
        state.ResumeTiming();
    }
}

void BM_HandWrittenSubmitOnly(benchmark::State& state) {
    World& w = world();
    if (!w.error.empty()) { state.SkipWithError(w.error.c_str()); return; }
    HandState& h = handState(w);
    const gl::Functions& gl = w.device->functions();
    for (auto _ : state) {
        issueHandDraws(gl, w, h);
        state.PauseTiming();
        gl.Finish();
        state.ResumeTiming();
    }
    w.device->state().invalidate();
}

// Both frames alternately in one loop, so load from other processes hits both alike (the
// machine is shared): the ratio counter is the figure to quote.
void BM_InterleavedRatio(benchmark::State& state) {
    World& w = world();
    if (!w.error.empty()) { state.SkipWithError(w.error.c_str()); return; }
    HandState& h = handState(w);
    std::vector<double> hand, fxrt;
    for (auto _ : state) {
        auto t0 = std::chrono::steady_clock::now();
        handFrame(w, h);
        w.device->state().invalidate();
        auto t1 = std::chrono::steady_clock::now();
        fxrtFrame(w);
        auto t2 = std::chrono::steady_clock::now();
        hand.push_back(std::chrono::duration<double, std::milli>(t1 - t0).count());
        fxrt.push_back(std::chrono::duration<double, std::milli>(t2 - t1).count());
    }
    std::sort(hand.begin(), hand.end());
    std::sort(fxrt.begin(), fxrt.end());
    const double hm = hand[hand.size() / 2], fm = fxrt[fxrt.size() / 2];
    state.counters["hand_ms_median"] = hm;
    state.counters["fxrt_ms_median"] = fm;
    state.counters["fxrt_over_hand"] = fm / hm;
}

}  // namespace

BENCHMARK(BM_InterleavedRatio)->Unit(benchmark::kMillisecond)->UseRealTime()->MinTime(4.0);
BENCHMARK(BM_HandWrittenGl)->Unit(benchmark::kMillisecond)->UseRealTime()->MinTime(2.0);
BENCHMARK(BM_FxrtFrame)->Unit(benchmark::kMillisecond)->UseRealTime()->MinTime(2.0);
BENCHMARK(BM_HandWrittenSubmitOnly)->Unit(benchmark::kMicrosecond)->UseRealTime()->MinTime(1.0);
BENCHMARK(BM_FxrtSubmitOnly)->Unit(benchmark::kMicrosecond)->UseRealTime()->MinTime(1.0);
BENCHMARK_MAIN();
