// Hostile effect files at the library level (each a minimal input of its class): bounded
// work, no conversion of an out-of-range number, sizes checked before reading.
#include "parse_test_util.h"

namespace fxrt {
namespace {

// Reads nothing: says how big a file is, and fails the test if it is read.
class HugeFileSystem final : public FileSystem {
public:
    std::optional<std::string> readFile(const std::string& path) override {
        ADD_FAILURE() << path << " was read although its size is over the limit";
        return std::nullopt;
    }
    bool exists(const std::string&) override { return true; }
    std::optional<uint64_t> fileSize(const std::string&) override { return 2ull << 30; }
};

TEST(HostileEffects, AHugeFileIsRefusedWithoutBeingRead) {
    HugeFileSystem huge;
    LoadOptions options;
    options.fileSystem = &huge;
    LoadResult r = loadEffectFile("fx/huge.fx", options);
    EXPECT_NE(test::firstError(r).find("is 2147483648 bytes, more than the limit"), std::string::npos) << test::firstError(r);
}

TEST(HostileEffects, AHugeIncludeIsRefusedWithoutBeingRead) {
    HugeFileSystem huge;
    LoadOptions options;
    options.fileSystem = &huge;
    LoadResult r = parseFxEffect("#include \"big.fxh\"\n", "fx/e.fx", options);
    EXPECT_NE(test::firstError(r).find("include file \"big.fxh\" is 2147483648 bytes"), std::string::npos)
        << test::firstError(r);
}

TEST(HostileEffects, AnIncludeFanOutStopsAtTheLimit) {
    // Each level includes the next 16 times: 16^6 #includes from a few hundred bytes.
    MemoryFileSystem files;
    for (int level = 0; level < 6; ++level) {
        std::string text;
        for (int k = 0; k < 16; ++k) text += "#include \"l" + std::to_string(level + 1) + ".fxh\"\n";
        files.set("fx/l" + std::to_string(level) + ".fxh", text);
    }
    files.set("fx/l6.fxh", "float x;\n");
    LoadOptions options;
    options.limits.maxIncludeOpenings = 1000;
    LoadResult r = test::parseFx("#include \"l0.fxh\"\n", &files, options);
    EXPECT_NE(test::firstError(r).find("more than 1000 #include directives processed (limit maxIncludeOpenings)"),
              std::string::npos)
        << test::firstError(r);
}

TEST(HostileEffects, OutOfRangeNumbersAreErrorsNotConversions) {
    LoadResult dims = test::parseFx("texture T : RENDERCOLORTARGET < int2 Dimensions = {4294967300, 4}; >;\n");
    EXPECT_NE(test::firstError(dims).find("is 4294967300x4; each side must be a whole number"), std::string::npos)
        << test::firstError(dims);
    LoadResult nan = test::parseFx("texture T : RENDERCOLORTARGET < int2 Dimensions = {-1e30, 1e300}; >;\n");
    EXPECT_TRUE(nan.diagnostics.hasErrors());
    LoadResult stencil = test::parseFx(
        "float S = -1e30;\nfloat4 V(float4 p : POSITION) : POSITION { return p; }\n"
        "technique T { pass P < string Script = \"ClearSetStencil=S; Clear=Stencil; Draw=Geometry;\"; > "
        "{ VertexShader = compile vs_3_0 V(); } }\n");
    EXPECT_NE(test::firstError(stencil).find("a stencil value is 0..255"), std::string::npos) << test::firstError(stencil);
}

}  // namespace
}  // namespace fxrt
