// Compiler tests through the .fx front end: fixture files with their exact diagnostics, the
// shipped effects, and the real-world corpus (never crash, every message positioned).
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <map>
#include <fstream>
#include <regex>
#include <sstream>

#include "fxrt/compile/compiler.h"
#include "fxrt/parse/load_effect.h"

namespace fs = std::filesystem;

namespace fxrt {
namespace {

std::string readText(const fs::path& p) {
    std::ifstream in(p, std::ios::binary);
    std::stringstream ss;
    ss << in.rdbuf();
    return ss.str();
}

// Parse + compile diagnostics, GCC format, paths relative to `dir`.
std::string diagnosticsOf(const fs::path& file, const fs::path& dir, CompileResult* out = nullptr) {
    LoadResult loaded = loadEffectFile(file.string());
    Diagnostics all = loaded.diagnostics;
    if (loaded.effect) {
        CompileResult compiled = compileEffect(*loaded.effect);
        all.append(compiled.diagnostics);
        if (out) *out = std::move(compiled);
    }
    std::string text;
    std::string prefix = dir.string() + "/";
    for (const auto& d : all.items()) {
        std::string line = formatGcc(d);
        for (size_t at = line.find(prefix); at != std::string::npos; at = line.find(prefix)) line.erase(at, prefix.size());
        text += line + "\n";
    }
    return text;
}

TEST(CompileFixtures, DiagnosticsMatchExpectedFiles) {
    fs::path dir = fs::path(FXRT_SOURCE_DIR) / "tests/fixtures/compile";
    std::vector<fs::path> fixtures;
    for (const auto& e : fs::directory_iterator(dir))
        if (e.path().extension() == ".fx") fixtures.push_back(e.path());
    std::sort(fixtures.begin(), fixtures.end());
    ASSERT_GE(fixtures.size(), 6u) << "fixtures missing in " << dir;
    for (const auto& fx : fixtures) {
        fs::path expectedFile = fx;
        expectedFile.replace_extension(".expected");
        ASSERT_TRUE(fs::exists(expectedFile)) << expectedFile;
        EXPECT_EQ(diagnosticsOf(fx, dir), readText(expectedFile)) << "fixture " << fx.filename();
    }
}

TEST(CompileFixtures, UniformArgumentPassesShareTheVertexShader) {
    fs::path dir = fs::path(FXRT_SOURCE_DIR) / "tests/fixtures/compile";
    CompileResult r;
    diagnosticsOf(dir / "uniform_arguments.fx", dir, &r);
    ASSERT_TRUE(r.effect);
    const CompiledTechnique& t = r.effect->techniques[0];
    ASSERT_EQ(t.passes.size(), 3u);
    EXPECT_TRUE(t.passes[0].runnable);
    EXPECT_TRUE(t.passes[1].runnable);
    EXPECT_FALSE(t.passes[2].runnable);  // its argument does not compile
    EXPECT_EQ(t.passes[0].shaders[0], t.passes[1].shaders[0]);
    EXPECT_NE(t.passes[0].shaders[1], t.passes[1].shaders[1]);
    EXPECT_FALSE(t.runnable);
}

// glslang crashes on GlanceVS (it runs in fxrt-hlsl-worker): that technique is not runnable
// with the crash as its reason, and the effect's other technique is.
TEST(CompileFixtures, AGlslangCrashCostsOnlyItsOwnTechnique) {
    fs::path dir = fs::path(FXRT_SOURCE_DIR) / "tests/fixtures/compile";
    CompileResult r;
    diagnosticsOf(dir / "glslang_crash_isolated.fx", dir, &r);
    ASSERT_TRUE(r.effect);
    ASSERT_EQ(r.effect->techniques.size(), 2u);
    EXPECT_EQ(r.effect->techniques[0].name, "Crashes");
    EXPECT_FALSE(r.effect->techniques[0].runnable);
    EXPECT_EQ(r.effect->techniques[1].name, "Plain");
    EXPECT_TRUE(r.effect->techniques[1].runnable);
}

// What a pass's vertex shader expects to be drawn when the effect has no Script: a shader
// that reads POSITION and no matrix transforms nothing (a post-processing host's full-screen
// quad), in pixels when it also reads the viewport size; the scene mesh otherwise.
TEST(CompileFixtures, ScreenSpaceVertexShadersAreRecognised) {
    auto screenSpaceOf = [](const std::string& file) {
        LoadResult loaded = loadEffectFile(std::string(FXRT_SOURCE_DIR) + "/" + file);
        EXPECT_TRUE(loaded.effect) << file;
        if (!loaded.effect) return CompiledPass::ScreenSpace::No;
        CompileResult r = compileEffect(*loaded.effect);
        EXPECT_FALSE(r.diagnostics.hasErrors()) << file << "\n" << formatGcc(r.diagnostics);
        return r.effect ? r.effect->techniques.at(0).passes.at(0).screenSpace : CompiledPass::ScreenSpace::No;
    };
    EXPECT_EQ(screenSpaceOf("tests/fixtures/sas/post_pixels.fx"), CompiledPass::ScreenSpace::Pixels);
    EXPECT_EQ(screenSpaceOf("tests/fixtures/sas/post_clip.fx"), CompiledPass::ScreenSpace::ClipSpace);
    EXPECT_EQ(screenSpaceOf("tests/fixtures/sas/post_vertex_id.fx"), CompiledPass::ScreenSpace::FromVertexId);
    // A D3D9 pass with only a pixel shader gets the stand-in for fixed-function vertex
    // processing, which passes the host's clip-space quad through.
    EXPECT_EQ(screenSpaceOf("tests/fixtures/sas/sprite_ps_only.fx"), CompiledPass::ScreenSpace::ClipSpace);
    EXPECT_EQ(screenSpaceOf("effects/basic_lit.fx"), CompiledPass::ScreenSpace::No);
}

TEST(CompileFixtures, ASamplerPassedToATypedParameterHasThatType) {
    LoadResult loaded = loadEffectFile(std::string(FXRT_SOURCE_DIR) + "/tests/fixtures/compile/compat_sampler_passed_to_function.fx");
    ASSERT_TRUE(loaded.effect) << formatGcc(loaded.diagnostics);
    CompileResult r = compileEffect(*loaded.effect);
    ASSERT_TRUE(r.effect && !r.diagnostics.hasErrors()) << formatGcc(r.diagnostics);
    std::map<std::string, TextureKind> kinds;
    for (const SamplerBinding& b : r.effect->techniques.at(0).passes.at(0).samplers)
        kinds[loaded.effect->samplers.at(b.sampler).name] = b.kind;
    EXPECT_EQ(kinds["ShadowMapSampler"], TextureKind::TextureCube) << "GL rejected a sampler2D passed as samplerCUBE";
    EXPECT_EQ(kinds["JitterMapSampler"], TextureKind::Texture2D);
}

// Every shipped effect compiles without errors, and what the runtime needs is there.
TEST(CompileShippedEffects, AllCompile) {
    fs::path dir = fs::path(FXRT_SOURCE_DIR) / "effects";
    int count = 0;
    for (const auto& e : fs::directory_iterator(dir)) {
        if (e.path().extension() != ".fx") continue;
        ++count;
        LoadResult loaded = loadEffectFile(e.path().string());
        ASSERT_TRUE(loaded.effect) << e.path();
        CompileResult r = compileEffect(*loaded.effect);
        std::string log;
        for (const auto& d : r.diagnostics.items()) log += formatGcc(d) + "\n";
        EXPECT_FALSE(r.diagnostics.hasErrors()) << e.path() << "\n" << log;
        ASSERT_TRUE(r.effect);
        bool anyRunnable = false;
        for (const auto& t : r.effect->techniques) {
            anyRunnable = anyRunnable || t.runnable;
            for (const auto& p : t.passes) {
                if (!p.runnable) continue;
                EXPECT_FALSE(p.vertexInputs.empty()) << e.path() << " " << t.name << "/" << p.name;
                for (uint32_t s : p.shaders) EXPECT_NE(r.effect->shaders[s].glsl.find("#version 450"), std::string::npos);
            }
        }
        EXPECT_TRUE(anyRunnable) << e.path();
    }
    EXPECT_GT(count, 0);
}

// Real effect files (not in the repo): compile never crashes, every diagnostic has a position.
// Every geometry shader of the shipped effects must fit what GL guarantees on any driver:
// max_vertices x the components a vertex emits (gl_Position included) <= 1024
// (GL_MAX_GEOMETRY_TOTAL_OUTPUT_COMPONENTS' minimum) and max_vertices <= 256. llvmpipe allows
// more; NVIDIA 580 refused to link the subdividing GS at 80 x 14 = 1120 ("can only emit 73
// vertices of this size"), which this catches without a GPU.
TEST(CompileShippedEffects, GeometryShadersFitGlsMinimumOutputLimits) {
    const std::regex maxVertices(R"(max_vertices\s*=\s*(\d+))");
    const std::regex output(R"(layout\(location = \d+\)\s+(?:flat\s+|noperspective\s+|smooth\s+)*out\s+(\w+)\s+\w+(?:\[(\d+)\])?\s*;)");
    auto components = [](const std::string& type) -> uint32_t {
        if (type == "float" || type == "int" || type == "uint" || type == "bool") return 1;
        if (type.size() == 4 && (type.rfind("vec", 0) == 0)) return uint32_t(type[3] - '0');
        if (type.size() == 5 && type[1] == 'v') return uint32_t(type[4] - '0');  // ivecN, uvecN, bvecN
        if (type == "mat4") return 16;
        if (type == "mat3") return 9;
        return 16;  // anything else counted at its worst
    };
    int checked = 0;
    for (const auto& entry : fs::directory_iterator(fs::path(FXRT_SOURCE_DIR) / "effects")) {
        if (entry.path().extension() != ".fx") continue;
        LoadResult loaded = loadEffectFile(entry.path().string());
        ASSERT_TRUE(loaded.effect) << entry.path();
        CompileResult compiled = compileEffect(*loaded.effect);
        ASSERT_TRUE(compiled.effect) << entry.path();
        for (const CompiledShader& sh : compiled.effect->shaders) {
            if (sh.stage != ShaderStage::Geometry) continue;
            std::smatch m;
            ASSERT_TRUE(std::regex_search(sh.glsl, m, maxVertices)) << sh.entryPoint;
            const uint32_t vertices = uint32_t(std::stoul(m[1]));
            uint32_t perVertex = sh.glsl.find("gl_Position") != std::string::npos ? 4 : 0;
            for (auto it = std::sregex_iterator(sh.glsl.begin(), sh.glsl.end(), output); it != std::sregex_iterator(); ++it)
                perVertex += components((*it)[1]) * ((*it)[2].matched ? uint32_t(std::stoul((*it)[2])) : 1u);
            EXPECT_LE(vertices, 256u) << entry.path().filename() << " " << sh.entryPoint;
            EXPECT_LE(vertices * perVertex, 1024u) << entry.path().filename() << " " << sh.entryPoint << ": " << vertices
                                                   << " vertices x " << perVertex << " components";
            EXPECT_GT(perVertex, 4u) << sh.entryPoint << ": no outputs found, the count would be vacuous";
            ++checked;
        }
    }
    EXPECT_GE(checked, 4) << "the paraboloid's subdivide/atlas GSs and the cube's layered GS";
}

TEST(CompileCorpus, NeverCrashesAndPositionsEveryMessage) {
    fs::path dir = fs::path(FXRT_SOURCE_DIR) / ".." / "shared" / "corpus" / "fx";
    if (!fs::exists(dir)) GTEST_SKIP() << "no corpus at " << dir;
    int files = 0, runnable = 0, techniques = 0;
    for (const auto& e : fs::recursive_directory_iterator(dir)) {
        std::string ext = e.path().extension().string();
        if (ext != ".fx" && ext != ".FX") continue;
        ++files;
        LoadResult loaded = loadEffectFile(e.path().string());
        if (!loaded.effect) continue;
        CompileResult r = compileEffect(*loaded.effect);
        ASSERT_TRUE(r.effect) << e.path();
        for (const auto& d : r.diagnostics.items()) {
            EXPECT_TRUE(d.location.known()) << e.path() << ": " << formatGcc(d);
            EXPECT_FALSE(d.location.file.empty()) << e.path() << ": " << formatGcc(d);
            EXPECT_EQ(d.message.find("No code generated"), std::string::npos) << formatGcc(d);
        }
        for (const auto& t : r.effect->techniques) {
            ++techniques;
            runnable += t.runnable ? 1 : 0;
        }
    }
    EXPECT_GT(files, 0);
    // Most corpus techniques must run; the rest are D3D9-only constructs reported as such
    // (fixed-function texture stages, asm, stream output). Measured 157 of 174 (90.2%, with
    // vertex-shader-only D3D9 passes and per-target blend states); the threshold is that
    // minus a small margin (1 technique), so losing runnable techniques fails here instead of
    // going unnoticed.
    EXPECT_GE(runnable * 100, techniques * 89) << runnable << " of " << techniques << " techniques runnable (want >= 89%)";
    std::printf("corpus: %d files, %d of %d techniques runnable (%.1f%%)\n", files, runnable, techniques,
                techniques ? 100.0 * runnable / techniques : 0.0);
}

}  // namespace
}  // namespace fxrt

namespace fxrt {
namespace {

// A host that quits during a hot reload sets CompileOptions::cancel: the compile stops before
// its next shader and says so, instead of finishing every technique first.
TEST(CompileCancel, ACancelledCompileStopsBeforeItsNextShader) {
    LoadResult loaded = loadEffectFile((fs::path(FXRT_SOURCE_DIR) / "effects" / "dual_paraboloid_environment_map.fx").string());
    ASSERT_TRUE(loaded.effect) << formatGcc(loaded.diagnostics);
    std::atomic<bool> cancel{true};
    CompileOptions options;
    options.cancel = &cancel;
    CompileResult r = compileEffect(*loaded.effect, options);
    EXPECT_TRUE(r.diagnostics.hasErrors());
    EXPECT_NE(formatGcc(r.diagnostics).find("compile cancelled"), std::string::npos) << formatGcc(r.diagnostics);
    EXPECT_EQ(r.stats.shadersCompiled, 0u);
    cancel = false;
    CompileResult full = compileEffect(*loaded.effect, options);
    EXPECT_FALSE(full.diagnostics.hasErrors()) << formatGcc(full.diagnostics);
    EXPECT_GT(full.stats.shadersCompiled, 0u);
}

}  // namespace
}  // namespace fxrt
