// loadEffectFile: reads through the FileSystem and picks the front end by extension.
#include "parse_test_util.h"

namespace fxrt {
namespace {

TEST(LoadEffect, MissingFileIsAnError) {
    MemoryFileSystem fs;
    LoadOptions options;
    options.fileSystem = &fs;
    LoadResult r = loadEffectFile("fx/none.fx", options);
    EXPECT_FALSE(r.effect);
    EXPECT_EQ(test::firstError(r), "fx/none.fx: error: cannot open effect file");
}

TEST(LoadEffect, JsonGoesToTheJsonFrontEnd) {
    LoadResult r = loadEffectFile(std::string(FXRT_SOURCE_DIR) + "/effects/basic_lit.json");
    ASSERT_TRUE(r.effect) << formatGcc(r.diagnostics);
    EXPECT_FALSE(r.effect->techniques.empty());
    LoadResult fx = loadEffectFile(std::string(FXRT_SOURCE_DIR) + "/effects/basic_lit.fx");
    ASSERT_TRUE(fx.effect) << formatGcc(fx.diagnostics);
    EXPECT_EQ(fx.effect->techniques.size(), r.effect->techniques.size());
    EXPECT_EQ(fx.effect->parameters.size(), r.effect->parameters.size());
}

TEST(LoadEffect, ShippedEffectsLoad) {
    for (const char* name : {"basic_lit.fx", "dual_paraboloid_environment_map.fx", "cube_environment_map.fx",
                             "sphere_environment_map.fx"}) {
        LoadResult r = loadEffectFile(std::string(FXRT_SOURCE_DIR) + "/effects/" + name);
        ASSERT_TRUE(r.effect) << name << "\n" << formatGcc(r.diagnostics);
        EXPECT_TRUE(r.diagnostics.empty()) << name << "\n" << formatGcc(r.diagnostics);
        for (const auto& t : r.effect->techniques)
            for (const auto& p : t.passes)
                for (const auto& u : p.unsupported)
                    ADD_FAILURE() << name << ": " << t.name << "/" << p.name << " unsupported: " << u.reason;
    }
}

}  // namespace
}  // namespace fxrt
