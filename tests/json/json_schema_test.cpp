// effects/fxrt-effect.schema.json stays true to the loader: its enum lists are the model's
// canonical names, what writeJsonEffect emits validates against it, every shipped .json
// validates, and the validator rejects what the schema forbids. The validator is a real one:
// python3-jsonschema (Draft 2020-12) through tests/schema/validate_json.py.
#include <gtest/gtest.h>

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include <nlohmann/json.hpp>

#include "fxrt/model/enums.h"
#include "fxrt/parse/json_effect.h"
#include "run_process.h"

using namespace fxrt;
using nlohmann::json;

namespace {

std::string readText(const std::filesystem::path& path) {
    std::ifstream in(path, std::ios::binary);
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
}

const json& schema() {
    static const json s = json::parse(readText(std::filesystem::path(FXRT_SOURCE_DIR) / "effects/fxrt-effect.schema.json"));
    return s;
}

struct Validation {
    int exitCode = -1;
    std::string report;  // one "document: /pointer: message" line per violation
};

// Validates `documents` against the effect schema with python3-jsonschema.
Validation validate(const std::vector<json>& documents) {
    namespace fs = std::filesystem;
    const fs::path dir = fs::temp_directory_path() / ("fxrt_schema_" + std::to_string(::getpid()));
    fs::create_directories(dir);
    std::vector<std::string> args = {std::string(FXRT_SOURCE_DIR) + "/tests/schema/validate_json.py",
                                     std::string(FXRT_SOURCE_DIR) + "/effects/fxrt-effect.schema.json"};
    for (size_t i = 0; i < documents.size(); ++i) {
        const fs::path file = dir / ("document" + std::to_string(i) + ".json");
        std::ofstream(file) << documents[i].dump(2);
        args.push_back(file.string());
    }
    ProcessResult r = runProgram(FXRT_PYTHON3, args);
    fs::remove_all(dir);
    return {r.exitCode, r.err + r.out};
}

template <class E> void expectEnumMatches(const char* name) {
    ASSERT_TRUE(schema()["$defs"].contains(name)) << "schema has no $defs/" << name;
    std::vector<std::string> inSchema = schema()["$defs"][name]["enum"];
    std::vector<std::string> inModel;
    for (auto n : enumNames<E>()) inModel.emplace_back(n);
    EXPECT_EQ(inSchema, inModel) << "$defs/" << name << " differs from enumNames<" << name << ">()";
}

}  // namespace

TEST(JsonSchema, EnumListsAreTheModelsCanonicalNames) {
    expectEnumMatches<TextureKind>("TextureKind");
    expectEnumMatches<RenderTargetKind>("RenderTargetKind");
    expectEnumMatches<PixelFormat>("PixelFormat");
    expectEnumMatches<Filter>("Filter");
    expectEnumMatches<AddressMode>("AddressMode");
    expectEnumMatches<CompareFunc>("CompareFunc");
    expectEnumMatches<CullMode>("CullMode");
    expectEnumMatches<FillMode>("FillMode");
    expectEnumMatches<Blend>("Blend");
    expectEnumMatches<BlendOp>("BlendOp");
    expectEnumMatches<StencilOp>("StencilOp");
    expectEnumMatches<ShaderStage>("ShaderStage");
    expectEnumMatches<ShaderSourceKind>("ShaderSourceKind");
    expectEnumMatches<TechniqueSyntax>("TechniqueSyntax");
}

TEST(JsonSchema, TheValidatorRejectsWhatTheSchemaForbids) {
    auto bad = json::parse(R"({"paramters": [], "samplers": [{"name": "S", "addressU": "Boarder"}],
        "techniques": [{"passes": [{"shaders": {"Vertx": {"entry": "VS"}}, "renderState": {"colorWriteMask": 16}}]}],
        "parameters": [{"name": "P", "type": "float5"}]})");
    const Validation v = validate({bad});
    const std::string& all = v.report;
    EXPECT_EQ(v.exitCode, 1) << all;
    EXPECT_NE(all.find("'paramters' was unexpected"), std::string::npos) << all;
    EXPECT_NE(all.find("/samplers/0/addressU: 'Boarder' is not one of"), std::string::npos) << all;
    EXPECT_NE(all.find("'Vertx'"), std::string::npos) << all;
    EXPECT_NE(all.find("/techniques/0/passes/0/renderState/colorWriteMask: 16 is greater than the maximum"), std::string::npos) << all;
    EXPECT_NE(all.find("/parameters/0/type: 'float5' does not match"), std::string::npos) << all;
}

TEST(JsonSchema, WhatTheWriterEmitsValidates) {
    // A model using every section, written and checked against the schema.
    EffectDesc e;
    ParameterDesc p;
    p.name = "WVP";
    p.type = {BaseType::Float, 4, 4};
    p.defaultValue = Value{p.type, std::vector<double>(16, 0.5), ""};
    p.annotations.push_back({"UIName", Value{{BaseType::String}, {}, "x"}, {}});
    p.annotations.push_back({"Both", Value{{BaseType::Float, 1, 2}, {1, 2}, "t"}, {}});
    e.parameters.push_back(p);
    TextureDesc t;
    t.name = "Cube";
    t.kind = TextureKind::TextureCube;
    t.renderTarget = RenderTargetDesc{RenderTargetKind::Color, PixelFormat::RGBA8, 64, 64, {1, 1}, false, 6, 1};
    e.textures.push_back(t);
    SamplerDesc s;
    s.name = "S";
    s.texture = 0;
    s.addressU = AddressMode::Border;
    s.borderColor = std::array<float, 4>{0, 0, 0, 0};
    s.comparisonFunc = CompareFunc::Less;
    e.samplers.push_back(s);
    TechniqueDesc tech;
    tech.name = "T";
    tech.syntax = TechniqueSyntax::D3D10;
    PassDesc pass;
    pass.name = "P";
    pass.shaders.push_back({ShaderStage::Vertex, ShaderSourceKind::Hlsl, "VS", "vs_4_0", parseShaderProfile("vs_4_0"), {"1"}, {}});
    pass.shaders.push_back({ShaderStage::Pixel, ShaderSourceKind::Null, "", "", std::nullopt, {}, {}});
    pass.renderState.cullMode = CullMode::None;
    pass.renderState.stencilBack.func = CompareFunc::Always;
    pass.renderState.colorWriteMask = 15;
    pass.targets = PassTargets{{{0, 2}}, std::nullopt, std::array<float, 4>{0, 0, 0, 1}, 1.0f, 0};
    pass.unsupported.push_back({{}, "reason"});
    tech.passes.push_back(pass);
    e.techniques.push_back(tech);
    e.hlsl.text = "float4x4 WVP;\n";
    auto document = json::parse(writeJsonEffect(e));
    const Validation v = validate({document});
    EXPECT_EQ(v.exitCode, 0) << v.report << document.dump(2);
}

TEST(JsonSchema, EveryShippedJsonEffectValidatesAndLoads) {
    namespace fs = std::filesystem;
    std::vector<json> documents;
    for (const auto& entry : fs::directory_iterator(fs::path(FXRT_SOURCE_DIR) / "effects")) {
        if (entry.path().extension() != ".json" || entry.path().filename() == "fxrt-effect.schema.json") continue;
        std::string text = readText(entry.path());
        auto document = json::parse(text, nullptr, false);
        ASSERT_FALSE(document.is_discarded()) << entry.path() << " is not JSON";
        documents.push_back(document);
        auto loaded = parseJsonEffect(text, entry.path().string());
        EXPECT_TRUE(loaded.effect) << entry.path() << " does not load";
        for (const auto& d : loaded.diagnostics.items()) ADD_FAILURE() << formatGcc(d);
    }
    ASSERT_GE(documents.size(), 4u) << "the shipped JSON effects";
    const Validation v = validate(documents);
    EXPECT_EQ(v.exitCode, 0) << v.report;
}
