// The JSON front end: loading a hand-written effect, writing and re-reading every field,
// #line mapping of inline and file HLSL, the sandbox, and diagnostics at exact positions.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <sstream>

#include <fmt/format.h>

#include "effect_compare.h"
#include "fxrt/parse/json_effect.h"

using namespace fxrt;

namespace {

std::string firstError(const LoadResult& r) {
    for (const auto& d : r.diagnostics.items())
        if (d.severity == Severity::Error) return formatGcc(d);
    return "(no error)";
}

std::string allDiagnostics(const LoadResult& r) {
    std::string s;
    for (const auto& d : r.diagnostics.items()) s += formatGcc(d) + "\n";
    return s;
}

// fixtures/hand_written.json: a JSON effect written the way a person would, every section,
// the HLSL as lines.
std::string readFixture(const std::string& name) {
    std::ifstream in(std::string(FXRT_SOURCE_DIR) + "/tests/json/fixtures/" + name, std::ios::binary);
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
}
}  // namespace

TEST(JsonEffect, LoadsAHandWrittenEffect) {
    std::string text = readFixture("hand_written.json");
    ASSERT_FALSE(text.empty()) << "tests/json/fixtures/hand_written.json is missing";
    auto r = parseJsonEffect(text, "fx/hand.json");
    ASSERT_TRUE(r.effect) << allDiagnostics(r);
    EXPECT_TRUE(r.diagnostics.empty()) << allDiagnostics(r);
    const EffectDesc& e = *r.effect;
    EXPECT_EQ(e.path, "fx/hand.json");

    ASSERT_EQ(e.parameters.size(), 4u);
    EXPECT_EQ(e.parameters[0].type, (ValueType{BaseType::Float, 4, 4}));
    EXPECT_EQ(e.parameters[0].semantic, "WorldViewProjection");
    EXPECT_EQ(e.parameters[0].location, (SourceLocation{"fx/hand.json", 4, 5}));
    const auto& tint = e.parameters[1];
    EXPECT_EQ(tint.type, (ValueType{BaseType::Float, 1, 4}));
    ASSERT_TRUE(tint.defaultValue);
    EXPECT_EQ(tint.defaultValue->numbers, (std::vector<double>{1, 0.5, 0.25, 1}));
    ASSERT_EQ(tint.annotations.size(), 2u);
    EXPECT_EQ(tint.annotations[0].name, "UIName");
    EXPECT_EQ(tint.annotations[0].value.type.base, BaseType::String);
    EXPECT_EQ(tint.annotations[0].value.text, "Tint colour");
    EXPECT_EQ(tint.annotations[1].value.numbers, std::vector<double>{0});
    EXPECT_TRUE(e.parameters[2].shared);
    EXPECT_EQ(e.parameters[2].defaultValue->numbers, std::vector<double>{3});
    EXPECT_EQ(e.parameters[3].defaultValue->numbers, (std::vector<double>{1, 0, 0, 0, 1, 0, 0, 0, 1}));

    ASSERT_EQ(e.textures.size(), 3u);
    EXPECT_EQ(e.textures[0].resourceFile, "textures/wood.png");
    EXPECT_FALSE(e.textures[0].renderTarget);
    ASSERT_TRUE(e.textures[1].renderTarget);
    EXPECT_EQ(e.textures[1].renderTarget->format, PixelFormat::RGBA16F);
    EXPECT_EQ(e.textures[1].renderTarget->kind, RenderTargetKind::Color);
    EXPECT_EQ(e.textures[1].renderTarget->width, 256u);
    EXPECT_EQ(e.textures[1].renderTarget->layers, 6u);
    ASSERT_TRUE(e.textures[2].renderTarget);
    EXPECT_EQ(e.textures[2].renderTarget->kind, RenderTargetKind::DepthStencil) << "inferred from the depth format";
    EXPECT_TRUE(e.textures[2].renderTarget->sizeFromViewport);
    EXPECT_EQ(e.textures[2].renderTarget->viewportRatio[0], 0.5f);

    ASSERT_EQ(e.samplers.size(), 1u);
    EXPECT_EQ(e.samplers[0].texture, 0u);
    EXPECT_EQ(e.samplers[0].minFilter, Filter::Linear);
    EXPECT_FALSE(e.samplers[0].magFilter);
    EXPECT_EQ(e.samplers[0].addressU, AddressMode::Border);
    EXPECT_EQ(e.samplers[0].borderColor, (std::array<float, 4>{0, 0, 0, 0}));

    ASSERT_EQ(e.techniques.size(), 1u);
    const auto& passes = e.techniques[0].passes;
    ASSERT_EQ(passes.size(), 2u);
    const ShaderDesc* vs = passes[0].shader(ShaderStage::Vertex);
    ASSERT_NE(vs, nullptr);
    EXPECT_EQ(vs->entryPoint, "VS");
    EXPECT_EQ(vs->profile, "vs_3_0");
    EXPECT_EQ(vs->uniformArguments, (std::vector<std::string>{"1", "true"}));
    EXPECT_EQ(passes[0].renderState.cullMode, CullMode::CCW);
    EXPECT_EQ(passes[0].renderState.zEnable, true);
    EXPECT_EQ(passes[0].renderState.srcBlend, Blend::SrcAlpha);
    EXPECT_EQ(passes[0].renderState.colorWriteMask, 7);
    EXPECT_EQ(passes[0].renderState.stencilFront.func, CompareFunc::Always);
    EXPECT_EQ(passes[0].renderState.stencilFront.pass, StencilOp::Replace);
    EXPECT_FALSE(passes[0].renderState.stencilFront.fail);
    ASSERT_TRUE(passes[0].targets);
    ASSERT_EQ(passes[0].targets->colorTargets.size(), 1u);
    EXPECT_EQ(passes[0].targets->colorTargets[0].texture, 1u);
    EXPECT_EQ(passes[0].targets->colorTargets[0].layer, 3);
    ASSERT_TRUE(passes[0].targets->depthTarget);
    EXPECT_EQ(passes[0].targets->depthTarget->texture, 2u);
    EXPECT_EQ(passes[0].targets->depthTarget->layer, -1);
    EXPECT_EQ(passes[0].targets->clearDepth, 1.0f);
    ASSERT_NE(passes[1].shader(ShaderStage::Pixel), nullptr);
    EXPECT_EQ(passes[1].shader(ShaderStage::Pixel)->kind, ShaderSourceKind::Null);
    ASSERT_TRUE(passes[1].targets) << "{} means: the host's framebuffer, explicitly";
    EXPECT_TRUE(passes[1].targets->colorTargets.empty());
    EXPECT_EQ(e.hlsl.files, std::vector<std::string>{"fx/hand.json"});
}

namespace {

// What glslang would make of the text's positions: each non-blank line with the file and
// line that #line directives give it.
struct MappedLine {
    std::string file;
    uint32_t line;
    std::string text;
    friend bool operator==(const MappedLine&, const MappedLine&) = default;
};

std::vector<MappedLine> mappedLines(const std::string& text) {
    std::vector<MappedLine> out;
    std::istringstream in(text);
    std::string line, file;
    uint32_t number = 1;
    while (std::getline(in, line)) {
        unsigned n = 0;
        char name[256] = {0};
        if (std::sscanf(line.c_str(), "#line %u \"%255[^\"]\"", &n, name) >= 1) {
            number = n;
            if (name[0]) file = name;
            continue;
        }
        if (line.find_first_not_of(' ') != std::string::npos) out.push_back({file, number, line});
        ++number;
    }
    return out;
}

}  // namespace

TEST(JsonEffect, InlineHlslLinesMapToTheirJsonLinesAndColumns) {
    // Elements on JSON lines 3, 4 and (after a gap) 6; the code starts at column 6.
    std::string text = "{\n  \"hlsl\": [\n    \"float a;\",\n    \"float b;\",\n\n    \"float c;\"\n  ]\n}\n";
    auto r = parseJsonEffect(text, "dir/e.json");
    ASSERT_TRUE(r.effect) << allDiagnostics(r);
    std::string pad(5, ' ');
    EXPECT_EQ(mappedLines(r.effect->hlsl.text),
              (std::vector<MappedLine>{{"dir/e.json", 3, pad + "float a;"},
                                       {"dir/e.json", 4, pad + "float b;"},
                                       {"dir/e.json", 6, pad + "float c;"}}))
        << r.effect->hlsl.text;
}

TEST(JsonEffect, AnInlineStringMapsItsCodeToTheStringsLine) {
    auto r = parseJsonEffect("{\"hlsl\":\n \"float a;\\nfloat b;\"}", "e.json");
    ASSERT_TRUE(r.effect) << allDiagnostics(r);
    auto lines = mappedLines(r.effect->hlsl.text);
    ASSERT_FALSE(lines.empty()) << r.effect->hlsl.text;
    std::string code;
    for (const auto& l : lines) {
        EXPECT_EQ(l.file, "e.json");
        EXPECT_EQ(l.line, 2u) << "every line of a one-string \"hlsl\" is on JSON line 2";
        code += l.text + "\n";
    }
    EXPECT_EQ(test::normalizeHlsl(code), "float a; float b;\n");
}

TEST(JsonEffect, HlslIsPreprocessedLikeFxCode) {
    MemoryFileSystem fs;
    fs.set("fx/common.fxh", "#define SCALE 2.0\nfloat Scaled(float x) { return x * SCALE; }\n");
    LoadOptions options;
    options.fileSystem = &fs;
    options.defines = {"QUALITY=3"};
    auto r = parseJsonEffect(R"({"hlsl": [
  "#include \"common.fxh\"",
  "#if QUALITY > 2",
  "float q = Scaled(QUALITY);",
  "#else",
  "float q = 0;",
  "#endif"
]})",
                             "fx/p.json", options);
    ASSERT_TRUE(r.effect) << allDiagnostics(r);
    std::string code = test::normalizeHlsl(r.effect->hlsl.text);
    EXPECT_NE(code.find("return x * 2.0;"), std::string::npos) << r.effect->hlsl.text;
    EXPECT_NE(code.find("float q = Scaled(3);"), std::string::npos) << r.effect->hlsl.text;
    EXPECT_EQ(code.find("float q = 0;"), std::string::npos) << r.effect->hlsl.text;
    EXPECT_EQ(r.effect->hlsl.files, (std::vector<std::string>{"fx/p.json", "fx/common.fxh"}));
    EXPECT_EQ(r.effect->defines, std::vector<std::string>{"QUALITY=3"});
    auto lines = mappedLines(r.effect->hlsl.text);
    auto q = std::find_if(lines.begin(), lines.end(), [](const MappedLine& l) { return l.text.find("float q") != std::string::npos; });
    ASSERT_NE(q, lines.end());
    EXPECT_EQ(q->file, "fx/p.json");
    EXPECT_EQ(q->line, 4u) << "the code stays on the JSON line it was written on";
}

TEST(JsonEffect, PreprocessorErrorsPointIntoTheJson) {
    auto r = parseJsonEffect("{\"hlsl\": [\n  \"float a;\",\n  \"#include \\\"missing.fxh\\\"\"\n]}", "fx/q.json");
    EXPECT_FALSE(r.effect);
    ASSERT_TRUE(r.diagnostics.hasErrors());
    const auto& d = r.diagnostics.items()[0];
    EXPECT_EQ(d.location.file, "fx/q.json") << formatGcc(d);
    EXPECT_EQ(d.location.line, 3u) << formatGcc(d);
}

TEST(JsonEffect, HlslFileIsReadThroughTheFileSystemRelativeToTheJson) {
    MemoryFileSystem fs;
    fs.set("fx/code/a.hlsl", "float4 PS() : COLOR { return 1; }");
    LoadOptions options;
    options.fileSystem = &fs;
    auto r = parseJsonEffect(R"({"hlsl": {"file": "code/a.hlsl"}})", "fx/a.json", options);
    ASSERT_TRUE(r.effect) << allDiagnostics(r);
    EXPECT_EQ(r.effect->hlsl.text, "#line 1 \"fx/code/a.hlsl\"\nfloat4 PS() : COLOR { return 1; }\n");
    EXPECT_EQ(r.effect->hlsl.files, (std::vector<std::string>{"fx/a.json", "fx/code/a.hlsl"}));
}

TEST(JsonEffect, HlslFileOutsideTheEffectsFolderNeedsPermission) {
    MemoryFileSystem fs;
    fs.set("secret.hlsl", "float x;");
    fs.set("/abs/x.hlsl", "float y;");
    LoadOptions options;
    options.fileSystem = &fs;
    options.root = "fx";  // the default root, the current directory, would hold secret.hlsl
    auto escape = parseJsonEffect(R"({"hlsl": {"file": "../secret.hlsl"}})", "fx/a.json", options);
    EXPECT_FALSE(escape.effect);
    EXPECT_NE(firstError(escape).find("fx/a.json:1:19: error: \"../secret.hlsl\" is outside the sandbox root ("),
              std::string::npos)
        << firstError(escape);
    auto absolute = parseJsonEffect(R"({"hlsl": {"file": "/abs/x.hlsl"}})", "fx/a.json", options);
    EXPECT_FALSE(absolute.effect);
    EXPECT_NE(firstError(absolute).find("fx/a.json:1:19: error: absolute path \"/abs/x.hlsl\" is not allowed"),
              std::string::npos)
        << firstError(absolute);
    auto missing = parseJsonEffect(R"({"hlsl": {"file": "nope.hlsl"}})", "fx/a.json", options);
    EXPECT_NE(firstError(missing).find("fx/a.json:1:19: error: cannot find HLSL file \"nope.hlsl\""), std::string::npos)
        << firstError(missing);

    options.allowPathsOutside = true;
    auto allowed = parseJsonEffect(R"({"hlsl": {"file": "../secret.hlsl"}})", "fx/a.json", options);
    ASSERT_TRUE(allowed.effect) << allDiagnostics(allowed);
    EXPECT_EQ(allowed.effect->hlsl.files.back(), "secret.hlsl");
}

TEST(JsonEffect, IncludeDirsAreSearchedForTheHlslFile) {
    MemoryFileSystem fs;
    fs.set("shared/lib/common.hlsl", "float z;");
    LoadOptions options;
    options.fileSystem = &fs;
    options.includeDirs = {"shared/lib"};
    auto r = parseJsonEffect(R"({"hlsl": {"file": "common.hlsl"}})", "fx/a.json", options);
    ASSERT_TRUE(r.effect) << allDiagnostics(r);
    EXPECT_EQ(r.effect->hlsl.files.back(), "shared/lib/common.hlsl");
}

// --- diagnostics at the offending value -------------------------------------------------

TEST(JsonEffectErrors, MalformedJsonPointsAtTheBadCharacter) {
    auto r = parseJsonEffect("{\n  \"parameters\": [\n    {\"name\": \"A\" \"type\": \"float\"}\n  ]\n}", "m.json");
    EXPECT_FALSE(r.effect);
    EXPECT_EQ(firstError(r), "m.json:3:18: error: malformed JSON: expected ',' or '}', found '\"'");
    auto unterminated = parseJsonEffect("{\"hlsl\": \"abc", "m.json");
    EXPECT_EQ(firstError(unterminated), "m.json:1:10: error: malformed JSON: unterminated string");
    auto trailing = parseJsonEffect("{} x", "m.json");
    EXPECT_EQ(firstError(trailing), "m.json:1:4: error: malformed JSON: unexpected text after the JSON value");
    auto duplicate = parseJsonEffect("{\"hlsl\": \"\",\n \"hlsl\": \"\"}", "m.json");
    EXPECT_EQ(firstError(duplicate), "m.json:2:2: error: malformed JSON: duplicate key \"hlsl\" (first at line 1)");
}

TEST(JsonEffectErrors, WrongTypeIsReportedAtTheValue) {
    auto r = parseJsonEffect(R"({"techniques": [{"passes": [{"renderState": {"zEnable": "yes"}}]}]})", "t.json");
    EXPECT_FALSE(r.effect);
    EXPECT_EQ(firstError(r), "t.json:1:57: error: \"zEnable\" must be a boolean, not a string");
}

TEST(JsonEffectErrors, UnknownKeySuggestsTheClosestKnownOne) {
    auto r = parseJsonEffect("{\"techniques\": [{\"passes\": [{\n  \"renderState\": {\"cullmod\": \"CW\"}}]}]}", "k.json");
    EXPECT_FALSE(r.effect);
    EXPECT_EQ(firstError(r), "k.json:2:19: error: unknown key \"cullmod\" in a render state (did you mean \"cullMode\"?)");
    auto top = parseJsonEffect(R"({"paramters": []})", "k.json");
    EXPECT_EQ(firstError(top), "k.json:1:2: error: unknown key \"paramters\" in the effect (did you mean \"parameters\"?)");
}

TEST(JsonEffectErrors, UnknownEnumValueListsTheValidOnes) {
    auto r = parseJsonEffect(R"({"samplers": [{"name": "S", "addressU": "Boarder"}]})", "e.json");
    EXPECT_FALSE(r.effect);
    EXPECT_EQ(firstError(r), "e.json:1:41: error: unknown address mode \"Boarder\" for \"addressU\" (did you mean "
                             "\"Border\"?); valid: Wrap, Mirror, Clamp, Border, MirrorOnce");
    auto stage = parseJsonEffect(R"({"techniques": [{"passes": [{"shaders": {"Vertx": {"entry": "VS"}}}]}]})", "e.json");
    EXPECT_EQ(firstError(stage), "e.json:1:42: error: unknown shader stage \"Vertx\" (did you mean \"Vertex\"?); valid: "
                                 "Vertex, Pixel, Geometry, Hull, Domain, Compute");
}

// renderState.targets: render targets 1..7 by number, each {blendEnable, colorWriteMask}.
TEST(JsonEffectErrors, RenderTargetStatesNameTargetsOneToSeven) {
    auto ok = parseJsonEffect(R"({"techniques": [{"passes": [{"renderState": {"targets": {"2": {"blendEnable": true,
        "colorWriteMask": 5}}}}]}]})", "t.json");
    ASSERT_TRUE(ok.effect) << allDiagnostics(ok);
    const RenderState& rs = ok.effect->techniques[0].passes[0].renderState;
    EXPECT_EQ(rs.targetBlendEnable[1], true);
    EXPECT_EQ(rs.targetColorWriteMask[1], 5);
    EXPECT_FALSE(rs.targetBlendEnable[0]);
    auto zero = parseJsonEffect(R"({"techniques": [{"passes": [{"renderState": {"targets": {"0": {}}}}]}]})", "t.json");
    EXPECT_EQ(firstError(zero), "t.json:1:58: error: render target \"0\" in \"targets\" is not 1..7");
    auto mask = parseJsonEffect(R"({"techniques": [{"passes": [{"renderState": {"targets": {"3": {"colorWriteMask": 16}}}}]}]})",
                                "t.json");
    EXPECT_NE(firstError(mask).find("colorWriteMask"), std::string::npos) << firstError(mask);
    auto key = parseJsonEffect(R"({"techniques": [{"passes": [{"renderState": {"targets": {"1": {"blend": true}}}}]}]})",
                               "t.json");
    EXPECT_NE(firstError(key).find("blend"), std::string::npos) << firstError(key);
}

TEST(JsonEffectErrors, DanglingTextureNamesAreErrors) {
    auto r = parseJsonEffect(R"({"textures": [{"name": "FrontMap", "renderTarget": {"format": "RGBA8", "size": [4, 4]}}],
 "samplers": [{"name": "S", "texture": "FrontMpa"}],
 "techniques": [{"passes": [{"targets": {"color": ["BackMap"]}}]}]})",
                             "d.json");
    EXPECT_FALSE(r.effect);
    ASSERT_EQ(r.diagnostics.errorCount(), 2u) << allDiagnostics(r);
    EXPECT_EQ(formatGcc(r.diagnostics.items()[0]),
              "d.json:2:40: error: the sampler's \"texture\" names texture \"FrontMpa\", which the effect does not declare "
              "(did you mean \"FrontMap\"?)");
    EXPECT_EQ(formatGcc(r.diagnostics.items()[1]),
              "d.json:3:52: error: a colour target names texture \"BackMap\", which the effect does not declare");
}

TEST(JsonEffectErrors, TargetsMustBeRenderTargetsOfTheRightKind) {
    auto r = parseJsonEffect(R"({"textures": [{"name": "Plain"}, {"name": "Colour", "renderTarget": {"format": "RGBA8"}}],
 "techniques": [{"passes": [{"targets": {"color": ["Plain"], "depth": "Colour"}}]}]})",
                             "r.json");
    EXPECT_FALSE(r.effect);
    ASSERT_EQ(r.diagnostics.errorCount(), 2u) << allDiagnostics(r);
    EXPECT_NE(formatGcc(r.diagnostics.items()[0]).find("r.json:2:52: error: texture \"Plain\" is not a colour render target"),
              std::string::npos);
    EXPECT_NE(formatGcc(r.diagnostics.items()[1]).find("r.json:2:71: error: texture \"Colour\" is not a depth render target"),
              std::string::npos);
    auto layer = parseJsonEffect(R"({"textures": [{"name": "C", "renderTarget": {"format": "RGBA8", "layers": 6}}],
 "techniques": [{"passes": [{"targets": {"color": [{"texture": "C", "layer": 6}]}}]}]})",
                                 "r.json");
    EXPECT_EQ(firstError(layer), "r.json:2:78: error: \"layer\" must be between -1 and 5");
}

TEST(JsonEffectErrors, BadTypesValuesAndNames) {
    auto type = parseJsonEffect(R"({"parameters": [{"name": "A", "type": "float5"}]})", "v.json");
    EXPECT_NE(firstError(type).find("v.json:1:39: error: unknown type \"float5\""), std::string::npos) << firstError(type);
    auto count = parseJsonEffect(R"({"parameters": [{"name": "A", "type": "float2", "default": [1, 2, 3]}]})", "v.json");
    EXPECT_EQ(firstError(count), "v.json:1:60: error: 3 numbers for a float2 (it holds 2)");
    auto name = parseJsonEffect(R"({"parameters": [{"name": "2x", "type": "float"}]})", "v.json");
    EXPECT_EQ(firstError(name), "v.json:1:26: error: \"2x\" is not a valid HLSL identifier for a parameter");
    auto missing = parseJsonEffect(R"({"parameters": [{"name": "A"}]})", "v.json");
    EXPECT_EQ(firstError(missing), "v.json:1:17: error: a parameter needs a \"type\" (\"float4x4\", \"float3\", ...)");
    auto twice = parseJsonEffect(R"({"parameters": [{"name": "A", "type": "float"},
 {"name": "A", "type": "int"}]})",
                                 "v.json");
    EXPECT_EQ(firstError(twice), "v.json:2:11: error: parameter \"A\" is declared twice (first at line 1)");
    auto format = parseJsonEffect(R"({"textures": [{"name": "T", "renderTarget": {"kind": "DepthStencil", "format": "RGBA8"}}]})",
                                  "v.json");
    EXPECT_EQ(firstError(format), "v.json:1:80: error: format RGBA8 does not fit a DepthStencil render target");
    auto root = parseJsonEffect("[1]", "v.json");
    EXPECT_EQ(firstError(root), "v.json:1:1: error: the effect must be an object, not an array");
}

TEST(JsonEffectErrors, LimitsProduceDiagnostics) {
    LoadOptions options;
    options.limits.maxTechniques = 1;
    auto many = parseJsonEffect(R"({"techniques": [{"name": "a"}, {"name": "b"}]})", "l.json", options);
    EXPECT_EQ(firstError(many), "l.json:1:16: error: 2 techniques are over the limit of 1");

    options = {};
    options.limits.maxNestingDepth = 8;
    auto deep = parseJsonEffect(std::string(20, '[') + std::string(20, ']'), "l.json", options);
    EXPECT_EQ(firstError(deep), "l.json:1:9: error: malformed JSON: JSON nesting deeper than the limit of 8");

    options = {};
    options.limits.maxTextureDimension = 1024;
    auto big = parseJsonEffect(R"({"textures": [{"name": "T", "renderTarget": {"format": "RGBA8", "size": [2048, 4]}}]})",
                               "l.json", options);
    EXPECT_EQ(firstError(big), "l.json:1:73: error: render target size must be whole numbers from 1 to 1024");

    options = {};
    options.limits.maxRenderTargetBytes = 1000;
    auto bytes = parseJsonEffect(R"({"textures": [{"name": "T", "renderTarget": {"format": "RGBA8", "size": [16, 16]}}]})",
                                 "l.json", options);
    EXPECT_EQ(firstError(bytes),
              "l.json:1:15: error: render targets need 1024 bytes with 'T', more than the limit of 1000 (maxRenderTargetBytes)");

    options = {};
    options.limits.maxFileBytes = 4;
    auto file = parseJsonEffect("{    }", "l.json", options);
    EXPECT_EQ(firstError(file), "l.json: error: file is 6 bytes, over the limit of 4");

    options = {};
    options.limits.maxArraySize = 10;
    auto array = parseJsonEffect(R"({"parameters": [{"name": "A", "type": "float4[11]"}]})", "l.json", options);
    EXPECT_EQ(firstError(array), "l.json:1:39: error: array size 11 is over the limit of 10");
}

// --- writing ----------------------------------------------------------------------------

namespace {

Value makeValue(ValueType type, std::vector<double> numbers, std::string text = {}) {
    Value v;
    v.type = type;
    v.numbers = std::move(numbers);
    v.text = std::move(text);
    return v;
}

Annotation makeAnnotation(std::string name, Value value) {
    Annotation a;
    a.name = std::move(name);
    a.value = std::move(value);
    return a;
}

// Every field of the model set to something other than its default.
EffectDesc everyField() {
    EffectDesc e;
    e.defines = {"QUALITY=2", "USE_FOG"};
    e.annotations.push_back(makeAnnotation("SasVersion", makeValue({BaseType::Int, 1, 3}, {1, 0, 1})));
    ParameterDesc wvp;
    wvp.name = "WVP";
    wvp.type = {BaseType::Float, 4, 4};
    wvp.semantic = "WorldViewProjection";
    wvp.defaultValue = makeValue(wvp.type, {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1});
    wvp.shared = true;
    wvp.constantBuffer = "PerFrame";
    wvp.annotations.push_back(makeAnnotation("UIName", makeValue({BaseType::String}, {}, "World \"view\" proj\n")));
    wvp.annotations.push_back(makeAnnotation("Visible", makeValue({BaseType::Bool}, {0})));
    e.parameters.push_back(wvp);
    ParameterDesc lights;
    lights.name = "LightDirs";
    lights.type = {BaseType::Half, 1, 3, 4};
    lights.defaultValue = makeValue(lights.type, {0.1, -2.5e-7, 3, 1e300, 0, 1, 2, 3, 4, 5, 6, 7});
    e.parameters.push_back(lights);
    ParameterDesc weird;
    weird.name = "Weird";
    weird.type = {BaseType::Double};
    weird.defaultValue = makeValue(weird.type, {std::numeric_limits<double>::infinity()});
    weird.annotations.push_back(makeAnnotation("Both", makeValue({BaseType::Float, 1, 2}, {1, 2}, "and text")));
    weird.annotations.push_back(makeAnnotation("Flags", makeValue({BaseType::Bool, 1, 2}, {1, 0})));
    weird.annotations.push_back(makeAnnotation("Count", makeValue({BaseType::UInt}, {4000000000.0})));
    e.parameters.push_back(weird);
    ParameterDesc tex;
    tex.name = "DiffuseTex";
    tex.type = {BaseType::Texture, 1, 1, 0, TextureKind::Texture2D};
    tex.defaultValue = makeValue(tex.type, {}, "wood.png");
    e.parameters.push_back(tex);

    TextureDesc diffuse;
    diffuse.name = "Diffuse";
    diffuse.kind = TextureKind::Texture2D;
    diffuse.semantic = "DIFFUSE";
    diffuse.resourceFile = "textures/wood.png";
    diffuse.annotations.push_back(makeAnnotation("ResourceName", makeValue({BaseType::String}, {}, "textures/wood.png")));
    e.textures.push_back(diffuse);
    TextureDesc cube;
    cube.name = "EnvCube";
    cube.kind = TextureKind::TextureCube;
    cube.semantic = "RENDERCOLORTARGET";
    cube.renderTarget = RenderTargetDesc{RenderTargetKind::Color, PixelFormat::RGBA16F, 256, 256, {1, 1}, false, 6, 9};
    e.textures.push_back(cube);
    TextureDesc depth;
    depth.name = "DepthMap";
    depth.renderTarget = RenderTargetDesc{RenderTargetKind::DepthStencil, PixelFormat::Depth32F, 0, 0, {0.5f, 0.25f}, true, 1, 1};
    e.textures.push_back(depth);

    SamplerDesc s;
    s.name = "EnvSampler";
    s.kind = TextureKind::TextureCube;
    s.d3d10SamplerState = true;
    s.texture = 1;
    s.minFilter = Filter::Anisotropic;
    s.magFilter = Filter::Linear;
    s.mipFilter = Filter::None;
    s.addressU = AddressMode::Border;
    s.addressV = AddressMode::MirrorOnce;
    s.addressW = AddressMode::Clamp;
    s.borderColor = std::array<float, 4>{0.1f, 0.2f, 0.3f, 1.0f};
    s.maxAnisotropy = 8;
    s.mipLodBias = -0.5f;
    s.maxMipLevel = 3;
    s.comparisonFunc = CompareFunc::LessEqual;
    s.minLod = 0.5f;
    s.maxLod = 7.25f;
    s.srgbTexture = true;
    s.annotations.push_back(makeAnnotation("Note", makeValue({BaseType::String}, {}, "x")));
    e.samplers.push_back(s);
    SamplerDesc bare;
    bare.name = "Bare";
    e.samplers.push_back(bare);

    TechniqueDesc t;
    t.name = "Main";
    t.syntax = TechniqueSyntax::D3D11;
    t.annotations.push_back(makeAnnotation("Script", makeValue({BaseType::String}, {}, "Technique=Main;")));
    PassDesc p;
    p.name = "P0";
    p.annotations.push_back(makeAnnotation("Order", makeValue({BaseType::Int}, {-3})));
    ShaderDesc vs;
    vs.stage = ShaderStage::Vertex;
    vs.entryPoint = "VS";
    vs.profile = "vs_4_0";
    vs.uniformArguments = {"1", "NumLights * 2"};
    ShaderDesc ps;
    ps.stage = ShaderStage::Pixel;
    ps.kind = ShaderSourceKind::Asm;
    ps.entryPoint = "";
    ps.profile = "ps_2_0";
    ShaderDesc gs;
    gs.stage = ShaderStage::Geometry;
    gs.kind = ShaderSourceKind::Null;
    p.shaders = {vs, ps, gs};
    RenderState& rs = p.renderState;
    rs.cullMode = CullMode::CW;
    rs.fillMode = FillMode::Wireframe;
    rs.zEnable = false;
    rs.zWriteEnable = true;
    rs.zFunc = CompareFunc::Greater;
    rs.depthBias = 0.001f;
    rs.slopeScaleDepthBias = 1.5f;
    rs.depthClipEnable = false;
    rs.scissorTestEnable = true;
    rs.alphaBlendEnable = true;
    rs.separateAlphaBlendEnable = true;
    rs.srcBlend = Blend::SrcAlpha;
    rs.destBlend = Blend::InvSrcAlpha;
    rs.srcBlendAlpha = Blend::One;
    rs.destBlendAlpha = Blend::Zero;
    rs.blendOp = BlendOp::RevSubtract;
    rs.blendOpAlpha = BlendOp::Max;
    rs.blendFactor = std::array<float, 4>{0.25f, 0.5f, 0.75f, 1};
    rs.colorWriteMask = 0x9;
    rs.alphaToCoverageEnable = true;
    rs.alphaTestEnable = true;
    rs.alphaFunc = CompareFunc::GreaterEqual;
    rs.alphaRef = 0.5f;
    rs.stencilEnable = true;
    rs.twoSidedStencilMode = true;
    rs.stencilRef = 1;
    rs.stencilMask = 0xFFFFFFFF;
    rs.stencilWriteMask = 0xF0;
    rs.stencilFront = {CompareFunc::Always, StencilOp::Keep, StencilOp::Incr, StencilOp::Replace};
    rs.stencilBack = {CompareFunc::Never, StencilOp::Invert, StencilOp::DecrSat, StencilOp::Zero};
    rs.srgbWriteEnable = true;
    rs.multisampleEnable = false;
    rs.antialiasedLineEnable = true;
    rs.targetBlendEnable[0] = true;
    rs.targetColorWriteMask[2] = 0x3;
    PassTargets targets;
    targets.colorTargets = {{1, 3}, {1, -1}};
    targets.depthTarget = TargetBinding{2, -1};
    targets.clearColor = std::array<float, 4>{0, 0, 0, 0};
    targets.clearDepth = 1.0f;
    targets.clearStencil = 0;
    p.targets = targets;
    p.unsupported.push_back({{}, "asm pixel shader"});
    t.passes.push_back(p);
    PassDesc screen;
    screen.name = "";
    screen.targets = PassTargets{};
    t.passes.push_back(screen);
    e.techniques.push_back(t);
    TechniqueDesc empty;
    e.techniques.push_back(empty);

    e.hlsl.text = "float4x4 WVP : WorldViewProjection;\n\nfloat4 VS(float4 p : POSITION) : SV_Position\n{\n    return "
                  "mul(p, WVP) * 0.5;\n}\n";
    return e;
}

}  // namespace

TEST(JsonEffectWriter, EveryFieldRoundTrips) {
    EffectDesc original = everyField();
    std::string json = writeJsonEffect(original);
    auto r = parseJsonEffect(json, "every.json");
    ASSERT_TRUE(r.effect) << allDiagnostics(r) << json;
    EXPECT_TRUE(r.diagnostics.empty()) << allDiagnostics(r);
    EXPECT_EQ(test::describeDifference(original, *r.effect), "") << json;
    EXPECT_EQ(writeJsonEffect(*r.effect), json) << "writing the re-read model must give the same text";
}

TEST(JsonEffectWriter, TheComparisonNoticesAChangedField) {
    // Guards the round-trip tests: the equality helper must see a difference.
    EffectDesc a = everyField(), b = everyField();
    b.techniques[0].passes[0].renderState.stencilBack.depthFail = StencilOp::Keep;
    EXPECT_EQ(test::describeDifference(a, b),
              "techniques[0] (Main).passes[0] (P0).renderState.stencilBack.depthFail: DecrSat vs Keep");
    b = everyField();
    b.hlsl.text += "float extra;\n";
    EXPECT_NE(test::describeDifference(a, b), "");
    b = everyField();
    b.parameters[1].defaultValue->numbers[0] = 0.1f;  // float rounding of a double default
    EXPECT_NE(test::describeDifference(a, b), "");
}

TEST(JsonEffectWriter, NumbersKeepTheirExactValue) {
    EffectDesc e;
    ParameterDesc p;
    p.name = "P";
    p.type = {BaseType::Double, 1, 4};
    p.defaultValue = makeValue(p.type, {0.1, 1.0 / 3.0, -0.0, 5e-324});
    e.parameters.push_back(p);
    auto r = parseJsonEffect(writeJsonEffect(e), "n.json");
    ASSERT_TRUE(r.effect) << allDiagnostics(r);
    const auto& n = r.effect->parameters[0].defaultValue->numbers;
    ASSERT_EQ(n.size(), 4u);
    EXPECT_EQ(n[0], 0.1);
    EXPECT_EQ(n[1], 1.0 / 3.0);
    EXPECT_TRUE(std::signbit(n[2]));
    EXPECT_EQ(n[3], 5e-324);
}

TEST(JsonEffectWriter, WritesReadableJson) {
    std::string json = writeJsonEffect(everyField());
    EXPECT_NE(json.find("\"type\": \"float4x4\""), std::string::npos) << json;
    EXPECT_NE(json.find("\"type\": \"half3[4]\""), std::string::npos) << json;
    EXPECT_NE(json.find("\"cullMode\": \"CW\""), std::string::npos) << json;
    EXPECT_NE(json.find("\"borderColor\": [0.1, 0.2, 0.3, 1]"), std::string::npos) << "floats in shortest float form\n" << json;
    EXPECT_NE(json.find("      [1, 0, 0, 0],\n"), std::string::npos) << "matrix defaults as rows\n" << json;
    EXPECT_NE(json.find("\"color\": [{\"texture\": \"EnvCube\", \"layer\": 3}, \"EnvCube\"]"), std::string::npos) << json;
    EXPECT_NE(json.find("\"Geometry\": null"), std::string::npos) << json;
    EXPECT_EQ(json.back(), '\n');
}

TEST(JsonEffectWriter, CleansParserHlslIntoTheAuthorsCode) {
    EffectDesc e;
    // What the .fx parser hands over: #line directives, effect syntax blanked to spaces.
    e.hlsl.text = "#line 1 \"a.fx\"\n"
                  "float4 Tint : DIFFUSE                    \n"
                  "                         \n"
                  "       ;\n"
                  "\n\n\n"
                  "float  g = 1 ;   // keep  this  comment\n"
                  "#line 40 \"inc.fxh\"\n"
                  "    float4 f()   { return \"a   b\"; }\n"
                  "/* a   block\n"
                  "     comment */\n"
                  "\n";
    std::string json = writeJsonEffect(e);
    EXPECT_NE(json.find("  \"hlsl\": [\n"
                        "    \"float4 Tint : DIFFUSE;\",\n"
                        "    \"\",\n"
                        "    \"float g = 1 ; // keep  this  comment\",\n"
                        "    \"    float4 f() { return \\\"a   b\\\"; }\",\n"
                        "    \"/* a   block\",\n"
                        "    \"     comment */\"\n"
                        "  ]\n"),
              std::string::npos)
        << json;
}
