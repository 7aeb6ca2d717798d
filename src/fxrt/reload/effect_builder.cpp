#include "fxrt/reload/effect_builder.h"

#include <chrono>
#include <filesystem>

#include "fxrt/parse/preprocess_memo.h"

namespace fxrt {

namespace {

double millisecondsSince(std::chrono::steady_clock::time_point start) {
    return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
}

}  // namespace

BuildOutput buildForReload(const std::string& effectPath, const BuildOptions& options) {
    BuildOutput out;
    DiskFileSystem disk;
    RecordingFileSystem recorder(options.load.fileSystem ? *options.load.fileSystem : disk);
    BuildOptions recorded = options;
    recorded.load.fileSystem = &recorder;
    const LoadOptions& load = recorded.load;

    const uint64_t splicedBefore = load.preprocessMemo ? load.preprocessMemo->stats().incrementalRuns : 0;
    auto start = std::chrono::steady_clock::now();
    LoadResult loaded = loadStage(effectPath, recorded);
    out.loadMilliseconds = millisecondsSince(start);
    out.preprocessSpliced = load.preprocessMemo && load.preprocessMemo->stats().incrementalRuns != splicedBefore;
    out.diagnostics.append(loaded.diagnostics);
    out.dependencies = recorder.dependencies();

    if (loaded.effect) {
        // Textures are read by the GL runtime, not the loader; watch them too.
        std::filesystem::path base = std::filesystem::path(effectPath).parent_path();
        for (const TextureDesc& texture : loaded.effect->textures) {
            if (texture.resourceFile.empty()) continue;
            std::filesystem::path file = texture.resourceFile;
            if (file.is_relative()) file = base / file;
            std::error_code ec;
            out.dependencies.push_back({file.string(), std::nullopt, std::filesystem::exists(file, ec)});
            // A cube texture may come from six face files beside it (gl/texture_loader.h): the
            // watcher follows the same rule, so saving a face reloads too.
            if (texture.kind == TextureKind::TextureCube) {
                const std::string stem = (file.parent_path() / file.stem()).string(), ext = file.extension().string();
                for (const char* face : {"posx", "negx", "posy", "negy", "posz", "negz", "px", "nx", "py", "ny", "pz", "nz"}) {
                    const std::string facePath = stem + "_" + face + ext;
                    out.dependencies.push_back({facePath, std::nullopt, std::filesystem::exists(facePath, ec)});
                }
            }
        }
    }
    if (!loaded.effect || loaded.diagnostics.hasErrors()) return out;
    // An empty (or technique-less) file is what an in-place save looks like between its
    // truncate and its write: never let it replace the effect being drawn.
    if (loaded.effect->techniques.empty()) {
        out.diagnostics.error({effectPath, 1, 1}, "the effect has no techniques (a save still being written?); "
                                                  "keeping the last good effect");
        return out;
    }

    start = std::chrono::steady_clock::now();
    CompileResult compiled = compileStage(*loaded.effect, recorded);
    out.compileMilliseconds = millisecondsSince(start);
    out.shadersCompiled = compiled.stats.shadersCompiled;
    out.shadersReused = compiled.stats.shadersFromCache + compiled.stats.shadersFromMemory;
    out.diagnostics.append(compiled.diagnostics);
    if (compiled.effect && !compiled.diagnostics.hasErrors())
        out.effect = std::make_shared<const CompiledEffect>(std::move(*compiled.effect));
    return out;
}

BuildFunction makeEffectBuilder(BuildOptions options) {
    return [options = std::move(options)](const std::string& path) { return buildForReload(path, options); };
}

}  // namespace fxrt
