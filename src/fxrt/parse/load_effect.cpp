#include "fxrt/parse/load_effect.h"

#include <fmt/format.h>

#include "fxrt/parse/finish_effect.h"
#include "fxrt/parse/fx_parser.h"
#include "fxrt/parse/hlsl_writer.h"
#include "fxrt/parse/json_effect.h"
#include "fxrt/parse/preprocessor.h"

namespace fxrt {

static bool endsWithIgnoreCase(std::string_view s, std::string_view suffix) {
    return s.size() >= suffix.size() && equalsIgnoreCase(s.substr(s.size() - suffix.size()), suffix);
}

LoadResult parseFxEffect(std::string_view text, const std::string& path, const LoadOptions& options) {
    // Windows editors start files with a UTF-8 byte order mark; it is not part of the code.
    if (text.substr(0, 3) == "\xEF\xBB\xBF") text.remove_prefix(3);
    LoadResult result;
    EffectDesc effect;
    effect.path = path;
    effect.defines = options.defines;
    PreprocessedSource source = preprocess(text, path, options, result.diagnostics);
    if (result.diagnostics.hasErrors()) return result;
    parseEffectTokens(source, options, effect, result.diagnostics);
    finishEffect(effect, options, result.diagnostics, source.objectMacros);
    effect.hlsl.text = writeHlsl(source);
    effect.hlsl.files = source.files;
    if (!result.diagnostics.hasErrors()) result.effect = std::move(effect);
    return result;
}

LoadResult loadEffectFile(const std::string& path, const LoadOptions& options) {
    DiskFileSystem disk;
    FileSystem& fs = options.fileSystem ? *options.fileSystem : disk;
    // The size first: a 2 GB (or sparse) file is refused without being read.
    if (auto size = fs.fileSize(path); size && *size > options.limits.maxFileBytes) {
        LoadResult result;
        result.diagnostics.error({path, 0, 0}, fmt::format("file is {} bytes, more than the limit of {}", *size,
                                                           options.limits.maxFileBytes));
        return result;
    }
    auto text = fs.readFile(path);
    if (!text) {
        LoadResult result;
        result.diagnostics.error({path, 0, 0}, "cannot open effect file");
        return result;
    }
    if (text->size() > options.limits.maxFileBytes) {
        LoadResult result;
        result.diagnostics.error({path, 0, 0}, fmt::format("file is {} bytes, more than the limit of {}", text->size(),
                                                           options.limits.maxFileBytes));
        return result;
    }
    if (endsWithIgnoreCase(path, ".json")) return parseJsonEffect(*text, path, options);
    return parseFxEffect(*text, path, options);
}

#if !FXRT_HAVE_JSON_EFFECT
// Until the JSON front end (json_effect.cpp) is in the tree, .json files are refused.
LoadResult parseJsonEffect(std::string_view, const std::string& path, const LoadOptions&) {
    LoadResult result;
    result.diagnostics.error({path, 0, 0}, "the JSON effect form is not built into this fxrt");
    return result;
}
std::string writeJsonEffect(const EffectDesc&) { return "{}\n"; }
#endif

}  // namespace fxrt
