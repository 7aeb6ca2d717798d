// The two forms describe one model: every shipped .fx (and every corpus effect the parser
// takes) gives the same EffectDesc when written as JSON and loaded back, compiles to the
// same reflection, and effects/<name>.json is exactly what writeJsonEffect makes of
// effects/<name>.fx (regenerate with FXRT_UPDATE_JSON_TWINS=1, or `fxrt convert`).
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <fmt/format.h>

#include "effect_compare.h"
#include "fxrt/compile/compiler.h"
#include "fxrt/parse/json_effect.h"
#include "fxrt/parse/load_effect.h"

using namespace fxrt;
namespace fs = std::filesystem;

namespace {

std::string readText(const fs::path& path) {
    std::ifstream in(path, std::ios::binary);
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
}

std::vector<fs::path> filesWithExtension(const fs::path& dir, const std::string& extension, bool recursive) {
    std::vector<fs::path> out;
    std::error_code ec;
    if (!fs::is_directory(dir, ec)) return out;
    if (recursive) {
        for (const auto& e : fs::recursive_directory_iterator(dir))
            if (e.is_regular_file() && e.path().extension() == extension) out.push_back(e.path());
    } else {
        for (const auto& e : fs::directory_iterator(dir))
            if (e.is_regular_file() && e.path().extension() == extension) out.push_back(e.path());
    }
    std::sort(out.begin(), out.end());
    return out;
}

fs::path effectsDir() { return fs::path(FXRT_SOURCE_DIR) / "effects"; }

// "" when write -> load gives the same model back, else what differs.
std::string roundTrip(const EffectDesc& fx, const std::string& jsonPath) {
    std::string json = writeJsonEffect(fx);
    auto loaded = parseJsonEffect(json, jsonPath);
    if (!loaded.effect) return "the written JSON does not load:\n" + formatGcc(loaded.diagnostics);
    if (loaded.diagnostics.warningCount() != 0) return "loading gave warnings:\n" + formatGcc(loaded.diagnostics);
    return test::describeDifference(fx, *loaded.effect);
}

template <class T> std::string show(const T& v) { return fmt::format("{}", v); }

// "" when both compile to the same reflection (blocks, samplers, inputs, GLSL), else what differs.
std::string compareCompiled(const CompiledEffect& a, const CompiledEffect& b) {
    auto diff = [](const std::string& where, const auto& x, const auto& y) -> std::string {
        return x == y ? std::string() : where + ": " + show(x) + " vs " + show(y);
    };
    std::string d;
    auto first = [&](std::string s) {
        if (d.empty()) d = std::move(s);
    };
    first(diff("blocks", a.blocks.size(), b.blocks.size()));
    for (size_t i = 0; d.empty() && i < a.blocks.size(); ++i) {
        const auto &x = a.blocks[i], &y = b.blocks[i];
        first(diff(fmt::format("blocks[{}].name", i), x.name, y.name));
        first(diff(fmt::format("blocks[{}].size", i), x.size, y.size));
        first(diff(fmt::format("blocks[{}].members", i), x.members.size(), y.members.size()));
        for (size_t j = 0; d.empty() && j < x.members.size(); ++j) {
            std::string w = fmt::format("blocks[{}].members[{}] ({})", i, j, x.members[j].name);
            first(diff(w + ".name", x.members[j].name, y.members[j].name));
            first(diff(w + ".offset", x.members[j].offset, y.members[j].offset));
            first(diff(w + ".size", x.members[j].size, y.members[j].size));
            first(diff(w + ".parameter", x.members[j].parameter, y.members[j].parameter));
        }
    }
    first(diff("shaders", a.shaders.size(), b.shaders.size()));
    for (size_t i = 0; d.empty() && i < a.shaders.size(); ++i)
        if (a.shaders[i].glsl != b.shaders[i].glsl)
            first(fmt::format("shaders[{}] ({}) GLSL differs:\n{}\n--- vs ---\n{}", i, a.shaders[i].entryPoint,
                              a.shaders[i].glsl, b.shaders[i].glsl));
    first(diff("techniques", a.techniques.size(), b.techniques.size()));
    for (size_t i = 0; d.empty() && i < a.techniques.size(); ++i) {
        const auto &x = a.techniques[i], &y = b.techniques[i];
        first(diff(fmt::format("techniques[{}].runnable", i), x.runnable, y.runnable));
        first(diff(fmt::format("techniques[{}].passes", i), x.passes.size(), y.passes.size()));
        for (size_t j = 0; d.empty() && j < x.passes.size(); ++j) {
            const auto &p = x.passes[j], &q = y.passes[j];
            std::string w = fmt::format("techniques[{}].passes[{}]", i, j);
            first(diff(w + ".shaders", fmt::format("{}", fmt::join(p.shaders, ",")), fmt::format("{}", fmt::join(q.shaders, ","))));
            first(diff(w + ".runnable", p.runnable, q.runnable));
            first(diff(w + ".vertexInputs", p.vertexInputs.size(), q.vertexInputs.size()));
            for (size_t k = 0; d.empty() && k < p.vertexInputs.size(); ++k) {
                first(diff(w + ".vertexInputs.semantic", p.vertexInputs[k].semantic, q.vertexInputs[k].semantic));
                first(diff(w + ".vertexInputs.location", p.vertexInputs[k].location, q.vertexInputs[k].location));
            }
            first(diff(w + ".samplers", p.samplers.size(), q.samplers.size()));
            for (size_t k = 0; d.empty() && k < p.samplers.size(); ++k) {
                first(diff(w + ".samplers.sampler", p.samplers[k].sampler, q.samplers[k].sampler));
                first(diff(w + ".samplers.texture", p.samplers[k].texture, q.samplers[k].texture));
                first(diff(w + ".samplers.textureUnit", p.samplers[k].textureUnit, q.samplers[k].textureUnit));
                first(diff(w + ".samplers.glslName", p.samplers[k].glslName, q.samplers[k].glslName));
            }
            std::vector<int> pu(p.parameterUsed.begin(), p.parameterUsed.end()), qu(q.parameterUsed.begin(), q.parameterUsed.end());
            first(diff(w + ".parameterUsed", fmt::format("{}", fmt::join(pu, "")), fmt::format("{}", fmt::join(qu, ""))));
        }
    }
    return d;
}

}  // namespace

TEST(JsonFxRoundTrip, EveryShippedEffectGivesTheSameModelAndReflection) {
    auto effects = filesWithExtension(effectsDir(), ".fx", false);
    ASSERT_FALSE(effects.empty()) << "no .fx in " << effectsDir();
    for (const auto& path : effects) {
        SCOPED_TRACE(path.string());
        auto fx = loadEffectFile(path.string());
        ASSERT_TRUE(fx.effect) << formatGcc(fx.diagnostics);
        fs::path jsonPath = path;
        jsonPath.replace_extension(".json");
        EXPECT_EQ(roundTrip(*fx.effect, jsonPath.string()), "");

        auto json = parseJsonEffect(writeJsonEffect(*fx.effect), jsonPath.string());
        ASSERT_TRUE(json.effect);
        auto compiledFx = compileEffect(*fx.effect);
        auto compiledJson = compileEffect(*json.effect);
        EXPECT_EQ(compiledFx.diagnostics.errorCount(), compiledJson.diagnostics.errorCount())
            << "fx:\n" << formatGcc(compiledFx.diagnostics) << "json:\n" << formatGcc(compiledJson.diagnostics);
        ASSERT_EQ(compiledFx.effect.has_value(), compiledJson.effect.has_value());
        if (compiledFx.effect) EXPECT_EQ(compareCompiled(*compiledFx.effect, *compiledJson.effect), "");
    }
}

TEST(JsonFxRoundTrip, ShippedJsonTwinsAreUpToDate) {
    bool update = std::getenv("FXRT_UPDATE_JSON_TWINS") != nullptr;
    auto effects = filesWithExtension(effectsDir(), ".fx", false);
    ASSERT_FALSE(effects.empty());
    for (const auto& path : effects) {
        SCOPED_TRACE(path.string());
        auto fx = loadEffectFile(path.string());
        ASSERT_TRUE(fx.effect) << formatGcc(fx.diagnostics);
        std::string expected = writeJsonEffect(*fx.effect);
        fs::path twin = path;
        twin.replace_extension(".json");
        if (update) {
            std::ofstream(twin, std::ios::binary) << expected;
            continue;
        }
        ASSERT_TRUE(fs::exists(twin)) << twin << " is missing: run FXRT_UPDATE_JSON_TWINS=1 " << "fxrt_json_tests "
                                      << "--gtest_filter=JsonFxRoundTrip.ShippedJsonTwinsAreUpToDate";
        EXPECT_EQ(readText(twin), expected) << twin << " is stale: regenerate it with FXRT_UPDATE_JSON_TWINS=1 "
                                            << "fxrt_json_tests --gtest_filter=JsonFxRoundTrip.ShippedJsonTwinsAreUpToDate";
    }
}

TEST(JsonFxRoundTrip, CorpusEffectsThatParseRoundTrip) {
    fs::path corpus = fs::path(FXRT_SOURCE_DIR) / ".." / "shared" / "corpus" / "fx";
    auto effects = filesWithExtension(corpus, ".fx", true);
    if (effects.empty()) GTEST_SKIP() << "no corpus at " << corpus;
    size_t parsed = 0;
    for (const auto& path : effects) {
        SCOPED_TRACE(path.string());
        auto fx = loadEffectFile(path.string());
        if (!fx.effect) continue;  // the parser's own tests judge what it rejects
        ++parsed;
        fs::path jsonPath = path;
        jsonPath.replace_extension(".json");
        EXPECT_EQ(roundTrip(*fx.effect, jsonPath.string()), "");
    }
    EXPECT_GT(parsed, 0u) << "the parser took none of the corpus effects";
}
