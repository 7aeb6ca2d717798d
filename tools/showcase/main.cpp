// fxrt-showcase: renders the dual paraboloid sample headless and writes PNGs + timings.
//
//   fxrt-showcase --out DIR [--size WxH] [--paraboloid N] [--cube M] [--time SECONDS]
//                 [--frames K] [--egl]
//
// Writes into DIR: final.png (paraboloid reflection, seam treatment + subdivided
// generation), final_article.png (the article's generation and lookup), front.png,
// back.png, atlas.png, cube.png (the frame through the cube map), cube_faces.png (the
// six faces as a cross), sphere.png and sphere_map.png; prints the generation and frame
// times (median of K frames after a warm-up frame) per method. Exit code 1 when an effect
// does not load/compile/run (diagnostics on stderr in GCC format).
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "fxrt/image/image_io.h"
#include "fxrt/scene/orbit_camera.h"
#include "fxrt/scene/transforms.h"
#include "showcase_renderer.h"

using namespace fxrt;
using namespace fxrt::showcase;

namespace {

struct Arguments {
    std::string out;
    uint32_t width = 960, height = 640;
    uint32_t paraboloid = 512, cube = 256;
    float time = 1.0f;
    uint32_t frames = 5;
    bool egl = false;
};

int usage(const char* why) {
    std::fprintf(stderr, "fxrt-showcase: %s\nusage: fxrt-showcase --out DIR [--size WxH] [--paraboloid N] [--cube M] "
                         "[--time SECONDS] [--frames K] [--egl]\n", why);
    return 2;
}

bool parseUint(const char* s, uint32_t& v) {
    char* end = nullptr;
    unsigned long x = std::strtoul(s, &end, 10);
    if (!end || *end || x == 0 || x > 16384) return false;
    v = uint32_t(x);
    return true;
}

void printDiagnostics(const Diagnostics& d) {
    for (const Diagnostic& x : d.items()) std::fprintf(stderr, "%s\n", formatGcc(x).c_str());
}

double millisecondsOf(ShowcaseRenderer& r, const std::function<bool()>& work, uint32_t repeats, bool& ok) {
    std::vector<double> times;
    r.finish();
    ok = work() && ok;  // warm-up: first draws JIT-compile llvmpipe shaders
    r.finish();
    for (uint32_t i = 0; i < repeats; ++i) {
        auto t0 = std::chrono::steady_clock::now();
        ok = work() && ok;
        r.finish();
        times.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count());
    }
    std::sort(times.begin(), times.end());
    return times[times.size() / 2];
}

}  // namespace

int main(int argc, char** argv) {
    Arguments a;
    for (int i = 1; i < argc; ++i) {
        std::string k = argv[i];
        auto next = [&]() -> const char* { return i + 1 < argc ? argv[++i] : nullptr; };
        const char* v = nullptr;
        if (k == "--out" && (v = next())) a.out = v;
        else if (k == "--size" && (v = next())) {
            if (std::sscanf(v, "%ux%u", &a.width, &a.height) != 2 || !a.width || !a.height) return usage("bad --size");
        } else if (k == "--paraboloid" && (v = next())) { if (!parseUint(v, a.paraboloid)) return usage("bad --paraboloid"); }
        else if (k == "--cube" && (v = next())) { if (!parseUint(v, a.cube)) return usage("bad --cube"); }
        else if (k == "--frames" && (v = next())) { if (!parseUint(v, a.frames)) return usage("bad --frames"); }
        else if (k == "--time" && (v = next())) a.time = std::strtof(v, nullptr);
        else if (k == "--egl") a.egl = true;
        else if (k == "-h" || k == "--help") return usage("renders the dual paraboloid showcase headless");
        else return usage(("unknown or incomplete argument '" + k + "'").c_str());
    }
    if (a.out.empty()) return usage("--out DIR is required");
    std::error_code ec;
    std::filesystem::create_directories(a.out, ec);
    if (ec) {
        std::fprintf(stderr, "fxrt-showcase: cannot create %s: %s\n", a.out.c_str(), ec.message().c_str());
        return 1;
    }

    RendererOptions o;
    o.effectsDir = FXRT_EFFECTS_DIR;
    if (const char* dir = std::getenv("FXRT_EFFECTS_DIR")) o.effectsDir = dir;
    o.width = a.width;
    o.height = a.height;
    o.paraboloidSize = a.paraboloid;
    o.cubeSize = a.cube;
    o.context = a.egl ? ContextKind::EGL : ContextKind::OSMesa;
    Diagnostics diagnostics;
    auto r = ShowcaseRenderer::create(o, diagnostics);
    printDiagnostics(diagnostics);
    if (!r) return 1;

    bool ok = true;
    Diagnostics writes;
    auto save = [&](Image img, const char* name) {
        if (img.empty()) { std::fprintf(stderr, "fxrt-showcase: %s: nothing to write\n", name); ok = false; return; }
        // Maps are cleared to alpha 0 outside their disc; a picture should show that black.
        for (size_t i = 3; i < img.bytes().size(); i += 4) img.bytes()[i] = 255;
        ok = writePngFile(img, a.out + "/" + name, writes) && ok;
    };
    OrbitCamera camera(glm::vec3(0.0f), 3.6f, 0.5f, 0.25f);
    r->setCamera(camera.view(), camera.projection(float(a.width) / float(a.height)), camera.position());
    r->setReflectorWorld(r->scene().reflectorWorld(a.time));


    std::printf("fxrt-showcase: %ux%u frame, paraboloid N=%u, cube M=%u, %zu environment objects, %u triangles a pass\n",
                a.width, a.height, a.paraboloid, a.cube, r->scene().environment.size(), r->scene().environmentTriangles());
    std::printf("  %-34s %10s %10s\n", "method", "maps ms", "frame ms");
    struct Row { const char* name; std::function<bool()> generate; std::function<bool()> frame; };
    std::vector<Row> rows = {
        {"paraboloid two-pass (article)", [&] { return r->generateParaboloid(ParaboloidGeneration::Seed); },
         [&] { return r->drawFrame(Method::Paraboloid, ParaboloidLookup::Seed); }},
        {"paraboloid two-pass + guard band", [&] { return r->generateParaboloid(ParaboloidGeneration::Seamless); },
         [&] { return r->drawFrame(Method::Paraboloid, ParaboloidLookup::Seamless); }},
        {"paraboloid GS-subdivided", [&] { return r->generateParaboloid(ParaboloidGeneration::Subdivided); },
         [&] { return r->drawFrame(Method::Paraboloid, ParaboloidLookup::Seamless); }},
        {"paraboloid one pass (atlas)", [&] { return r->generateParaboloid(ParaboloidGeneration::Atlas); },
         [&] { return r->drawFrame(Method::Paraboloid, ParaboloidLookup::Atlas); }},
        {"cube six-pass", [&] { return r->generateCube(CubeGeneration::SixPass); },
         [&] { return r->drawFrame(Method::Cube); }},
        {"cube one pass (GS layered)", [&] { return r->generateCube(CubeGeneration::Layered); },
         [&] { return r->drawFrame(Method::Cube); }},
        {"sphere map", [&] { return r->generateSphere(); }, [&] { return r->drawFrame(Method::Sphere); }},
    };
    for (Row& row : rows) {
        double gen = millisecondsOf(*r, row.generate, a.frames, ok);
        double frame = millisecondsOf(*r, [&] { return row.generate() && row.frame(); }, a.frames, ok);
        std::printf("  %-34s %10.2f %10.2f\n", row.name, gen, frame);
    }

    // Pictures, each from its own generation.
    r->generateParaboloid(ParaboloidGeneration::Seed);
    r->drawFrame(Method::Paraboloid, ParaboloidLookup::Seed);
    save(r->frameImage(), "final_article.png");
    r->generateParaboloid(ParaboloidGeneration::Subdivided);
    save(r->mapImage(Method::Paraboloid, "FrontMap"), "front.png");
    save(r->mapImage(Method::Paraboloid, "BackMap"), "back.png");
    r->drawFrame(Method::Paraboloid, ParaboloidLookup::Seamless);
    save(r->frameImage(), "final.png");
    r->generateParaboloid(ParaboloidGeneration::Atlas);
    save(r->mapImage(Method::Paraboloid, "ParaboloidAtlas"), "atlas.png");
    r->generateCube(CubeGeneration::SixPass);
    save(r->cubeCrossImage(), "cube_faces.png");
    r->drawFrame(Method::Cube);
    save(r->frameImage(), "cube.png");
    r->generateSphere();
    save(r->mapImage(Method::Sphere, "SphereMap"), "sphere_map.png");
    r->drawFrame(Method::Sphere);
    save(r->frameImage(), "sphere.png");

    Diagnostics d = r->takeDiagnostics();
    d.append(writes);
    printDiagnostics(d);
    if (d.hasErrors()) ok = false;
    std::printf("fxrt-showcase: pictures in %s (final.png, final_article.png, front.png, back.png, atlas.png, cube.png, "
                "cube_faces.png, sphere.png, sphere_map.png)%s\n", a.out.c_str(), ok ? "" : " -- with errors");
    return ok ? 0 : 1;
}
