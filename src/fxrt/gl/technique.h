// fxrt gl: a technique: its passes by index and by name (names resolved at load), and
// run(), which draws a whole frame of it the way an FX Composer / SAS host does.
//
// run() follows the technique's Script (model ScriptStep: targets, clears, Pass=, loops,
// ScriptExternal) or, without one, runs the passes in order. Each pass draws what its own
// Script says: the host's geometry (ScriptHost::drawGeometry), the device's full-screen quad
// (Draw=Buffer) or nothing. Targets a pass names stay in force for the passes after it, as
// they do on a SAS host.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "fxrt/gl/pass.h"

namespace fxrt::gl {

// Where a frame's drawing lands: a framebuffer and its size.
struct DrawTarget {
    uint32_t framebuffer = 0;
    uint32_t width = 0, height = 0;
};

// What a technique asks of the host that draws it.
class ScriptHost {
public:
    virtual ~ScriptHost() = default;
    // Draw=Geometry (and every pass of an effect without Scripts): draw the host's meshes
    // with `pass`, which is applied (its program, states and target are bound).
    virtual bool drawGeometry(Pass& pass) = 0;
    // ScriptExternal=color: draw the scene this effect post-processes into `target` (bound,
    // with its viewport). The default draws nothing (the target keeps what it had).
    virtual bool drawScene(const DrawTarget& target) {
        (void)target;
        return true;
    }
};

// How well a technique draws a picture of its own on a host's mesh, for a host that must pick
// one the effect does not name (fxrt render without -t). Each field is a reason a previewing
// host would rather draw another technique.
struct PreviewFit {
    bool writesColour = true;  // false: every pass masks colour off (a shadow-map or depth pre-pass)
    bool layered = false;      // a pass picks the target layer: a cube-map capture (CompiledPass::layered)
    // Vertex inputs of the passes that draw the mesh that it has no data for (Pass::inputsWithoutData).
    std::vector<std::string> inputsWithoutData;
    // Higher is better: colour matters most, then drawing on screen, then the mesh's data.
    int score() const { return (writesColour ? 4 : 0) + (layered ? 0 : 2) + (inputsWithoutData.empty() ? 1 : 0); }
    // "renders into a cube map or array layers; reads REFERENCE0, which the mesh lacks" ("" when perfect).
    std::string reasons() const;
};

class Technique {
public:
    const std::string& name() const { return m_desc->name; }
    const TechniqueDesc& desc() const { return *m_desc; }
    // Every pass linked and the compiler marked it runnable.
    bool runnable() const;
    // A full-screen-quad pass samples a sampler with no texture: a SpriteBatch post-process
    // effect, whose host binds the frame drawn before there (Effect::setTexturelessSamplerImage).
    bool readsSceneThroughTexturelessSamplers() const;
    // False when the effect was compiled without this technique (CompileOptions::techniques):
    // not an error in the file; compile again with it requested to draw it.
    bool compiled() const { return m_compiled; }
    uint32_t passCount() const { return uint32_t(m_passes.size()); }
    Pass& pass(uint32_t index) { return m_passes[index]; }
    const Pass& pass(uint32_t index) const { return m_passes[index]; }
    // nullptr when there is no pass of that name.
    Pass* findPass(std::string_view name);
    PreviewFit previewFit(const Mesh& mesh) const;
    // Draws one frame of the technique (see the header comment). False when a pass could
    // not be applied or drawn; the reasons are in the Effect's diagnostics.
    bool run(const FrameContext& frame, ScriptHost& host);

    Technique(Technique&&) noexcept = default;
    Technique& operator=(Technique&&) noexcept = default;

private:
    friend class Effect;
    Technique() = default;
    const TechniqueDesc* m_desc = nullptr;
    bool m_compiledRunnable = true;
    bool m_compiled = true;
    std::vector<Pass> m_passes;
};

}  // namespace fxrt::gl
