// Parameters, their types, semantics, annotations, default values, and the limits.
#include "parse_test_util.h"

#include "fxrt/model/host_semantics.h"

namespace fxrt {
namespace {

const ParameterDesc& param(const EffectDesc& e, const std::string& name) {
    static ParameterDesc none;
    uint32_t i = e.findParameter(name);
    EXPECT_NE(i, kNoIndex) << "no parameter " << name;
    return i == kNoIndex ? none : e.parameters[i];
}

TEST(Parameters, EveryTypeKind) {
    EffectDesc e = test::parseOk(
        "float f; float3 v3; float4x4 m; float3x4 m34; int i; int2 i2; uint u; bool b; bool4 b4; half h;\n"
        "half2 h2; double d; matrix mx; matrix<float, 3, 3> m33; vector<int, 2> vi; dword dw; float4 arr[8];\n"
        "float2 grid[2][3]; unsigned int ui;\n");
    auto is = [&](const char* n, BaseType base, int rows, int cols, int array = 0) {
        const ValueType& t = param(e, n).type;
        EXPECT_EQ(t.base, base) << n;
        EXPECT_EQ(t.rows, rows) << n;
        EXPECT_EQ(t.columns, cols) << n;
        EXPECT_EQ(t.arraySize, uint32_t(array)) << n;
    };
    is("f", BaseType::Float, 1, 1);
    is("v3", BaseType::Float, 1, 3);
    is("m", BaseType::Float, 4, 4);
    is("m34", BaseType::Float, 3, 4);
    is("i", BaseType::Int, 1, 1);
    is("i2", BaseType::Int, 1, 2);
    is("u", BaseType::UInt, 1, 1);
    is("b", BaseType::Bool, 1, 1);
    is("b4", BaseType::Bool, 1, 4);
    is("h", BaseType::Half, 1, 1);
    is("h2", BaseType::Half, 1, 2);
    is("d", BaseType::Double, 1, 1);
    is("mx", BaseType::Float, 4, 4);
    is("m33", BaseType::Float, 3, 3);
    is("vi", BaseType::Int, 1, 2);
    is("dw", BaseType::UInt, 1, 1);
    is("arr", BaseType::Float, 1, 4, 8);
    is("grid", BaseType::Float, 1, 2, 6);
    is("ui", BaseType::UInt, 1, 1);
    EXPECT_EQ(e.parameters.size(), 19u);
}

TEST(Parameters, ModifiersSemanticsAndLocations) {
    EffectDesc e = test::parseOk(
        "shared float4x4 WVP : WORLDVIEWPROJECTION;\nuniform float Time : TIME;\nextern float4 Tint : register(c3);\n"
        "static const float kPi = 3.14159;\nconst float kE = 2.71;\nstatic float s_scratch;\n");
    EXPECT_TRUE(param(e, "WVP").shared);
    EXPECT_EQ(param(e, "WVP").semantic, "WORLDVIEWPROJECTION");
    EXPECT_EQ(param(e, "WVP").location, (SourceLocation{"fx/test.fx", 1, 17}));
    EXPECT_EQ(param(e, "Time").semantic, "TIME");
    EXPECT_EQ(param(e, "Tint").semantic, "");
    EXPECT_EQ(e.findParameter("kPi"), kNoIndex);  // static/const globals are HLSL, not parameters
    EXPECT_EQ(e.findParameter("kE"), kNoIndex);
    EXPECT_EQ(e.findParameter("s_scratch"), kNoIndex);
    EXPECT_EQ(e.parameters.size(), 3u);
}

TEST(Parameters, DefaultValueForms) {
    EffectDesc e = test::parseOk(
        "float a = 1.0;\nfloat4 b = {1, 0, 0, 1};\nfloat4 c = float4(0.5f, -1, 2e1, .25);\nfloat3 d = 2;\n"
        "bool e = true;\nint f = 0x10;\nfloat2 g[2] = { {1, 2}, {3, 4}, };\nfloat h[] = {1, 2, 3};\n"
        "float4x4 I = {1,0,0,0, 0,1,0,0, 0,0,1,0, 0,0,0,1};\nstatic const float K = 2;\nfloat k = K * 3 + (1 - 0.5);\n"
        "string s = \"hello \" \"world\";\nhalf hh = 1.5h;\nfloat neg = -(2);\n");
    EXPECT_EQ(param(e, "a").defaultValue->numbers, std::vector<double>{1.0});
    EXPECT_EQ(param(e, "b").defaultValue->numbers, (std::vector<double>{1, 0, 0, 1}));
    EXPECT_EQ(param(e, "c").defaultValue->numbers, (std::vector<double>{0.5, -1, 20, 0.25}));
    EXPECT_EQ(param(e, "d").defaultValue->numbers, (std::vector<double>{2, 2, 2}));
    EXPECT_EQ(param(e, "e").defaultValue->numbers, std::vector<double>{1});
    EXPECT_EQ(param(e, "f").defaultValue->numbers, std::vector<double>{16});
    EXPECT_EQ(param(e, "g").defaultValue->numbers, (std::vector<double>{1, 2, 3, 4}));
    EXPECT_EQ(param(e, "h").type.arraySize, 3u);
    EXPECT_EQ(param(e, "h").defaultValue->numbers, (std::vector<double>{1, 2, 3}));
    EXPECT_EQ(param(e, "I").defaultValue->numbers.size(), 16u);
    EXPECT_EQ(param(e, "I").defaultValue->numbers[5], 1.0);
    EXPECT_EQ(param(e, "k").defaultValue->numbers, std::vector<double>{6.5});
    EXPECT_EQ(param(e, "s").type.base, BaseType::String);
    EXPECT_EQ(param(e, "s").defaultValue->text, "hello world");
    EXPECT_EQ(param(e, "hh").defaultValue->numbers, std::vector<double>{1.5});
    EXPECT_EQ(param(e, "neg").defaultValue->numbers, std::vector<double>{-2});
    EXPECT_EQ(param(e, "b").defaultValue->type, param(e, "b").type);
}

TEST(Parameters, WrongDefaultCountIsAnError) {
    LoadResult r = test::parseFx("float4 c = {1, 2, 3};\n");
    EXPECT_EQ(test::firstError(r), "fx/test.fx:1:8: error: default value of 'c' has 3 values, its type float4 needs 4");
    LoadResult notConstant = test::parseFx("float4 c = someFunction(1);\n");
    EXPECT_EQ(test::firstError(notConstant),
              "fx/test.fx:1:12: error: cannot evaluate the default value of 'c': 'someFunction' is not a constant");
}

TEST(Annotations, EveryAnnotationType) {
    EffectDesc e = test::parseOk(
        "float Shininess <\n"
        "  string UIName = \"Shininess\";\n  string UIWidget = \"slider\";\n  float UIMin = 1.0; float UIMax = 128;\n"
        "  int UISteps = 127;\n  bool UIVisible = false;\n  float3 Axis = {0, 1, 0};\n  int2 Dims = int2(512, 256);\n"
        "  float4 Colour = float4(1, 0.5, 0, 1);\n  float2 List[2] = {1, 2, 3, 4};\n  half H = 0.5;\n"
        "  string Joined = \"a\" \"b\";\n> = 30.0;\n");
    const auto& a = param(e, "Shininess").annotations;
    ASSERT_EQ(a.size(), 12u);
    EXPECT_EQ(findAnnotation(a, "UIName")->value.text, "Shininess");
    EXPECT_EQ(findAnnotation(a, "UIName")->value.type.base, BaseType::String);
    EXPECT_EQ(findAnnotation(a, "UIMin")->value.numbers, std::vector<double>{1.0});
    EXPECT_EQ(findAnnotation(a, "UISteps")->value.type.base, BaseType::Int);
    EXPECT_EQ(findAnnotation(a, "UIVisible")->value.numbers, std::vector<double>{0});
    EXPECT_EQ(findAnnotation(a, "UIVisible")->value.type.base, BaseType::Bool);
    EXPECT_EQ(findAnnotation(a, "Axis")->value.numbers, (std::vector<double>{0, 1, 0}));
    EXPECT_EQ(findAnnotation(a, "Dims")->value.numbers, (std::vector<double>{512, 256}));
    EXPECT_EQ(findAnnotation(a, "Colour")->value.type.columns, 4);
    EXPECT_EQ(findAnnotation(a, "List")->value.type.arraySize, 2u);
    EXPECT_EQ(findAnnotation(a, "List")->value.numbers.size(), 4u);
    EXPECT_EQ(findAnnotation(a, "H")->value.type.base, BaseType::Half);
    EXPECT_EQ(findAnnotation(a, "Joined")->value.text, "ab");
    EXPECT_EQ(findAnnotation(a, "axis")->location, (SourceLocation{"fx/test.fx", 7, 10}));
    EXPECT_EQ(param(e, "Shininess").defaultValue->numbers, std::vector<double>{30});
}

TEST(Annotations, BadAnnotationsAreErrors) {
    EXPECT_EQ(test::firstError(test::parseFx("float x < float2 A = {1, 2, 3}; >;\n")),
              "fx/test.fx:1:22: error: annotation 'A' of type float2 needs 2 values, found 3");
    EXPECT_EQ(test::firstError(test::parseFx("float x < string S = 3; >;\n")),
              "fx/test.fx:1:22: error: annotation 'S' is a string, its value is not");
    EXPECT_EQ(test::firstError(test::parseFx("float x < widget W = 3; >;\n")),
              "fx/test.fx:1:11: error: expected an annotation type (string, bool, int, float, float4, ...), found 'widget'");
}

TEST(Annotations, EffectLevelFromStandardsGlobal) {
    EffectDesc e = test::parseOk("float Script : STANDARDSGLOBAL < string ScriptClass = \"object\"; > = 0.8;\n");
    ASSERT_EQ(e.annotations.size(), 1u);
    EXPECT_EQ(e.annotations[0].value.text, "object");
}

TEST(Parameters, DuplicateNamesAreErrors) {
    LoadResult r = test::parseFx("float a;\ntexture a;\n");
    EXPECT_EQ(test::firstError(r), "fx/test.fx:2:9: error: 'a' is already declared at fx/test.fx:1:7");
    LoadResult techniques = test::parseFx("technique T { }\ntechnique T { }\n");
    EXPECT_EQ(test::firstError(techniques), "fx/test.fx:2:11: error: technique 'T' is already declared at fx/test.fx:1:11");
}

TEST(Limits, CountsSizesAndNesting) {
    LoadOptions options;
    options.limits.maxParameters = 2;
    EXPECT_NE(test::firstError(test::parseFx("float a; float b; float c;", nullptr, options)).find("more than 2 global"),
              std::string::npos);
    options = {};
    options.limits.maxArraySize = 16;
    EXPECT_EQ(test::firstError(test::parseFx("float4 big[17];", nullptr, options)),
              "fx/test.fx:1:12: error: array 'big' has more than 16 elements (limit)");
    options = {};
    options.limits.maxAnnotationsPerItem = 1;
    EXPECT_NE(test::firstError(test::parseFx("float a < int x = 1; int y = 2; >;", nullptr, options)).find("more than 1 annotations"),
              std::string::npos);
    options = {};
    options.limits.maxStringBytes = 4;
    EXPECT_NE(test::firstError(test::parseFx("string s = \"too long\";", nullptr, options)).find("limit of 4 bytes"),
              std::string::npos);
    options = {};
    options.limits.maxNestingDepth = 3;
    EXPECT_NE(test::firstError(test::parseFx("void f() { { { { } } } }", nullptr, options)).find("nested too deeply"),
              std::string::npos);
    options = {};
    options.limits.maxTechniques = 1;
    EXPECT_NE(test::firstError(test::parseFx("technique A {} technique B {}", nullptr, options)).find("more than 1 techniques"),
              std::string::npos);
    options = {};
    options.limits.maxPassesPerTechnique = 1;
    EXPECT_NE(test::firstError(test::parseFx("technique A { pass a {} pass b {} }", nullptr, options)).find("more than 1 passes"),
              std::string::npos);
}

TEST(Textures, D3D9DeclarationsAndResourceNames) {
    EffectDesc e = test::parseOk(
        "texture Diffuse < string ResourceName = \"tex/diffuse.png\"; >;\ntextureCUBE Env < string name = \"sky.dds\"; >;\n"
        "texture Sky < string type = \"CUBE\"; string ResourceFile = \"sky2.dds\"; >;\ntexture2D Plain;\ntexture3D Volume;\n");
    ASSERT_EQ(e.textures.size(), 5u);
    EXPECT_EQ(e.textures[0].resourceFile, "tex/diffuse.png");
    EXPECT_EQ(e.textures[0].kind, TextureKind::Unspecified);
    EXPECT_EQ(e.textures[1].kind, TextureKind::TextureCube);
    EXPECT_EQ(e.textures[1].resourceFile, "sky.dds");
    EXPECT_EQ(e.textures[2].kind, TextureKind::TextureCube);
    EXPECT_EQ(e.textures[2].resourceFile, "sky2.dds");
    EXPECT_EQ(e.textures[3].kind, TextureKind::Texture2D);
    EXPECT_EQ(e.textures[4].kind, TextureKind::Texture3D);
    EXPECT_TRUE(e.parameters.empty());
}

TEST(Textures, ResourcePathsOutsideTheSandboxAreRefused) {
    EXPECT_EQ(test::firstError(test::parseFx("texture T < string ResourceName = \"../../etc/passwd\"; >;")),
              "fx/test.fx:1:20: error: texture file \"../../etc/passwd\" is outside the sandbox root and the asset "
              "folders (allowPathsOutside is off; --root DIR moves the root)");
    EXPECT_NE(test::firstError(test::parseFx("texture T < string ResourceName = \"/abs.png\"; >;")).find("outside"),
              std::string::npos);
    LoadOptions options;
    options.assetDirs = {"assets"};
    EXPECT_EQ(test::firstError(test::parseFx("texture T < string ResourceName = \"../assets/a.png\"; >;", nullptr, options)), "");
    options = {};
    options.allowPathsOutside = true;
    EXPECT_EQ(test::firstError(test::parseFx("texture T < string ResourceName = \"/abs.png\"; >;", nullptr, options)), "");
}

// DigitalRune packs host values into plain vectors and names them by macro (`float4
// AOParameters1; #define ViewportSize AOParameters1.xy`): a macro whose name is a host name
// and whose body is a parameter or contiguous components of one binds those components only.
TEST(Parameters, AMacroNamingAParametersComponentsByAHostNameBindsThoseComponents) {
    EffectDesc e = test::parseOk(
        "float4 AOParameters1;\n#define ViewportSize AOParameters1.xy\n#define Far AOParameters1.z\n"
        "float4 Packed = float4(1, 2, 3, 4);\n#define fTime Packed.w\n"
        "float4 Camera;\n#define g_vEyePt Camera.rgb\n"
        "float2 Whole;\n#define ScreenSize Whole\n"
        "float4 Narrow;\n#define VIEWPORTPIXELSIZE Narrow.x\n"
        "float4 Crossed;\n#define LightDirection Crossed.zyx\n"
        "float4 Semantic : MYVALUE;\n#define CameraPosition Semantic.xyz\n"
        "float4 Plain;\n#define Radius Plain.x\n#define TIME(x) Plain.x\n"
        "float4x4 Transform;\n#define g_mWorld Transform\n");
    const auto& viewport = param(e, "AOParameters1").hostBinding;
    ASSERT_TRUE(viewport);
    EXPECT_EQ(viewport->value, HostValue::ViewportSize);
    EXPECT_EQ(viewport->source, HostBindingSource::Macro);
    EXPECT_EQ(viewport->macro, "ViewportSize");
    EXPECT_EQ(viewport->firstComponent, 0);
    EXPECT_EQ(viewport->componentCount, 2) << ".zw (Far, MaxAO in SaoFilter) stay the author's";
    const auto& time = param(e, "Packed").hostBinding;
    ASSERT_TRUE(time) << "a default does not stop it: the host owns the named components";
    EXPECT_EQ(time->value, HostValue::Time);
    EXPECT_EQ(time->firstComponent, 3);
    EXPECT_EQ(time->componentCount, 1);
    const auto& eye = param(e, "Camera").hostBinding;
    ASSERT_TRUE(eye) << "rgba swizzles too";
    EXPECT_EQ(eye->value, HostValue::CameraPosition);
    EXPECT_EQ(eye->componentCount, 3);
    const auto& whole = param(e, "Whole").hostBinding;
    ASSERT_TRUE(whole);
    EXPECT_EQ(whole->value, HostValue::ViewportSize);
    EXPECT_TRUE(whole->wholeParameter());
    const auto& world = param(e, "Transform").hostBinding;
    ASSERT_TRUE(world);
    EXPECT_EQ(world->value, HostValue::World);
    EXPECT_FALSE(param(e, "Narrow").hostBinding) << "one component cannot hold a width and a height";
    EXPECT_FALSE(param(e, "Crossed").hostBinding) << "not contiguous and in order";
    EXPECT_FALSE(param(e, "Semantic").hostBinding) << "its semantic says what it is";
    EXPECT_FALSE(param(e, "Plain").hostBinding) << "no host name; a function-like macro is no alias";
}

// A parameter bound in part is previewed whole (the host then sets its bound components every
// frame); one the host sets whole is not previewed.
TEST(Parameters, APartlyBoundParameterIsPreviewedAndAWhollyBoundOneIsNot) {
    EffectDesc e = test::parseOk("float4 P;\n#define ViewportSize P.xy\nfloat2 Q;\n#define ScreenSize Q\n");
    const auto preview = previewValue(param(e, "P"));
    ASSERT_TRUE(preview);
    EXPECT_EQ(preview->size(), 4u);
    EXPECT_FALSE(previewValue(param(e, "Q")));
}

}  // namespace
}  // namespace fxrt
