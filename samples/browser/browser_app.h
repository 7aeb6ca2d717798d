// fxrt samples: the hot-reload sample browser — a GLFW window with Dear ImGui panels.
//
// Owns the window, the GL device, the live effect of the current sample (LiveEffect:
// watched and rebuilt off the render thread, swapped only when it linked) and the UI: the
// sample list, technique / mapping picker, parameter widgets, the paraboloid maps beside
// the frame, frame and reload times, and an overlay with the diagnostics of a failed
// reload. Runs interactively or scripted (browser_script.h). Errors that stop it (no
// display, no GL 4.5, an unreadable sample) are returned as Diagnostics; runBrowser's exit
// code is 0 on success, 1 when the script or a check failed, 2 when it could not start.
#pragma once

#include <cstdint>
#include <string>

#include "fxrt/core/diagnostic.h"

namespace fxrt::samples {

struct BrowserOptions {
    std::string target;            // a sample (.json) or an effect file; "" = default sample
    std::string samplesDir;        // the sample list; "" = found next to the program
    std::string dataDir;           // the browser's own files (clear.fx); "" = found
    uint32_t width = 1280, height = 720;
    bool visible = true;
    int frames = -1;               // draw N frames, then quit (-1: until the window closes)
    std::string screenshot;        // written after the last frame: the whole window
    std::string sceneScreenshot;   // written after the last frame: the rendered image only
    std::string script;            // scripted mode
    // Reload warm-up (LiveEffectOptions::warmupContext): "draw" links the new programs and
    // draws once with them on the reloader's shared context, "link" only links there, "off"
    // links on the render thread; "auto" = link on llvmpipe/softpipe with Mesa's shader cache
    // off (Mesa keeps their compiled variants per context, so there the warm-up draw only
    // costs the worker time; with the cache on it leaves the variant for the render context
    // to load), else draw.
    std::string reloadWarmup = "auto";
};

struct BrowserRun {
    int exitCode = 0;
    Diagnostics diagnostics;  // what went wrong (printed by main)
};

BrowserRun runBrowser(const BrowserOptions& options);

// Where the samples and the browser's data live: $FXRT_SAMPLES_DIR, the source tree's
// samples/ (development builds), or <prefix>/share/fxrt/samples next to the program.
std::string defaultSamplesDir();
std::string defaultDataDir();

}  // namespace fxrt::samples
