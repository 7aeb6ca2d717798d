// `fxrt check` throughput over the real-world corpus (../shared/corpus/fx): every .fx loaded
// (Boost.Wave + effect parser) and cross-compiled (glslang + SPIRV-Cross), in process, as
// the CLI does per file. Three runs in one process: cold (no cache), warm from fxrt's disk
// cache (a fresh process's second `fxrt check`), warm from a shared in-memory cache (what the
// browser's reload sees). Prints files/s and ms per file for each, median of --rounds rounds.
//
//   build/bench/corpus_check_bench [--corpus DIR] [--rounds N]
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <string>
#include <vector>

#include "../tests/corpus_host_defines.h"
#include "fxrt/compile/compiler.h"
#include "fxrt/parse/load_effect.h"

namespace fs = std::filesystem;

namespace {

struct Pass {
    double seconds = 0;
    size_t ok = 0;
};

Pass checkAll(const std::vector<fs::path>& files, const fs::path& corpus, const fxrt::CompileOptions& compile) {
    Pass pass;
    const auto start = std::chrono::steady_clock::now();
    for (const auto& f : files) {
        fxrt::LoadOptions load;
        load.root = corpus.string();
        if (auto d = corpusHostDefines().find(fs::relative(f, corpus).generic_string()); d != corpusHostDefines().end())
            load.defines = d->second;
        fxrt::LoadResult loaded = fxrt::loadEffectFile(f.string(), load);
        if (!loaded.effect) continue;
        fxrt::CompileResult compiled = fxrt::compileEffect(*loaded.effect, compile);
        if (compiled.effect && !compiled.diagnostics.hasErrors()) ++pass.ok;
    }
    pass.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    return pass;
}

double median(std::vector<double> v) {
    std::sort(v.begin(), v.end());
    return v[v.size() / 2];
}

}  // namespace

int main(int argc, char** argv) {
    fs::path corpus = fs::path(FXRT_SOURCE_DIR) / ".." / "shared" / "corpus" / "fx";
    int rounds = 3;
    for (int i = 1; i + 1 < argc; ++i) {
        if (!std::strcmp(argv[i], "--corpus")) corpus = argv[++i];
        else if (!std::strcmp(argv[i], "--rounds")) rounds = std::max(1, std::atoi(argv[++i]));
    }
    if (!fs::is_directory(corpus)) {
        std::fprintf(stderr, "corpus_check_bench: no corpus at %s (--corpus DIR)\n", corpus.string().c_str());
        return 1;
    }
    corpus = fs::canonical(corpus);
    std::vector<fs::path> files;
    for (const auto& e : fs::recursive_directory_iterator(corpus))
        if (e.is_regular_file() && e.path().extension() == ".fx") files.push_back(e.path());
    std::sort(files.begin(), files.end());

    const fs::path cacheDir = fs::temp_directory_path() / "fxrt-corpus-bench-cache";
    std::vector<double> cold, disk, memory;
    size_t ok = 0;
    for (int r = 0; r < rounds; ++r) {
        fs::remove_all(cacheDir);
        Pass c = checkAll(files, corpus, {});
        cold.push_back(c.seconds);
        ok = c.ok;
        fxrt::CompileOptions withDisk;
        withDisk.cacheDir = cacheDir.string();
        checkAll(files, corpus, withDisk);  // fills the disk cache
        disk.push_back(checkAll(files, corpus, withDisk).seconds);
        fxrt::ShaderMemoryCache cache(4096);
        fxrt::CompileOptions withMemory;
        withMemory.memoryCache = &cache;
        checkAll(files, corpus, withMemory);
        memory.push_back(checkAll(files, corpus, withMemory).seconds);
    }
    fs::remove_all(cacheDir);
    const double n = double(files.size());
    std::printf("corpus: %zu effects, %zu load and compile without errors (%s)\n", files.size(), ok,
                corpus.string().c_str());
    auto row = [&](const char* what, const std::vector<double>& s) {
        const double m = median(s);
        std::printf("  %-38s %7.1f files/s  %7.2f ms/file  (median of %d rounds)\n", what, n / m, 1000.0 * m / n, rounds);
    };
    row("cold (no cache)", cold);
    row("warm from the disk cache", disk);
    row("warm from an in-memory cache", memory);
    return 0;
}
