#include "fxrt/gl/program_warmup.h"

#include <fmt/format.h>

#include <chrono>
#include <set>

#include "fxrt/gl/device.h"
#include "fxrt/gl/host_target.h"
#include "fxrt/gl/mesh.h"
#include "fxrt/gl/technique.h"

namespace fxrt::gl {
namespace {

double millisecondsSince(std::chrono::steady_clock::time_point start) {
    return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
}

// Draws every geometry pass whose program is new once with the standard mesh streams
// (Device::bufferQuad has the streams, component counts and index type of the built-in
// meshes), squeezed into one pixel: the viewport is not part of a driver's shader variant,
// the states and formats are.
class WarmupHost final : public ScriptHost {
public:
    WarmupHost(Device& device, const std::set<const Pass*>& fresh, uint32_t& drawn)
        : m_device(device), m_fresh(fresh), m_drawn(drawn) {}
    bool drawGeometry(Pass& pass) override {
        if (!m_fresh.count(&pass)) return true;  // the render context has its program already
        m_device.state().setViewport(0, 0, 1, 1);
        const bool ok = pass.draw(m_device.bufferQuad());
        if (ok) ++m_drawn;
        return ok;
    }

private:
    Device& m_device;
    const std::set<const Pass*>& m_fresh;
    uint32_t& m_drawn;
};

}  // namespace

PreparedPrograms::PreparedPrograms(const Device& worker, std::vector<std::pair<std::string, uint32_t>> programs)
    : m_gl(worker.functions()), m_programs(std::move(programs)) {}

PreparedPrograms::~PreparedPrograms() {
    // Programs belong to the share group: whichever of its contexts is current deletes them.
    for (const auto& entry : m_programs) m_gl.DeleteProgram(entry.second);
}

std::vector<std::pair<std::string, uint32_t>> PreparedPrograms::take() { return std::exchange(m_programs, {}); }

WarmupResult warmUpPrograms(Device& worker, const CompiledEffect& compiled, const WarmupOptions& options) {
    WarmupResult result;
    auto start = std::chrono::steady_clock::now();
    EffectOptions effectOptions = options.effect;
    effectOptions.shareLinkedPrograms = true;  // the effect's passes with the same program link it once
    std::set<std::string> skipped;
    effectOptions.skipProgram = [&](const std::string& key) {
        if (!options.alreadyOnRenderContext || !options.alreadyOnRenderContext(key)) return false;
        skipped.insert(key);
        return true;
    };
    EffectResult created = Effect::create(worker, compiled, effectOptions);
    result.linkMilliseconds = millisecondsSince(start);
    result.programsLinked = created.programsLinked;
    result.programsSkipped = uint32_t(skipped.size());
    if (!created.effect) {
        result.diagnostics.append(created.diagnostics);
        result.diagnostics.error({compiled.desc.path, 0, 0}, "warm-up: the GL runtime could not build the effect on the worker");
        return result;
    }
    Effect& effect = *created.effect;
    // A pass the compiler made runnable whose program neither linked here nor is the render
    // context's: it would not link there either.
    std::set<const Pass*> fresh;
    bool failed = false;
    for (uint32_t t = 0; t < effect.techniqueCount() && t < compiled.techniques.size(); ++t) {
        Technique& tech = effect.technique(t);
        if (!compiled.techniques[t].runnable) continue;
        for (uint32_t p = 0; p < tech.passCount(); ++p) {
            Pass& pass = tech.pass(p);
            if (!pass.compiled().runnable || pass.compiled().shaders.empty()) continue;
            if (pass.runnable()) fresh.insert(&pass);
            else if (!skipped.count(pass.programKey())) failed = true;
        }
    }
    // Link errors are the build's errors; texture warnings and the like stay warnings.
    for (const Diagnostic& d : created.diagnostics.items())
        if (d.severity != Severity::Error || failed) result.diagnostics.add(d);
    if (failed) {
        result.diagnostics.error({compiled.desc.path, 0, 0},
                                 "warm-up: a pass did not compile or link on the reload worker; still drawing the last good effect");
        return result;
    }

    // One frame of each technique with new programs, into a 4x4 target (formats as HostTarget).
    start = std::chrono::steady_clock::now();
    if (!fresh.empty() && options.draw) {
        HostTarget target = HostTarget::create(worker, 4, 4);
        FrameContext frame;
        frame.target = &target;
        frame.viewportSize = options.viewport;  // render targets at a real frame's sizes
        WarmupHost host(worker, fresh, result.passesDrawn);
        for (uint32_t t = 0; t < effect.techniqueCount(); ++t) {
            Technique& tech = effect.technique(t);
            bool any = false;
            for (uint32_t p = 0; p < tech.passCount(); ++p) any = any || fresh.count(&tech.pass(p));
            if (any) tech.run(frame, host);  // a pass it cannot draw here is drawn cold on the render thread
        }
        effect.takeDiagnostics();  // problems of the warm-up frame are the render thread's to find
        worker.state().useProgram(0);
        worker.state().bindVertexArray(0);
        worker.state().bindDrawFramebuffer(0);
    }
    worker.functions().Finish();  // the render context sees finished objects
    result.drawMilliseconds = millisecondsSince(start);
    result.programs = std::make_shared<PreparedPrograms>(worker, effect.releaseLinkedPrograms());
    return result;
}

std::vector<std::shared_ptr<Object>> adoptPreparedPrograms(Device& render, PreparedPrograms& programs) {
    std::vector<std::shared_ptr<Object>> held;
    for (auto& [key, name] : programs.take()) {
        auto program = std::make_shared<Object>(render, ObjectKind::Program, name);
        if (render.sharedProgram(key)) continue;  // the render context has one already: this one goes
        render.shareProgram(key, program);
        held.push_back(std::move(program));
    }
    return held;
}

}  // namespace fxrt::gl
