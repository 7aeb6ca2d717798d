#include "fxrt/gl/technique.h"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>

#include "fxrt/gl/effect_impl.h"
#include "fxrt/gl/host_target.h"
#include "fxrt/gl/mesh.h"

namespace fxrt::gl {

bool Technique::runnable() const {
    if (!m_compiledRunnable || m_passes.empty()) return false;
    for (const auto& p : m_passes)
        if (!p.runnable()) return false;
    return true;
}

std::string PreviewFit::reasons() const {
    std::vector<std::string> parts;
    if (!writesColour) parts.push_back("writes no colour");
    if (layered) parts.push_back("renders into the layers of a cube map or texture array");
    if (!inputsWithoutData.empty())
        parts.push_back(fmt::format("reads {}, which the mesh lacks", fmt::join(inputsWithoutData, ", ")));
    return fmt::format("{}", fmt::join(parts, "; "));
}

bool Technique::readsSceneThroughTexturelessSamplers() const {
    return std::any_of(m_passes.begin(), m_passes.end(),
                       [](const Pass& p) { return p.runnable() && p.drawsHostQuad() && p.samplesWithoutTexture(); });
}

PreviewFit Technique::previewFit(const Mesh& mesh) const {
    PreviewFit fit;
    fit.writesColour = std::any_of(m_passes.begin(), m_passes.end(), [](const Pass& p) {
        return p.desc().renderState.colorWriteMask.value_or(0xF) != 0;
    });
    for (const Pass& pass : m_passes) {
        fit.layered = fit.layered || pass.compiled().layered;
        const bool drawsTheMesh =
            pass.desc().draw == PassDraw::Geometry && pass.compiled().screenSpace == CompiledPass::ScreenSpace::No;
        if (!drawsTheMesh) continue;
        for (std::string& semantic : pass.inputsWithoutData(mesh))
            if (std::find(fit.inputsWithoutData.begin(), fit.inputsWithoutData.end(), semantic) == fit.inputsWithoutData.end())
                fit.inputsWithoutData.push_back(std::move(semantic));
    }
    return fit;
}

Pass* Technique::findPass(std::string_view name) {
    for (auto& p : m_passes)
        if (p.name() == name) return &p;
    return nullptr;
}

namespace {

// Applies `pass` into the current targets and draws what its Script says.
bool runPass(Pass& pass, Device& device, const FrameContext& frame, const PassTargets* current, ScriptHost& host) {
    if (!pass.apply(frame, current)) return false;
    // An integer texture coordinate on the host's quad is a texel of the target drawn.
    const bool texels = pass.readsIntegerTexcoords();
    const glm::uvec2 viewport = frameViewport(frame, device);  // what VIEWPORTPIXELSIZE says
    auto clipQuad = [&]() -> const Mesh& {
        return texels ? device.texelQuad(pass.targetSize(), false, viewport) : device.bufferQuad();
    };
    switch (pass.desc().draw) {
        case PassDraw::Geometry:
            // A vertex shader that transforms nothing is drawn what a post-processing host
            // draws, whatever the scene (CompiledPass::screenSpace).
            switch (pass.compiled().screenSpace) {
                case CompiledPass::ScreenSpace::ClipSpace: return pass.draw(texels ? clipQuad() : pass.screenQuad());
                case CompiledPass::ScreenSpace::Pixels:
                    return pass.draw(texels ? device.texelQuad(pass.targetSize(), true, viewport)
                                            : device.pixelQuad(viewport.x, viewport.y));
                case CompiledPass::ScreenSpace::FromVertexId: return pass.drawVertexIdQuad();
                case CompiledPass::ScreenSpace::No: break;
            }
            return host.drawGeometry(pass);
        case PassDraw::Buffer: return pass.draw(clipQuad());
        case PassDraw::Nothing: return true;
    }
    return true;
}

}  // namespace

bool Technique::run(const FrameContext& frame, ScriptHost& host) {
    if (m_passes.empty()) return false;
    Effect& effect = *m_passes[0].m_effect;
    Device& device = effect.device();
    bool ok = true;
    if (m_desc->script.empty()) {
        for (Pass& pass : m_passes) ok = runPass(pass, device, frame, nullptr, host) && ok;
        return ok;
    }

    PassTargets current;  // the targets in force; none: the host's
    struct Loop {
        size_t begin;  // the step after LoopByCount
        uint32_t index, count;
    };
    std::vector<Loop> loops;
    const std::vector<ScriptStep>& steps = m_desc->script;
    Effect::Impl& impl = *effect.m_impl;
    auto bindCurrent = [&](GLuint& fbo, glm::uvec2& size) {
        return impl.bindTargets(device, frame, &current, effect.m_diagnostics,
                                fmt::format("technique '{}' Script", name()), fbo, size);
    };
    // Nested loops multiply: a hostile or mistaken Script must not hang the host.
    constexpr uint64_t kMaxStepsPerFrame = 1u << 16;
    uint64_t executed = 0;
    for (size_t i = 0; i < steps.size(); ++i) {
        const ScriptStep& step = steps[i];
        if (++executed > kMaxStepsPerFrame) {
            reportOnce(effect.m_diagnostics, Severity::Error, step.location,
                       fmt::format("technique '{}' Script runs more than {} steps in one frame (nested loops?); the frame "
                                   "stops there",
                                   name(), kMaxStepsPerFrame));
            return false;
        }
        switch (step.op) {
            case ScriptStep::Op::ColorTarget:
                if (!step.target) {
                    if (step.slot < current.colorTargets.size()) current.colorTargets.resize(step.slot);
                } else {
                    if (current.colorTargets.size() <= step.slot) current.colorTargets.resize(step.slot + 1);
                    current.colorTargets[step.slot] = *step.target;
                }
                break;
            case ScriptStep::Op::DepthTarget: current.depthTarget = step.target; break;
            case ScriptStep::Op::Clear: {
                // Viewport-sized targets exist once a pass has sized them: size them here too.
                const glm::uvec2 viewport = frame.viewportSize.x && frame.viewportSize.y
                                                ? frame.viewportSize
                                                : (frame.target ? glm::uvec2(frame.target->width(), frame.target->height())
                                                                : glm::uvec2(device.defaultFramebufferWidth(),
                                                                             device.defaultFramebufferHeight()));
                if (std::string error; !impl.sizeRenderTargets(device, effect.desc(), viewport, error)) {
                    reportOnce(effect.m_diagnostics, Severity::Error, step.location, error);
                    return false;
                }
                GLuint fbo = 0;
                glm::uvec2 size{0, 0};
                if (!bindCurrent(fbo, size)) return false;
                impl.clear(device, fbo, current.colorTargets.size(), step.clearColor, step.clearDepth, step.clearStencil);
                break;
            }
            case ScriptStep::Op::RunPass: {
                Pass& pass = m_passes[step.pass];
                ok = runPass(pass, device, frame, &current, host) && ok;
                // Targets a pass names stay in force after it (SAS hosts keep the device's).
                if (const PassTargets* own = pass.ownTargets()) {
                    current.colorTargets = own->colorTargets;
                    current.depthTarget = own->depthTarget;
                }
                break;
            }
            case ScriptStep::Op::LoopByCount: {
                uint32_t count = step.count;
                if (step.parameter != kNoIndex)
                    if (auto v = effect.get({step.parameter, effect.desc().parameters[step.parameter].type}); v && !v->numbers.empty())
                        count = uint32_t(std::clamp(v->numbers[0], 0.0, 4096.0));
                if (count == 0) {
                    // Skip to the matching LoopEnd.
                    uint32_t depth = 1;
                    while (depth && ++i < steps.size()) {
                        if (steps[i].op == ScriptStep::Op::LoopByCount) ++depth;
                        else if (steps[i].op == ScriptStep::Op::LoopEnd) --depth;
                    }
                    break;
                }
                loops.push_back({i + 1, 0, count});
                break;
            }
            case ScriptStep::Op::LoopGetIndex:
                if (!loops.empty()) {
                    const ParameterDesc& p = effect.desc().parameters[step.parameter];
                    const ParameterHandle h{step.parameter, p.type};
                    if (p.type.base == BaseType::Float || p.type.base == BaseType::Half) effect.set(h, float(loops.back().index));
                    else effect.set(h, int32_t(loops.back().index));
                }
                break;
            case ScriptStep::Op::LoopEnd:
                if (!loops.empty()) {
                    Loop& loop = loops.back();
                    if (++loop.index < loop.count) i = loop.begin - 1;
                    else loops.pop_back();
                }
                break;
            case ScriptStep::Op::DrawScene: {
                GLuint fbo = 0;
                glm::uvec2 size{0, 0};
                if (!bindCurrent(fbo, size)) return false;
                ok = host.drawScene({fbo, size.x, size.y}) && ok;
                break;
            }
        }
    }
    return ok;
}

}  // namespace fxrt::gl
