// fxrt_compile_bench: how long compileEffect takes for the shipped effects, cold (glslang +
// SPIRV-Cross for every shader) and from the disk cache, beside the same shaders compiled by
// the command-line tools (glslangValidator + spirv-cross, one process each per shader) in
// the same run. Ratios are printed at the end.
//
//   build-x/bench/fxrt_compile_bench [--benchmark_min_time=2] [effect.fx ...]
//
// Without arguments it takes effects/*.fx (falling back to a built-in sample effect when the
// parser is not built or none loads).
#include <benchmark/benchmark.h>

#include <fcntl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <string>
#include <vector>

#include "fxrt/compile/compiler.h"
#ifdef FXRT_BENCH_HAVE_PARSE
#include "fxrt/parse/load_effect.h"
#endif

namespace fs = std::filesystem;
using namespace fxrt;

namespace {

struct BenchEffect {
    std::string name;
    EffectDesc desc;
};

EffectDesc builtInSample() {
    EffectDesc e;
    e.path = "builtin.fx";
    e.hlsl.files = {"builtin.fx"};
    e.hlsl.text =
        "float4x4 WorldViewProj : WORLDVIEWPROJECTION;\n"
        "float4x4 World : WORLD;\n"
        "float3 LightDir = {0, 1, 0};\n"
        "float4 Tint;\n"
        "struct VSOut { float4 pos : POSITION; float3 n : NORMAL; float2 uv : TEXCOORD0; };\n"
        "VSOut VS(float4 p : POSITION, float3 n : NORMAL, float2 uv : TEXCOORD0) {\n"
        "    VSOut o; o.pos = mul(p, WorldViewProj); o.n = mul(n, (float3x3)World); o.uv = uv; return o;\n"
        "}\n"
        "float4 PS(float2 uv : TEXCOORD0, float3 n : NORMAL) : COLOR0 {\n"
        "    float l = saturate(dot(normalize(n), LightDir));\n"
        "    return tex2D(DiffuseSampler, uv) * Tint * l + texCUBE(EnvSampler, reflect(-LightDir, n));\n"
        "}\n";
    SamplerDesc s0, s1;
    s0.name = "DiffuseSampler";
    s0.kind = TextureKind::Texture2D;
    s1.name = "EnvSampler";
    s1.kind = TextureKind::TextureCube;
    e.samplers = {s0, s1};
    TechniqueDesc t;
    t.name = "Main";
    PassDesc p;
    p.name = "P0";
    ShaderDesc vs, ps;
    vs.stage = ShaderStage::Vertex;
    vs.entryPoint = "VS";
    vs.profile = "vs_3_0";
    vs.resolvedProfile = parseShaderProfile(vs.profile);
    ps.stage = ShaderStage::Pixel;
    ps.entryPoint = "PS";
    ps.profile = "ps_3_0";
    ps.resolvedProfile = parseShaderProfile(ps.profile);
    p.shaders = {vs, ps};
    t.passes.push_back(p);
    e.techniques.push_back(t);
    return e;
}

std::vector<BenchEffect>& effects() {
    static std::vector<BenchEffect> list;
    return list;
}

void loadEffects(const std::vector<std::string>& files) {
#ifdef FXRT_BENCH_HAVE_PARSE
    std::vector<std::string> paths = files;
    if (paths.empty()) {
        fs::path dir = fs::path(FXRT_SOURCE_DIR) / "effects";
        std::error_code ec;
        for (const auto& entry : fs::directory_iterator(dir, ec))
            if (entry.path().extension() == ".fx") paths.push_back(entry.path().string());
        std::sort(paths.begin(), paths.end());
    }
    for (const auto& path : paths) {
        LoadResult loaded = loadEffectFile(path);
        if (!loaded.effect || loaded.diagnostics.hasErrors()) {
            std::fprintf(stderr, "skipping %s: it does not load\n", path.c_str());
            continue;
        }
        CompileResult probe = compileEffect(*loaded.effect);
        if (!probe.effect || probe.effect->shaders.empty()) {
            std::fprintf(stderr, "skipping %s: no shader compiles\n", path.c_str());
            continue;
        }
        effects().push_back({fs::path(path).stem().string(), std::move(*loaded.effect)});
    }
#else
    if (!files.empty()) std::fprintf(stderr, "the parser is not built: using the built-in sample effect\n");
#endif
    if (effects().empty()) effects().push_back({"builtin_sample", builtInSample()});
}

fs::path scratchDir() {
    static fs::path dir = fs::temp_directory_path() / ("fxrt_compile_bench_" + std::to_string(::getpid()));
    return dir;
}

void compileCold(benchmark::State& state, const EffectDesc* desc) {
    uint32_t shaders = 0;
    for (auto _ : state) {
        CompileResult r = compileEffect(*desc);
        shaders = r.stats.shadersCompiled;
        benchmark::DoNotOptimize(r);
    }
    state.counters["shaders"] = shaders;
}

void compileCached(benchmark::State& state, const EffectDesc* desc) {
    CompileOptions options;
    options.cacheDir = (scratchDir() / "cache").string();
    CompileResult warm = compileEffect(*desc, options);  // fills the cache
    uint32_t hits = 0;
    for (auto _ : state) {
        CompileResult r = compileEffect(*desc, options);
        hits = r.stats.shadersFromCache;
        if (r.stats.shadersCompiled != 0) {
            state.SkipWithError("cache missed");
            break;
        }
        benchmark::DoNotOptimize(r);
    }
    state.counters["shaders"] = hits;
}

int run(const std::vector<std::string>& argv) {
    pid_t pid = ::fork();
    if (pid == 0) {
        std::vector<char*> args;
        for (const auto& a : argv) args.push_back(const_cast<char*>(a.c_str()));
        args.push_back(nullptr);
        int devnull = ::open("/dev/null", O_WRONLY);
        if (devnull >= 0) { ::dup2(devnull, 1); ::dup2(devnull, 2); }
        ::execvp(args[0], args.data());
        ::_exit(127);
    }
    int status = 0;
    ::waitpid(pid, &status, 0);
    return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

const char* stageName(ShaderStage s) {
    switch (s) {
        case ShaderStage::Vertex: return "vert";
        case ShaderStage::Pixel: return "frag";
        case ShaderStage::Geometry: return "geom";
        case ShaderStage::Hull: return "tesc";
        case ShaderStage::Domain: return "tese";
        default: return "comp";
    }
}

// The same unit and entry points through the command-line tools, one process pair per shader
// (what a build script calling the tools does).
void commandLineTools(benchmark::State& state, const EffectDesc* desc) {
    CompileResult r = compileEffect(*desc);
    fs::path dir = scratchDir() / "tools";
    fs::create_directories(dir);
    fs::path unit = dir / "unit.hlsl";
    {
        std::ofstream out(unit);
        out << r.effect->glslangSource;
    }
    std::vector<std::vector<std::string>> commands;
    for (size_t i = 0; i < r.effect->shaders.size(); ++i) {
        const CompiledShader& s = r.effect->shaders[i];
        std::string spv = (dir / ("s" + std::to_string(i) + ".spv")).string();
        // The CLI refuses HLSL under OpenGL semantics ("not currently supported"), so the
        // baseline uses its Vulkan SPIR-V target (-V); the work done is the same front end.
        std::vector<std::string> glslang = {"glslangValidator", "-V", "-D", "-S", stageName(s.stage),
                                            "-e", s.glslangEntryPoint, "--amb", "--aml", "--hlsl-offsets", "-o", spv};
        if (s.profile.size() > 3 && s.profile[3] <= '3') glslang.push_back("--hlsl-dx9-compatible");
        // A generated uniform-argument wrapper is enabled by its macro (as compileEffect does).
        if (s.glslangEntryPoint != s.entryPoint) glslang.push_back("-DFXRT_WRAPPER_" + s.glslangEntryPoint);
        glslang.push_back(unit.string());
        commands.push_back(glslang);
        commands.push_back({"spirv-cross", spv, "--version", "450", "--no-es", "--output",
                            (dir / ("s" + std::to_string(i) + ".glsl")).string()});
    }
    for (auto _ : state) {
        for (const auto& c : commands) {
            if (run(c) != 0) {
                state.SkipWithError(("command failed: " + c[0]).c_str());
                return;
            }
        }
    }
    state.counters["shaders"] = static_cast<double>(r.effect->shaders.size());
}

// Collects mean times so the ratios can be printed after the normal console table.
class RatioReporter : public benchmark::ConsoleReporter {
public:
    void ReportRuns(const std::vector<Run>& runs) override {
        for (const auto& run : runs)
            if (!run.error_occurred && run.iterations > 0)
                m_ms[run.benchmark_name()] = run.GetAdjustedRealTime() / benchmark::GetTimeUnitMultiplier(run.time_unit) * 1e3;
        ConsoleReporter::ReportRuns(runs);
    }
    void printRatios() const {
        std::printf("\n%-40s %12s %12s %12s %14s %14s\n", "effect", "cold ms", "cached ms", "tools ms", "tools/cold",
                    "cold/cached");
        for (const auto& e : effects()) {
            double cold = get("compile_cold/" + e.name), cached = get("compile_cached/" + e.name),
                   tools = get("command_line_tools/" + e.name);
            std::printf("%-40s %12.3f %12.3f %12.3f %14.2f %14.2f\n", e.name.c_str(), cold, cached, tools,
                        cold > 0 ? tools / cold : 0.0, cached > 0 ? cold / cached : 0.0);
        }
    }

private:
    double get(const std::string& name) const {
        auto it = m_ms.find(name);
        return it == m_ms.end() ? 0.0 : it->second;
    }
    std::map<std::string, double> m_ms;  // milliseconds per iteration
};

}  // namespace

int main(int argc, char** argv) {
    benchmark::Initialize(&argc, argv);
    std::vector<std::string> files(argv + 1, argv + argc);
    loadEffects(files);
    for (const auto& e : effects()) {
        benchmark::RegisterBenchmark(("compile_cold/" + e.name).c_str(), compileCold, &e.desc)->Unit(benchmark::kMillisecond);
        benchmark::RegisterBenchmark(("compile_cached/" + e.name).c_str(), compileCached, &e.desc)->Unit(benchmark::kMillisecond);
        benchmark::RegisterBenchmark(("command_line_tools/" + e.name).c_str(), commandLineTools, &e.desc)
            ->Unit(benchmark::kMillisecond);
    }
    RatioReporter reporter;
    benchmark::RunSpecifiedBenchmarks(&reporter);
    reporter.printRatios();
    std::error_code ec;
    fs::remove_all(scratchDir(), ec);
    benchmark::Shutdown();
    return 0;
}
