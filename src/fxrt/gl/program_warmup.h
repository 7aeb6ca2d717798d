// fxrt gl: hot-reload warm-up — link a new effect's programs on a worker's shared context and
// draw with them once there, before the render thread swaps the effect in.
//
// warmUpPrograms() runs on the worker thread with the worker's own Device (a context in the
// render context's share group, current on that thread). It creates the effect there exactly
// as the render thread will (gl::Effect::create: same GLSL, same bindings, same program keys,
// the file textures and render targets in their real formats and sizes), links every program
// the render context does not have yet (`alreadyOnRenderContext`), and runs each technique's
// Script once into a 4x4 target with a 1x1 viewport, with the same pass states, vertex format
// (the standard mesh streams) and target formats as a real frame, then glFinish: whatever a
// driver defers to the first draw (llvmpipe: JIT of the state-keyed shader variant) happens
// on the worker. Every GL call goes to the worker's context: its VAOs, FBOs and state are its
// own, and the shared objects the warm-up effect creates other than the handed-over programs
// (textures, buffers, samplers, its target) are deleted before it returns.
//
// The programs it linked come back as PreparedPrograms (GL names + keys, counted by no
// Device); the render thread adopts them into its Device (adoptPreparedPrograms), after
// which gl::Effect::create there finds them through Device::sharedProgram and links nothing.
// A pass that fails to compile or link on the worker is an error: the build fails and the
// render thread keeps drawing the last good effect.
//
// What is shared is the *program object*. Whether the driver's compiled variants are shared
// too is the driver's business: Mesa keeps a gallium shader per context unless the driver
// reports PIPE_CAP_SHAREABLE_SHADERS; llvmpipe does not (its vertex shaders live in the
// per-context draw module), so there the render context compiles its own variant at its
// first draw; the warm-up draw still helps through Mesa's shader cache, where it leaves the
// variant (same state, same key) for the render context to load instead of compiling
// (reload_bench, cache on: pixel+warmup's first frame is a steady frame; cache off: no help).
// WarmupOptions::draw = false links only.
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include <glm/glm.hpp>

#include "fxrt/compile/compiled_effect.h"
#include "fxrt/core/diagnostic.h"
#include "fxrt/gl/effect.h"
#include "fxrt/gl/gl_functions.h"

namespace fxrt::gl {

class Device;

// Linked programs on their way from the worker's context to the render context. Deletes the
// programs nobody adopted when it dies (through the Device it was made with: call from a
// thread whose current context is in the same share group — the worker's or the render one).
class PreparedPrograms {
public:
    PreparedPrograms(const Device& worker, std::vector<std::pair<std::string, uint32_t>> programs);
    ~PreparedPrograms();
    PreparedPrograms(const PreparedPrograms&) = delete;
    PreparedPrograms& operator=(const PreparedPrograms&) = delete;

    size_t size() const { return m_programs.size(); }
    // Hands the programs over (once); empty afterwards.
    std::vector<std::pair<std::string, uint32_t>> take();

private:
    Functions m_gl;  // a copy: the worker's Device may be gone when this dies
    std::vector<std::pair<std::string, uint32_t>> m_programs;
};

struct WarmupOptions {
    EffectOptions effect;              // as the render thread creates the effect (assetDirs, root...)
    glm::uvec2 viewport{640, 480};     // the size viewport-ratio render targets get (same formats/sizes as a real frame)
    // True for a program key the render context already has (its current effect's): not linked here.
    std::function<bool(const std::string& key)> alreadyOnRenderContext;
    // false: link only, no warm-up draw (for a driver whose compiled variants are per
    // context, where the draw only costs the worker time; see the file comment).
    bool draw = true;
};

struct WarmupResult {
    std::shared_ptr<PreparedPrograms> programs;  // null when it failed
    Diagnostics diagnostics;                     // errors: a pass did not compile/link (the build fails)
    uint32_t programsLinked = 0;                 // linked on the worker
    uint32_t programsSkipped = 0;                // the render context has them already
    uint32_t passesDrawn = 0;                    // warm-up draws
    double linkMilliseconds = 0;                 // gl::Effect::create on the worker (compile + link + resources)
    double drawMilliseconds = 0;                 // the warm-up draws + glFinish
};

// Worker thread, worker Device current. See the file comment.
WarmupResult warmUpPrograms(Device& worker, const CompiledEffect& compiled, const WarmupOptions& options);

// Render thread: the programs become the render Device's shared programs (Device::shareProgram).
// Keep the returned objects alive until gl::Effect::create has picked them up; programs
// nothing uses then are deleted when the last holder goes.
std::vector<std::shared_ptr<Object>> adoptPreparedPrograms(Device& render, PreparedPrograms& programs);

}  // namespace fxrt::gl
