// fxrt-browser: the hot-reload sample browser (see browser_app.h and README "Sample browser").
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>

#include "samples/browser/browser_app.h"

namespace {

void usage(FILE* out) {
    std::fprintf(out,
                 "usage: fxrt-browser [SAMPLE.json | EFFECT.fx] [options]\n"
                 "  With no argument it opens the dual paraboloid sample.\n"
                 "  --frames N               draw N frames, then quit\n"
                 "  --screenshot PATH        after the last frame, save the window (PNG)\n"
                 "  --scene-screenshot PATH  after the last frame, save the rendered image only\n"
                 "  --script FILE            run a script (browser_script.h: edits, waits, screenshots)\n"
                 "  --size WxH               window size (default 1280x720)\n"
                 "  --hidden                 do not show the window (scripted runs)\n"
                 "  --samples DIR            the sample list (default: next to the program)\n"
                 "  --reload-warmup MODE     auto | draw | link | off: where a reload's new GL programs\n"
                 "                           are linked and first drawn (README \"Hot reload\")\n"
                 "Keys: mouse drag orbits, wheel zooms, W wireframe maps, R reload, F12/P screenshot, Esc quit.\n");
}

}  // namespace

int main(int argc, char** argv) {
    fxrt::samples::BrowserOptions options;
    for (int i = 1; i < argc; ++i) {
        std::string a = argv[i];
        auto value = [&](const char* name) -> const char* {
            if (i + 1 >= argc) {
                std::fprintf(stderr, "fxrt-browser: %s needs a value\n", name);
                std::exit(2);
            }
            return argv[++i];
        };
        if (a == "-h" || a == "--help") {
            usage(stdout);
            return 0;
        } else if (a == "--frames") {
            options.frames = std::atoi(value("--frames"));
        } else if (a == "--screenshot") {
            options.screenshot = value("--screenshot");
        } else if (a == "--scene-screenshot") {
            options.sceneScreenshot = value("--scene-screenshot");
        } else if (a == "--script") {
            options.script = value("--script");
        } else if (a == "--samples") {
            options.samplesDir = value("--samples");
        } else if (a == "--reload-warmup") {
            options.reloadWarmup = value("--reload-warmup");
            if (options.reloadWarmup != "auto" && options.reloadWarmup != "draw" && options.reloadWarmup != "link" &&
                options.reloadWarmup != "off") {
                std::fprintf(stderr, "fxrt-browser: --reload-warmup wants auto, draw, link or off\n");
                return 2;
            }
        } else if (a == "--hidden") {
            options.visible = false;
        } else if (a == "--size") {
            unsigned w = 0, h = 0;
            if (std::sscanf(value("--size"), "%ux%u", &w, &h) != 2 || w == 0 || h == 0) {
                std::fprintf(stderr, "fxrt-browser: --size wants WxH\n");
                return 2;
            }
            options.width = w;
            options.height = h;
        } else if (!a.empty() && a[0] == '-') {
            std::fprintf(stderr, "fxrt-browser: unknown option '%s'\n", a.c_str());
            usage(stderr);
            return 2;
        } else if (options.target.empty()) {
            options.target = a;
        } else {
            std::fprintf(stderr, "fxrt-browser: more than one sample given\n");
            return 2;
        }
    }
    if ((!options.screenshot.empty() || !options.sceneScreenshot.empty()) && options.frames < 0 && options.script.empty())
        options.frames = 1;

    fxrt::samples::BrowserRun run = fxrt::samples::runBrowser(options);
    for (const fxrt::Diagnostic& d : run.diagnostics.items()) std::fprintf(stderr, "%s\n", fxrt::formatGcc(d).c_str());
    return run.exitCode;
}
