// paraboloid_bench: the dual paraboloid showcase's figures, in one run.
//
//   paraboloid_bench [--quick] [--frames K] [--speed | --quality | --gpu-timed [--sizes N,..] [--objects K]]
//                    [--context osmesa|egl] [--effects DIR]
//
// GPU-timed (--gpu-timed): every method's generation timed by GL_TIME_ELAPSED queries with
// the pipeline statistics of one generation (vertex invocations, GS primitives, clipper
// input/output, fragment invocations), at each N of --sizes (cube M = N/2), with --objects
// environment objects (2000 = the sample scene ten times larger); --context egl for a GPU.
//
// Speed: map generation and whole-frame time for every method (paraboloid two-pass as in
// the article, with host hemisphere culling, with the guard band, GS-subdivided, one-pass
// atlas; cube six-pass, with host face culling, one-pass GS layered; sphere map) at equal
// worst-case angular resolution (N = 2M) and at equal texel count (2N^2 = 6M^2), all
// methods rotated frame by frame so the ratios against the six-pass cube come from
// neighbouring frames; a summary of every paraboloid generation against every cube
// generation at both resolutions. Every method is also redone by hand-written GL
// (paraboloid_hand_gl.h) twice, with its own GLSL (same math) and with fxrt's generated
// GLSL, rotated with fxrt's frames: fxrt/own is the whole cost of fxrt, fxrt/raw its
// runtime alone; the maps of the three sides are compared to show they did the same work.
// Quality: angular error (mean/p99/max, centre and rim bands and all directions, holes)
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

#include "fxrt/gl/gpu_query.h"
#include "fxrt/gl/mesh.h"
#include "fxrt/scene/environment_mapping.h"
#include "fxrt/scene/orbit_camera.h"
#include "fxrt/scene/primitives.h"
#include "fxrt/scene/sample_scene.h"
#include "fxrt/scene/transforms.h"
#include "paraboloid_hand_gl.h"
#include "probe_stats.h"
#include "showcase_renderer.h"

using namespace fxrt;
using namespace fxrt::showcase;
using fxrt::gl::GpuQuery;
using fxrt::gl::GpuQueryResult;
using fxrt::gl::PipelineStatistics;

namespace {

long minorFaults() {
    rusage u{};
    getrusage(RUSAGE_SELF, &u);
    return u.ru_minflt + u.ru_majflt;
}

// fxrt and the hand-written sides rotated frame by frame in one loop, so drift of the
// machine (other processes, llvmpipe thread scheduling) lands on all alike; a ratio is the
// median of the per-round ratios.
struct RotatedTiming {
    std::vector<double> ms, faults;  // per side: median ms, page faults per frame
    std::vector<double> ratio;       // per side: median of side `reference` / side k (the default) or side k / reference
    std::vector<double> ratioMin, ratioMax;  // per side: the spread of those per-round ratios
};

// reference < 0: ratio[k] = median(side 0 / side k) (fxrt against each hand-written side);
// reference >= 0: ratio[k] = median(side k / side reference) (each method against the cube).
RotatedTiming measureRotated(ShowcaseRenderer& r, const std::vector<std::function<void()>>& sides, uint32_t rounds,
                             int reference = -1) {
    const size_t k = sides.size();
    r.finish();
    for (const auto& s : sides) s();  // warm-up: llvmpipe JIT-compiles shaders on first draw
    r.finish();
    std::vector<std::vector<double>> t(k), ratio(k);
    std::vector<long> faults(k, 0);
    for (uint32_t i = 0; i < rounds; ++i) {
        std::vector<double> round(k);
        for (size_t j = 0; j < k; ++j) {  // rotate the order, so no side always follows another
            const size_t side = (i + j) % k;
            const long f0 = minorFaults();
            auto a = std::chrono::steady_clock::now();
            sides[side]();
            r.finish();
            round[side] = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - a).count();
            faults[side] += minorFaults() - f0;
        }
        for (size_t j = 0; j < k; ++j) {
            t[j].push_back(round[j]);
            ratio[j].push_back(reference < 0 ? round[0] / round[j] : round[j] / round[size_t(reference)]);
        }
    }
    auto median = [](std::vector<double> v) { std::sort(v.begin(), v.end()); return v[v.size() / 2]; };
    RotatedTiming out;
    for (size_t j = 0; j < k; ++j) {
        out.ms.push_back(median(t[j]));
        out.faults.push_back(double(faults[j]) / rounds);
        out.ratio.push_back(median(ratio[j]));
        out.ratioMin.push_back(*std::min_element(ratio[j].begin(), ratio[j].end()));
        out.ratioMax.push_back(*std::max_element(ratio[j].begin(), ratio[j].end()));
    }
    return out;
}

// How far two RGBA8 images of the same size are apart: max channel difference and the
// share of pixels with any channel off by more than 2 (cross-compiled float math may
// round a shade differently; different work shows as many pixels or large differences).
struct ImageDiff { int maxDiff = 0; double share = 0.0; bool sizeMismatch = false; };
ImageDiff diff(const std::vector<uint8_t>& a, const std::vector<uint8_t>& b) {
    ImageDiff d;
    if (a.size() != b.size() || a.empty()) { d.sizeMismatch = true; return d; }
    size_t off = 0;
    for (size_t i = 0; i < a.size(); i += 4) {
        int m = 0;
        for (size_t c = 0; c < 4; ++c) m = std::max(m, std::abs(int(a[i + c]) - int(b[i + c])));
        d.maxDiff = std::max(d.maxDiff, m);
        off += m > 2;
    }
    d.share = double(off) / double(a.size() / 4);
    return d;
}

// ---------------------------------------------------------------------------------------
// --effects DIR: measure another copy of the effects (an edit against the committed ones).
std::string g_effectsDir = std::string(FXRT_SOURCE_DIR) + "/effects";
ContextKind g_context = ContextKind::OSMesa;  // --context egl: a GPU through EGL

std::unique_ptr<ShowcaseRenderer> makeRenderer(uint32_t n, uint32_t m, bool floatMaps, uint32_t w, uint32_t h) {
    RendererOptions o;
    o.effectsDir = g_effectsDir;
    o.paraboloidSize = n;
    o.cubeSize = m;
    o.sphereSize = n;
    o.floatMaps = floatMaps;
    o.width = w;
    o.height = h;
    o.context = g_context;
    Diagnostics d;
    auto r = ShowcaseRenderer::create(o, d);
    for (const auto& x : d.items()) std::fprintf(stderr, "%s\n", formatGcc(x).c_str());
    return r;
}

// One row of a speed table, kept for the summary across the two resolutions.
struct SpeedRow {
    std::string name;
    double mapsMs = 0.0, frameMs = 0.0, mapsVsCube6 = 0.0, frameVsCube6 = 0.0, mapsFaults = 0.0, frameFaults = 0.0;
};

// Every method of the tables, in print order (the speed tables, the GPU-timed table).
struct Row {
    std::string name;
    std::function<void()> gen, frame;
    bool cull;
    bench::HandMethod hand;
    Method method;
    const char* map;  // a map to compare between the sides
    bool frontToBack = false;  // nearest object first (early depth rejection)
    bool noHand = false;  // no hand-written GL counterpart (the comparison skips the row)
};

// A generation with the effect's split length at `texels`: SubdivisionEdgeTexels (default
// 12) or, for the chunked generation, ChunkedEdgeTexels (default 24); restored afterwards.
void withEdgeTexels(ShowcaseRenderer& r, float texels, ParaboloidGeneration g) {
    gl::Effect& e = r.effect(Method::Paraboloid);
    const bool chunked = g == ParaboloidGeneration::Chunked;
    const gl::ParameterHandle h = e.parameter(chunked ? "ChunkedEdgeTexels" : "SubdivisionEdgeTexels");
    e.set(h, texels);
    r.generateParaboloid(g);
    e.set(h, chunked ? 24.0f : 12.0f);
}

// --rows A,B,..: only the rows whose name contains one of these (the six-pass cube and the
// culled cube stay: the ratios are taken against them), for more rounds of a few methods.
std::vector<std::string> g_rowFilter;

std::vector<Row> allMethodRows(ShowcaseRenderer& renderer);

std::vector<Row> methodRows(ShowcaseRenderer& renderer) {
    std::vector<Row> rows = allMethodRows(renderer);
    if (g_rowFilter.empty()) return rows;
    std::vector<Row> kept;
    for (Row& row : rows) {
        bool keep = row.name == "cube six-pass" || row.name == "cube six-pass + host face cull";
        for (const std::string& f : g_rowFilter) keep = keep || row.name.find(f) != std::string::npos;
        if (keep) kept.push_back(std::move(row));
    }
    return kept;
}

std::vector<Row> allMethodRows(ShowcaseRenderer& renderer) {
    using bench::HandMethod;
    ShowcaseRenderer* r = &renderer;
    return {
        {"paraboloid two-pass (article)", [r] { r->generateParaboloid(ParaboloidGeneration::Seed); },
         [r] { r->drawFrame(Method::Paraboloid, ParaboloidLookup::Seed); }, false, HandMethod::ParaboloidTwoPass, Method::Paraboloid, "FrontMap"},
        {"paraboloid two-pass + host hemisphere cull", [r] { r->generateParaboloid(ParaboloidGeneration::Seed); },
         [r] { r->drawFrame(Method::Paraboloid, ParaboloidLookup::Seed); }, true, HandMethod::ParaboloidTwoPass, Method::Paraboloid, "BackMap"},
        {"paraboloid two-pass + guard band (seam fix)", [r] { r->generateParaboloid(ParaboloidGeneration::Seamless); },
         [r] { r->drawFrame(Method::Paraboloid, ParaboloidLookup::Seamless); }, true, HandMethod::ParaboloidGuard, Method::Paraboloid, "FrontMap"},
        {"paraboloid guard band, clipper-cut + cull", [r] { r->generateParaboloid(ParaboloidGeneration::Clipped); },
         [r] { r->drawFrame(Method::Paraboloid, ParaboloidLookup::Seamless); }, true, HandMethod::ParaboloidClipped, Method::Paraboloid, "FrontMap"},
        {"paraboloid GS-subdivided (rim fix)", [r] { r->generateParaboloid(ParaboloidGeneration::Subdivided); },
         [r] { r->drawFrame(Method::Paraboloid, ParaboloidLookup::Seamless); }, true, HandMethod::ParaboloidSubdivided, Method::Paraboloid, "FrontMap"},
        {"paraboloid selective subdivision (rim fix) + cull", [r] { r->generateParaboloid(ParaboloidGeneration::Selective); },
         [r] { r->drawFrame(Method::Paraboloid, ParaboloidLookup::Seamless); }, true, HandMethod::ParaboloidSelective, Method::Paraboloid, "FrontMap"},
        {"paraboloid selective + cull + front-to-back", [r] { r->generateParaboloid(ParaboloidGeneration::Selective); },
         [r] { r->drawFrame(Method::Paraboloid, ParaboloidLookup::Seamless); }, true, HandMethod::ParaboloidSelective, Method::Paraboloid, "FrontMap", true},
        {"paraboloid selective, split 24 texels + cull", [r] { withEdgeTexels(*r, 24.0f, ParaboloidGeneration::Selective); },
         [r] { r->drawFrame(Method::Paraboloid, ParaboloidLookup::Seamless); }, true, HandMethod::ParaboloidSelective, Method::Paraboloid, "FrontMap",
         false, true},
        {"paraboloid chunked, split 12 texels + cull", [r] { withEdgeTexels(*r, 12.0f, ParaboloidGeneration::Chunked); },
         [r] { r->drawFrame(Method::Paraboloid, ParaboloidLookup::Seamless); }, true, HandMethod::ParaboloidSelective, Method::Paraboloid, "FrontMap",
         false, true},
        {"paraboloid chunked selective (24 texels) + cull", [r] { r->generateParaboloid(ParaboloidGeneration::Chunked); },
         [r] { r->drawFrame(Method::Paraboloid, ParaboloidLookup::Seamless); }, true, HandMethod::ParaboloidChunked, Method::Paraboloid, "FrontMap"},
        {"paraboloid one pass (GS atlas)", [r] { r->generateParaboloid(ParaboloidGeneration::Atlas); },
         [r] { r->drawFrame(Method::Paraboloid, ParaboloidLookup::Atlas); }, false, HandMethod::ParaboloidAtlas, Method::Paraboloid, "ParaboloidAtlas"},
        {"cube six-pass", [r] { r->generateCube(CubeGeneration::SixPass); }, [r] { r->drawFrame(Method::Cube); }, false,
         HandMethod::CubeSixPass, Method::Cube, "EnvCube"},
        {"cube six-pass + host face cull", [r] { r->generateCube(CubeGeneration::SixPass); }, [r] { r->drawFrame(Method::Cube); }, true,
         HandMethod::CubeSixPass, Method::Cube, "EnvCube"},
        {"cube six-pass + face cull + front-to-back", [r] { r->generateCube(CubeGeneration::SixPass); }, [r] { r->drawFrame(Method::Cube); }, true,
         HandMethod::CubeSixPass, Method::Cube, "EnvCube", true},
        {"cube one pass (GS layered)", [r] { r->generateCube(CubeGeneration::Layered); }, [r] { r->drawFrame(Method::Cube); }, false,
         HandMethod::CubeLayered, Method::Cube, "EnvCube"},
        {"sphere map one pass", [r] { r->generateSphere(); }, [r] { r->drawFrame(Method::Sphere); }, false, HandMethod::Sphere,
         Method::Sphere, "SphereMap"},
    };
}

std::vector<SpeedRow> speedTable(uint32_t n, uint32_t m, const char* title, uint32_t repeats) {
    const uint32_t w = 960, h = 640;
    auto r = makeRenderer(n, m, false, w, h);
    if (!r) { std::printf("  (renderer failed)\n"); return {}; }
    OrbitCamera cam(glm::vec3(0.0f), 3.6f, 0.5f, 0.25f);
    r->setCamera(cam.view(), cam.projection(float(w) / h), cam.position());
    r->setReflectorWorld(r->scene().reflectorWorld(1.0f));
    // The sphere map in the paraboloid basis, as the hand-written side draws it.
    r->setSphereMapViewAligned(false);
    const glm::mat4 reflector = r->scene().reflectorWorld(1.0f);
    const glm::mat4 basis = paraboloidBasis(reflector);
    const glm::mat4 vp = cam.projection(float(w) / h) * cam.view();

    std::printf("\n== speed: %s (paraboloid N=%u: %u texels; cube M=%u: %u texels; frame %ux%u; %u triangles a pass)\n", title,
                n, 2 * n * n, m, 6 * m * m, w, h, r->scene().environmentTriangles());
    std::vector<Row> rows = methodRows(*r);
    // Every method rotated round by round with the others, so the ratios against the six-pass
    // cube come from neighbouring frames (separate runs drift too much on a shared machine).
    std::vector<std::function<void()>> genSides, frameSides;
    std::vector<uint32_t> draws;
    for (Row& row : rows) {
        genSides.push_back([&r, &row] { r->setHostCulling(row.cull); r->setFrontToBack(row.frontToBack); row.gen(); });
        frameSides.push_back([&r, &row] { r->setHostCulling(row.cull); r->setFrontToBack(row.frontToBack); row.gen(); row.frame(); });
        genSides.back()();
        draws.push_back(r->lastDrawCount());
    }
    int cube6 = 0;
    for (size_t i = 0; i < rows.size(); ++i)
        if (rows[i].name == "cube six-pass") cube6 = int(i);
    RotatedTiming gens = measureRotated(*r, genSides, 2 * repeats + 1, cube6);
    RotatedTiming frames = measureRotated(*r, frameSides, 2 * repeats + 1, cube6);
    r->setHostCulling(false);
    r->setFrontToBack(false);
    std::printf("  %-46s %9s %7s %9s %7s %6s %10s %10s\n", "method", "maps ms", "/cube6", "frame ms", "/cube6", "draws",
                "faults/map", "faults/fr");
    std::vector<SpeedRow> result;
    for (size_t i = 0; i < rows.size(); ++i) {
        std::printf("  %-46s %9.2f %7.2f %9.2f %7.2f %6u %10.0f %10.0f\n", rows[i].name.c_str(), gens.ms[i], gens.ratio[i],
                    frames.ms[i], frames.ratio[i], draws[i], gens.faults[i], frames.faults[i]);
        result.push_back({rows[i].name, gens.ms[i], frames.ms[i], gens.ratio[i], frames.ratio[i], gens.faults[i], frames.faults[i]});
    }

    // Hand-written GL, same run, same scene: own GLSL and fxrt's generated GLSL.
    bench::HandSizes sizes{n, m, n, w, h};
    bench::HandEffects fx{&r->effect(Method::Paraboloid), &r->effect(Method::Cube), &r->effect(Method::Sphere)};
    std::string error;
    auto own = bench::HandGl::create(r->device(), r->scene(), sizes, fx, bench::HandShaders::Own, error);
    auto raw = bench::HandGl::create(r->device(), r->scene(), sizes, fx, bench::HandShaders::Fxrt, error);
    auto baked = bench::HandGl::create(r->device(), r->scene(), sizes, fx, bench::HandShaders::OwnConstantLight, error);
    if (!own || !raw || !baked) { std::printf("  hand-written GL failed: %s\n", error.c_str()); return result; }
    const uint32_t rounds = 2 * repeats + 1;
    std::vector<std::string> bakedLines;
    auto fmt3 = [](double v) { char b[16]; std::snprintf(b, sizeof b, "%.3f", v); return std::string(b); };
    std::printf("  fxrt vs the same work by hand-written GL (own GLSL; fxrt's generated GLSL through raw GL calls), rotated\n"
                "  frame by frame, %u rounds; ratios: median [min-max] of the per-round ratios; maps compared after one generation\n"
                "  (max channel difference, share of pixels off by > 2):\n", rounds);
    std::printf("  %-46s %8s %8s %8s %19s %19s %19s %19s %7s %7s  %s\n", "method", "fxrt ms", "own ms", "raw ms", "fxrt/own maps",
                "fxrt/raw maps", "fxrt/own frame", "fxrt/raw frame", "flt/fr", "own", "maps fxrt~own, fxrt~raw");
    double spreadLo = 1e9, spreadHi = 0.0;
    for (size_t i = 0; i < rows.size(); ++i) {
        Row& row = rows[i];
        if (row.noHand) {
            std::printf("  %-46s (no hand-written GL counterpart)\n", row.name.c_str());
            continue;
        }
        const bool hasOwn = own->supports(row.hand);
        r->setHostCulling(row.cull);
        r->setFrontToBack(row.frontToBack);
        const glm::vec3 centre(reflector[3]);
        own->setFrontToBack(row.frontToBack, centre);
        raw->setFrontToBack(row.frontToBack, centre);
        baked->setFrontToBack(row.frontToBack, centre);
        auto ownGen = [&] { own->generate(row.hand, basis, row.cull); };
        auto rawGen = [&] { raw->generate(row.hand, basis, row.cull); };
        auto ownFrame = [&] { ownGen(); own->drawFrame(row.hand, basis, vp, reflector, cam.position()); };
        auto rawFrame = [&] { rawGen(); raw->drawFrame(row.hand, basis, vp, reflector, cam.position()); };
        auto fxrtFrame = [&] { row.gen(); row.frame(); };
        std::vector<std::function<void()>> genSides = {row.gen, rawGen}, frameSides = {fxrtFrame, rawFrame};
        if (hasOwn) { genSides.push_back(ownGen); frameSides.push_back(ownFrame); }
        // The first baseline's shortcut (light baked in as constants), for the two headline rows.
        const bool showBaked = hasOwn && (i == 0 || int(i) == cube6);
        if (showBaked) {
            genSides.push_back([&] { baked->generate(row.hand, basis, row.cull); });
            frameSides.push_back([&] { baked->generate(row.hand, basis, row.cull); baked->drawFrame(row.hand, basis, vp, reflector, cam.position()); });
        }
        RotatedTiming g = measureRotated(*r, genSides, rounds);
        RotatedTiming f = measureRotated(*r, frameSides, rounds);
        // Compare one map after a fresh generation by each side.
        row.gen();
        r->finish();
        const uint32_t layer = row.method == Method::Cube ? 4 : 0;  // +z: the face the camera sees in the reflector
        Image mine = r->mapImage(row.method, row.map, layer);
        rawGen();
        ImageDiff dr = diff(mine.bytes(), raw->readMap(row.map, layer));
        ImageDiff dO;
        if (hasOwn) { ownGen(); dO = diff(mine.bytes(), own->readMap(row.map, layer)); }
        auto spread = [](bool on, const RotatedTiming& t, size_t k) {
            char b[48];
            if (on) std::snprintf(b, sizeof b, "%.3f [%.3f-%.3f]", t.ratio[k], t.ratioMin[k], t.ratioMax[k]);
            else std::snprintf(b, sizeof b, "%s", "-");
            return std::string(b);
        };
        char maps[96];
        std::snprintf(maps, sizeof maps, "%s%d/%.4f%%, %d/%.4f%%", "", hasOwn ? dO.maxDiff : -1, hasOwn ? dO.share * 100 : 0.0,
                      dr.maxDiff, dr.share * 100);
        char ownMs[16] = "-", ownFaults[16] = "-";
        if (hasOwn) {
            std::snprintf(ownMs, sizeof ownMs, "%.2f", g.ms[2]);
            std::snprintf(ownFaults, sizeof ownFaults, "%.0f", f.faults[2]);
            spreadLo = std::min({spreadLo, g.ratio[2], f.ratio[2]});
            spreadHi = std::max({spreadHi, g.ratio[2], f.ratio[2]});
        }
        std::printf("  %-46s %8.2f %8s %8.2f %19s %19s %19s %19s %7.0f %7s  %s\n", row.name.c_str(), g.ms[0], ownMs, g.ms[1],
                    spread(hasOwn, g, 2).c_str(), spread(true, g, 1).c_str(), spread(hasOwn, f, 2).c_str(), spread(true, f, 1).c_str(),
                    f.faults[0], ownFaults, maps);
        if (showBaked) bakedLines.push_back(row.name + ": fxrt / own-with-constant-light " + fmt3(g.ratio[3]) + " maps, " + fmt3(f.ratio[3]) +
                                            " frame (own with uniform light: " + fmt3(g.ratio[2]) + ", " + fmt3(f.ratio[2]) + ")");
    }
    for (const std::string& l : bakedLines) std::printf("  %s\n", l.c_str());
    std::printf("  fxrt/own medians over all rows, maps and frames: %.3f-%.3f (target: each within 1/1.10-1.10)\n", spreadLo, spreadHi);
    r->setHostCulling(false);
    r->setFrontToBack(false);
    for (auto* h : {own.get(), raw.get(), baked.get()}) h->setFrontToBack(false, glm::vec3(0.0f));
    Diagnostics d = r->takeDiagnostics();
    for (const auto& x : d.items()) std::fprintf(stderr, "%s\n", formatGcc(x).c_str());
    return result;
}

// The method table timed on the GPU's own clock (GL_TIME_ELAPSED around one generation,
// median of `rounds` after a warm-up) with the pipeline statistics of one generation
// (GL_ARB_pipeline_statistics_query, through gl::GpuQuery): what each method costs the
// vertex stage, the clipper and the fragment stage. `objects` environment objects (200 is
// the sample scene; 2000 is "ten times larger").
void gpuTable(uint32_t n, uint32_t objects, uint32_t rounds) {
    const uint32_t m = n / 2, w = 960, h = 640;
    auto r = makeRenderer(n, m, false, w, h);
    if (!r) { std::printf("  (renderer failed)\n"); return; }
    SampleSceneOptions so;
    so.objectCount = objects;
    r->setScene(SampleScene::build(so));
    r->setReflectorWorld(r->scene().reflectorWorld(1.0f));
    gl::GpuQuery q(r->device());
    std::printf("\n== GPU-timed (GL_TIME_ELAPSED, median of %u generations after a warm-up): paraboloid N=%u, cube M=%u,"
                " %u objects, %u triangles a pass; renderer %s\n", rounds, n, m, objects, r->scene().environmentTriangles(),
                r->context().renderer().c_str());
    std::printf("  pipeline statistics of one generation (all its passes): %s\n",
                q.hasStatistics() ? "GL_ARB_pipeline_statistics_query" : "not offered by this driver");
    std::printf("  %-46s %8s %7s %7s %6s %10s %10s %10s %10s %11s %9s\n", "method", "GPU ms", "/cube6", "/cubecull", "draws",
                "VS invoc", "GS prims", "clip in", "clip out", "FS invoc", "GS in");
    std::vector<Row> rows = methodRows(*r);
    std::vector<double> ms(rows.size());
    std::vector<GpuQueryResult> stats(rows.size());
    std::vector<uint32_t> draws(rows.size());
    std::vector<uint64_t> gsIn(rows.size());  // triangles into the selective generations' GS passes
    for (size_t i = 0; i < rows.size(); ++i) {
        r->setHostCulling(rows[i].cull);
        r->setFrontToBack(rows[i].frontToBack);
        rows[i].gen();  // warm-up: shader variants compile at the first draw
        r->finish();
        std::vector<double> t;
        for (uint32_t k = 0; k < rounds; ++k) {
            q.begin();
            rows[i].gen();
            q.end();
            GpuQueryResult res = q.read();
            t.push_back(double(res.elapsedNs) * 1e-6);
            stats[i] = res;
        }
        draws[i] = r->lastDrawCount();
        gsIn[i] = r->lastSubdividedTriangleCount();
        std::sort(t.begin(), t.end());
        ms[i] = t[t.size() / 2];
    }
    r->setHostCulling(false);
    r->setFrontToBack(false);
    size_t cube6 = 0, cubeCull = 0;
    for (size_t i = 0; i < rows.size(); ++i) {
        if (rows[i].name == "cube six-pass") cube6 = i;
        if (rows[i].name == "cube six-pass + host face cull") cubeCull = i;
    }
    for (size_t i = 0; i < rows.size(); ++i) {
        const PipelineStatistics& p = stats[i].statistics;
        std::printf("  %-46s %8.3f %7.2f %9.2f %6u %10llu %10llu %10llu %10llu %11llu %9llu\n", rows[i].name.c_str(), ms[i], ms[i] / ms[cube6],
                    ms[i] / ms[cubeCull], draws[i], (unsigned long long)p.vertexShaderInvocations,
                    (unsigned long long)p.geometryShaderPrimitives, (unsigned long long)p.clippingInput,
                    (unsigned long long)p.clippingOutput, (unsigned long long)p.fragmentShaderInvocations, (unsigned long long)gsIn[i]);
    }
    Diagnostics d = r->takeDiagnostics();
    for (const auto& x : d.items()) std::fprintf(stderr, "%s\n", formatGcc(x).c_str());
}

// Every paraboloid generation against every cube generation, at both resolutions: the
// issue's "equal worst-case angular resolution" and "equal texel count" comparisons.
void summaryTable(const std::vector<SpeedRow>& worstCase, const std::vector<SpeedRow>& texels) {
    auto find = [](const std::vector<SpeedRow>& rows, const std::string& name) -> const SpeedRow* {
        for (const SpeedRow& r : rows)
            if (r.name == name) return &r;
        return nullptr;
    };
    const char* cubes[] = {"cube six-pass", "cube six-pass + host face cull", "cube six-pass + face cull + front-to-back",
                           "cube one pass (GS layered)"};
    std::printf("\n== summary: paraboloid maps time / cube maps time (whole frame in brackets), N = 2M (equal worst-case\n"
                "   resolution, N=512) and 2N^2 ~ 6M^2 (equal texel count, N=444), M = 256; from the per-round ratios against the\n"
                "   six-pass cube of each table above\n");
    std::printf("  %-44s %-12s", "paraboloid generation", "resolution");
    for (const char* c : cubes) std::printf(" | %-30s", c);
    std::printf("\n");
    for (const SpeedRow& p : worstCase) {
        if (p.name.rfind("paraboloid", 0) != 0) continue;
        for (int res = 0; res < 2; ++res) {
            const std::vector<SpeedRow>& table = res == 0 ? worstCase : texels;
            const SpeedRow* pr = find(table, p.name);
            if (!pr) continue;
            std::printf("  %-44s %-12s", res == 0 ? p.name.c_str() : "", res == 0 ? "N=2M" : "equal texels");
            for (const char* c : cubes) {
                const SpeedRow* cr = find(table, c);
                if (cr) std::printf(" | maps %5.2f (frame %5.2f)      ", pr->mapsVsCube6 / cr->mapsVsCube6, pr->frameVsCube6 / cr->frameVsCube6);
            }
            std::printf("\n");
        }
    }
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
    std::printf("  bands: centre |z| >= 0.9, rim |z| <= 0.05 in the paraboloid basis, all = every direction (the whole disc of\n"
                "  both maps); holes = lookups that returned nothing, partly empty = lookups that blended in an unwritten texel\n");
    struct Variant { const char* name; std::function<void()> gen; Method method; ParaboloidLookup lookup; };
    std::vector<Variant> variants = {
        {"paraboloid article (gen + border/max lookup)", [&] { r->generateParaboloid(ParaboloidGeneration::Seed); }, Method::Paraboloid, ParaboloidLookup::Seed},
        {"paraboloid plain gen + guard band + select", [&] { r->generateParaboloid(ParaboloidGeneration::Seamless); }, Method::Paraboloid, ParaboloidLookup::Seamless},
        {"paraboloid plain gen, clipper-cut guard band", [&] { r->generateParaboloid(ParaboloidGeneration::Clipped); }, Method::Paraboloid, ParaboloidLookup::Seamless},
        {"paraboloid GS-subdivided + guard + select", [&] { r->generateParaboloid(ParaboloidGeneration::Subdivided); }, Method::Paraboloid, ParaboloidLookup::Seamless},
        {"paraboloid selective subdivision + guard + sel", [&] { r->generateParaboloid(ParaboloidGeneration::Selective); }, Method::Paraboloid, ParaboloidLookup::Seamless},
        {"paraboloid selective, split 24 texels", [&] { withEdgeTexels(*r, 24.0f, ParaboloidGeneration::Selective); }, Method::Paraboloid, ParaboloidLookup::Seamless},
        {"paraboloid chunked, split 12 texels", [&] { withEdgeTexels(*r, 12.0f, ParaboloidGeneration::Chunked); }, Method::Paraboloid, ParaboloidLookup::Seamless},
        {"paraboloid chunked selective (24 texels)", [&] { r->generateParaboloid(ParaboloidGeneration::Chunked); }, Method::Paraboloid, ParaboloidLookup::Seamless},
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
            std::printf("  %-46s centre %s\n  %-46s rim    %s\n  %-46s all    %s\n", v.name, formatStats(e.centre).c_str(), "",
                        formatStats(e.rim).c_str(), "", formatStats(e.all).c_str());
        }
    }

    std::printf("\n== mixed scene (N=%u): the 16x8 direction sky + 16 small direction-coloured spheres on both rims and near both"
                " centres (useMixedDirectionEnvironment), tilted reflector\n", n);
    for (auto [name, g] : {std::pair{"plain gen + guard band + select", ParaboloidGeneration::Seamless},
                           std::pair{"GS-subdivided + guard + select", ParaboloidGeneration::Subdivided},
                           std::pair{"selective subdivision + guard + select", ParaboloidGeneration::Selective},
                           std::pair{"chunked selective (24 texels) + guard + select", ParaboloidGeneration::Chunked}}) {
        useMixedDirectionEnvironment(*r, composeTransform(glm::vec3(0.0f), glm::vec3(0.3f, 1.0f, 0.2f), 0.9f, 1.0f), 16, 8);
        r->generateParaboloid(g);
        const uint32_t draws = r->lastDrawCount(), subdivided = r->lastSubdividedDrawCount();
        ProbeImage p = r->probe(Method::Paraboloid, ParaboloidLookup::Seamless, ProbeKind::Error, pw, ph);
        if (p.rgba.empty()) { std::printf("  %-46s probe failed\n", name); continue; }
        ErrorReport e = errorReport(p.rgba, pw, ph);
        std::printf("  %-46s draws %u (%u subdivided)\n  %-46s centre %s\n  %-46s rim    %s\n  %-46s all    %s\n", name, draws,
                    g == ParaboloidGeneration::Subdivided ? draws : subdivided, "", formatStats(e.centre).c_str(), "",
                    formatStats(e.rim).c_str(), "", formatStats(e.all).c_str());
    }

    std::printf("\n== seam (N=%u): white environment 256x128, luminance within |z| < 0.002 of the front/back boundary;"
                " step = mean |dL| between adjacent probe rows (z step 1/1024) across the boundary vs 0.02 < |z| < 0.1, sky environment\n", n);
    std::printf("  %-46s %9s %9s %12s %12s\n", "lookup", "mean", "min", "step across", "step else");
    struct SeamVariant { const char* name; ParaboloidGeneration gen; ParaboloidLookup lookup; };
    std::vector<SeamVariant> seams = {
        {"article (border black + max)", ParaboloidGeneration::Seed, ParaboloidLookup::Seed},
        {"guard band + hemisphere select", ParaboloidGeneration::Seamless, ParaboloidLookup::Seamless},
        {"clipper-cut guard band + select", ParaboloidGeneration::Clipped, ParaboloidLookup::Seamless},
        {"GS-subdivided + guard + select", ParaboloidGeneration::Subdivided, ParaboloidLookup::Seamless},
        {"selective subdivision + guard + select", ParaboloidGeneration::Selective, ParaboloidLookup::Seamless},
        {"chunked selective (24 texels) + guard + sel", ParaboloidGeneration::Chunked, ParaboloidLookup::Seamless},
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
    bool quick = false, speed = true, quality = true, gpu = false;
    uint32_t repeats = 7, objects = 200;
    std::vector<uint32_t> gpuSizes = {512};
    for (int i = 1; i < argc; ++i) {
        if (!std::strcmp(argv[i], "--quick")) { quick = true; repeats = 3; }
        else if (!std::strcmp(argv[i], "--frames") && i + 1 < argc) repeats = uint32_t(std::max(1, std::atoi(argv[++i])));
        else if (!std::strcmp(argv[i], "--speed")) quality = false;
        else if (!std::strcmp(argv[i], "--quality")) speed = false;
        else if (!std::strcmp(argv[i], "--effects") && i + 1 < argc) g_effectsDir = argv[++i];
        else if (!std::strcmp(argv[i], "--gpu-timed")) { gpu = true; speed = quality = false; }
        else if (!std::strcmp(argv[i], "--sizes") && i + 1 < argc) {
            gpuSizes.clear();
            for (char* t = std::strtok(argv[++i], ","); t; t = std::strtok(nullptr, ",")) gpuSizes.push_back(uint32_t(std::atoi(t)));
        }
        else if (!std::strcmp(argv[i], "--rows") && i + 1 < argc) {
            for (char* t = std::strtok(argv[++i], ","); t; t = std::strtok(nullptr, ",")) g_rowFilter.push_back(t);
        }
        else if (!std::strcmp(argv[i], "--objects") && i + 1 < argc) objects = uint32_t(std::max(1, std::atoi(argv[++i])));
        else if (!std::strcmp(argv[i], "--context") && i + 1 < argc) {
            const char* c = argv[++i];
            if (!std::strcmp(c, "egl")) g_context = ContextKind::EGL;
            else if (!std::strcmp(c, "osmesa")) g_context = ContextKind::OSMesa;
            else { std::fprintf(stderr, "paraboloid_bench: --context osmesa|egl\n"); return 2; }
        }
        else {
            std::fprintf(stderr, "usage: paraboloid_bench [--quick] [--frames K] [--speed | --quality | --gpu-timed [--sizes N,N..]"
                                 " [--objects K]] [--rows NAME,NAME..] [--context osmesa|egl] [--effects DIR]\n");
            return 2;
        }
    }
    // Pinned conditions: cold shader compiles, fixed rasterizer threads, no malloc
    // trimming/mmap churn (glibc's defaults make llvmpipe page-fault heavily).
    setenv("MESA_SHADER_CACHE_DISABLE", "true", 0);
    setenv("LP_NUM_THREADS", "2", 0);
    mallopt(M_MMAP_THRESHOLD, 256 << 20);
    mallopt(M_TRIM_THRESHOLD, 512 << 20);
    mallopt(M_TOP_PAD, 64 << 20);
    std::printf("paraboloid_bench: MESA_SHADER_CACHE_DISABLE=%s LP_NUM_THREADS=%s, mallopt M_MMAP_THRESHOLD=256MiB "
                "M_TRIM_THRESHOLD=512MiB M_TOP_PAD=64MiB; methods rotated frame by frame, %u rounds after one warm-up, times\n"
                "are medians, ratios medians of per-round ratios, all from this run\n",
                getenv("MESA_SHADER_CACHE_DISABLE"), getenv("LP_NUM_THREADS"), 2 * repeats + 1);
    std::printf("sampling density (max/min texel solid angle): paraboloid %.3f:1 (N=512), cube %.3f:1 (M=256)\n",
                paraboloidDensityRatio(512), cubeDensityRatio(256));

    if (speed) {
        std::vector<SpeedRow> worstCase = speedTable(512, 256, "equal worst-case angular resolution (N = 2M)", repeats);
        if (!quick) summaryTable(worstCase, speedTable(444, 256, "equal texel count (2N^2 ~ 6M^2)", repeats));
    }
    if (quality) qualityTables(512, 256, quick);
    if (gpu)
        for (uint32_t n : gpuSizes) gpuTable(n, objects, 2 * repeats + 1);
    return 0;
}
