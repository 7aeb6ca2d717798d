// parse: how long the .fx front end takes (hot reload wants < 10 ms of fxrt's own time).
// Preprocessing (Boost.Wave) and parsing + HLSL writing are timed separately, on the shipped
// showcase effect and on a ~10 KB real-world effect from the corpus when it is present.
#include <benchmark/benchmark.h>

#include <malloc.h>

#include <filesystem>

#include "fxrt/parse/fx_parser.h"
#include "fxrt/parse/hlsl_writer.h"
#include "fxrt/parse/load_effect.h"
#include "fxrt/parse/preprocessor.h"

namespace {

std::string readOrEmpty(const std::string& path) {
    fxrt::DiskFileSystem disk;
    return disk.readFile(path).value_or("");
}

void registerFor(const std::string& name, const std::string& path) {
    std::string text = readOrEmpty(path);
    if (text.empty()) return;
    benchmark::RegisterBenchmark(("preprocess/" + name).c_str(), [text, path](benchmark::State& state) {
        for (auto _ : state) {
            fxrt::Diagnostics d;
            auto source = fxrt::preprocess(text, path, {}, d);
            benchmark::DoNotOptimize(source.tokens.data());
        }
        state.counters["bytes"] = double(text.size());
    });
    benchmark::RegisterBenchmark(("parseAndWrite/" + name).c_str(), [text, path](benchmark::State& state) {
        fxrt::Diagnostics d;
        auto source = fxrt::preprocess(text, path, {}, d);
        for (auto _ : state) {
            auto copy = source;
            fxrt::EffectDesc effect;
            fxrt::parseEffectTokens(copy, {}, effect, d);
            std::string hlsl = fxrt::writeHlsl(copy);
            benchmark::DoNotOptimize(hlsl.data());
        }
        state.counters["tokens"] = double(source.tokens.size());
    });
    benchmark::RegisterBenchmark(("loadEffectFile/" + name).c_str(), [path](benchmark::State& state) {
        for (auto _ : state) {
            auto result = fxrt::loadEffectFile(path);
            benchmark::DoNotOptimize(result.effect.has_value());
        }
    });
}

}  // namespace

int main(int argc, char** argv) {
    // glibc's default trim/mmap thresholds make every run page-fault its heap back in
    // (ARCHITECTURE.md section 6); pin them so the figures are fxrt's own cost.
    if (!getenv("FXRT_BENCH_DEFAULT_MALLOC")) {
        mallopt(M_MMAP_THRESHOLD, 64 << 20);
        mallopt(M_TRIM_THRESHOLD, 256 << 20);
    }
    std::string root = FXRT_SOURCE_DIR;
    // The fixed cost of one preprocessor run (Wave context, predefined macros).
    benchmark::RegisterBenchmark("preprocess/one_line", [](benchmark::State& state) {
        for (auto _ : state) {
            fxrt::Diagnostics d;
            auto source = fxrt::preprocess("float4 x;\n", "one_line.fx", {}, d);
            benchmark::DoNotOptimize(source.tokens.data());
        }
    });
    registerFor("dual_paraboloid", root + "/effects/dual_paraboloid_environment_map.fx");
    registerFor("ShadowVolume_11KB",
                root + "/../shared/corpus/fx/walbourn__directx-sdk-legacy-samples/Direct3D/ShadowVolume/ShadowVolume.fx");
    registerFor("CubeMapGS_13KB",
                root + "/../shared/corpus/fx/walbourn__directx-sdk-legacy-samples/Direct3D10/CubeMapGS/CubeMapGS.fx");
    benchmark::Initialize(&argc, argv);
    benchmark::RunSpecifiedBenchmarks();
    benchmark::Shutdown();
    return 0;
}
