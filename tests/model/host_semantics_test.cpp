// Which parameters the host binds, and to what: by semantic (DXSDK / SAS spellings), else by
// the names D3D hosts set (XNA's "World", DXSDK's "g_mWorldViewProjection", "matViewProj").
#include <gtest/gtest.h>

#include <cmath>

#include "fxrt/model/host_semantics.h"

namespace fxrt {
namespace {

ParameterDesc param(std::string name, std::string semantic, uint8_t rows = 4, uint8_t columns = 4) {
    ParameterDesc p;
    p.name = std::move(name);
    p.semantic = std::move(semantic);
    p.type.rows = rows;
    p.type.columns = columns;
    p.hostBinding = hostBindingFor(p);  // as the loader resolves it
    return p;
}

struct Row {
    const char* text;
    HostValue value;
    MatrixVariant variant;
};

TEST(HostSemantics, SemanticSpellingsParse) {
    const Row rows[] = {
        {"WORLD", HostValue::World, MatrixVariant::Plain},
        {"World", HostValue::World, MatrixVariant::Plain},
        {"WorldInverseTranspose", HostValue::World, MatrixVariant::InverseTranspose},
        {"WorldIT", HostValue::World, MatrixVariant::InverseTranspose},
        {"ViewI", HostValue::View, MatrixVariant::Inverse},
        {"VIEWINVERSE", HostValue::View, MatrixVariant::Inverse},
        {"VIEWINV", HostValue::View, MatrixVariant::Inverse},  // the DXSDK's StateManager
        {"WorldInvTranspose", HostValue::World, MatrixVariant::InverseTranspose},
        {"WORLDINVTRANS", HostValue::World, MatrixVariant::InverseTranspose},
        {"ProjectionTranspose", HostValue::Projection, MatrixVariant::Transpose},
        {"WorldViewProjection", HostValue::WorldViewProjection, MatrixVariant::Plain},
        {"WORLDVIEWPROJ", HostValue::WorldViewProjection, MatrixVariant::Plain},
        {"WorldViewProjectionInverse", HostValue::WorldViewProjection, MatrixVariant::Inverse},
        {"ViewProjection", HostValue::ViewProjection, MatrixVariant::Plain},
        {"WorldViewT", HostValue::WorldView, MatrixVariant::Transpose},
        {"CameraPosition", HostValue::CameraPosition, MatrixVariant::Plain},
        {"ViewPosition", HostValue::CameraPosition, MatrixVariant::Plain},
        {"Time", HostValue::Time, MatrixVariant::Plain},
        {"ElapsedTime", HostValue::ElapsedTime, MatrixVariant::Plain},
        {"ViewportPixelSize", HostValue::ViewportSize, MatrixVariant::Plain},
        {"VIEWPORTSIZE", HostValue::ViewportSize, MatrixVariant::Plain},
        {"CameraFar", HostValue::CameraFar, MatrixVariant::Plain},
        {"DirectionalLightDirection", HostValue::LightDirection, MatrixVariant::Plain},
        {"ParaboloidBasis", HostValue::ParaboloidBasis, MatrixVariant::Plain},
    };
    for (const Row& r : rows) {
        auto b = parseHostSemantic(r.text);
        ASSERT_TRUE(b) << r.text << " was not recognised";
        EXPECT_EQ(int(b->value), int(r.value)) << r.text;
        EXPECT_EQ(int(b->variant), int(r.variant)) << r.text;
        EXPECT_EQ(b->source, HostBindingSource::Semantic);
    }
    for (const char* bad : {"", "COLOR0", "WORLDX", "Worl", "TIMEI", "IT", "EYEPT", "DIFFUSE", "INV", "TIMEINV"})
        EXPECT_FALSE(parseHostSemantic(bad)) << bad;
}

TEST(HostSemantics, NamesD3DHostsSetAreBoundWhenThereIsNoSemantic) {
    const Row rows[] = {
        {"World", HostValue::World, MatrixVariant::Plain},
        {"worldViewProjection", HostValue::WorldViewProjection, MatrixVariant::Plain},
        {"g_mWorldViewProjection", HostValue::WorldViewProjection, MatrixVariant::Plain},
        {"g_mWorld", HostValue::World, MatrixVariant::Plain},
        {"matViewProj", HostValue::ViewProjection, MatrixVariant::Plain},
        {"xWorld", HostValue::World, MatrixVariant::Plain},
        {"ViewMatrix", HostValue::View, MatrixVariant::Plain},
        {"inverseWorld", HostValue::World, MatrixVariant::Inverse},
        {"WorldInvTrans", HostValue::World, MatrixVariant::InverseTranspose},
        {"InvView", HostValue::View, MatrixVariant::Inverse},
        {"gWVP", HostValue::WorldViewProjection, MatrixVariant::Plain},
    };
    for (const Row& r : rows) {
        auto b = hostBindingFor(param(r.text, ""));
        ASSERT_TRUE(b) << r.text << " was not bound";
        EXPECT_EQ(int(b->value), int(r.value)) << r.text;
        EXPECT_EQ(int(b->variant), int(r.variant)) << r.text;
        EXPECT_EQ(b->source, HostBindingSource::Name) << r.text;
    }
    auto eye = hostBindingFor(param("g_vEyePt", "", 1, 3));
    ASSERT_TRUE(eye);
    EXPECT_EQ(eye->value, HostValue::CameraPosition);
    auto time = hostBindingFor(param("fTime", "", 1, 1));
    ASSERT_TRUE(time);
    EXPECT_EQ(time->value, HostValue::Time);
    // One pixel in texture coordinates (SMAA's PixelSize, blur offsets): 1/width, 1/height.
    for (const char* name : {"PixelSize", "g_PixelSize", "TexelSize", "InvViewportSize", "g_vInvScreenSize"}) {
        auto texel = hostBindingFor(param(name, "", 1, 2));
        ASSERT_TRUE(texel) << name;
        EXPECT_EQ(texel->value, HostValue::TexelSize) << name;
    }
    EXPECT_FALSE(hostBindingFor(param("PixelSize", "", 1, 1))) << "a float cannot hold both sizes";
    // Not host names: other words, lower-case Hungarian letters glued to a word, wrong types.
    for (const char* name : {"Worldly", "mirror", "matrix", "myWorld", "LightViewProj2", "Bones"})
        EXPECT_FALSE(hostBindingFor(param(name, ""))) << name;
    EXPECT_FALSE(hostBindingFor(param("World", "", 1, 4))) << "a float4 named World is not a matrix";
}

// Post-process samples divide texel coordinates by the size of the target they draw
// (DXSDK GPUSpectrogram's `float2 g_TextureSize;`, set by the application): a previewing
// host gives the viewport's, as for ScreenSize.
TEST(HostSemantics, TextureSizeNamesAreTheViewportSize) {
    for (const char* name : {"g_TextureSize", "TextureSize", "TexSize", "g_TexSize", "ScreenSize"}) {
        auto b = hostBindingFor(param(name, "", 1, 2));
        ASSERT_TRUE(b) << name << " was not bound";
        EXPECT_EQ(b->value, HostValue::ViewportSize) << name;
        EXPECT_EQ(b->source, HostBindingSource::Name) << name;
    }
    ParameterDesc authored = param("g_TextureSize", "", 1, 2);
    authored.defaultValue = Value{authored.type, {512.0, 256.0}, ""};
    EXPECT_FALSE(hostBindingFor(authored)) << "the author's default stands";
    EXPECT_FALSE(hostBindingFor(param("TextureSize", "", 1, 1))) << "a float is no width and height";
    EXPECT_FALSE(hostBindingFor(param("TextureSize", "TEXTURESIZE", 1, 2))) << "a name only, not a semantic";
    for (const char* name : {"halfPixel", "HalfPixel", "HalfTexel", "g_vHalfPixel"}) {
        auto b = hostBindingFor(param(name, "", 1, 2));
        ASSERT_TRUE(b) << name << " was not bound";
        EXPECT_EQ(b->value, HostValue::HalfTexelSize) << name;
    }
}

TEST(HostSemantics, ASemanticOrADefaultDecidesBeforeTheName) {
    // A semantic the host does not know keeps the parameter the user's, whatever its name.
    EXPECT_FALSE(hostBindingFor(param("World", "ShadowTransform")));
    ParameterDesc withDefault = param("View", "");
    withDefault.defaultValue = Value{withDefault.type, std::vector<double>(16, 0.0), ""};
    EXPECT_FALSE(hostBindingFor(withDefault)) << "the author's default stands";
    ParameterDesc basis = param("ParaboloidBasis", "");
    basis.defaultValue = withDefault.defaultValue;
    EXPECT_TRUE(hostBindingFor(basis)) << "ParaboloidBasis is bound by name as it always was";
}

TEST(HostSemantics, FxComposerLightsAreBoundThroughTheirObjectAnnotation) {
    ParameterDesc dir = param("Lamp0Dir", "Direction", 1, 3);
    Annotation object;
    object.name = "Object";
    object.value.type.base = BaseType::String;
    object.value.text = "DirectionalLight0";
    dir.annotations.push_back(object);
    auto b = hostBindingFor(dir);
    ASSERT_TRUE(b);
    EXPECT_EQ(b->value, HostValue::LightDirection);
    EXPECT_FALSE(hostBindingFor(param("SurfaceDir", "Direction", 1, 3))) << "no light object: the user's";
}

TEST(HostSemantics, NearMissesOfBoundSemanticsAreReportedAndOtherSemanticsAreNot) {
    EXPECT_EQ(likelyMisspeltHostSemantic("WorldViewProjecton"), "WORLDVIEWPROJECTION");
    EXPECT_EQ(likelyMisspeltHostSemantic("WorldInversTranspose"), "WORLDINVERSETRANSPOSE");
    EXPECT_EQ(likelyMisspeltHostSemantic("CameraPositon"), "CAMERAPOSITION");
    for (const char* fine : {"WorldViewProjection", "Diffuse", "SpecularPower", "Position", "MyOwnThing", "Wind", "FogColor",
                             "TEXCOORD0"})
        EXPECT_EQ(likelyMisspeltHostSemantic(fine), "") << fine;
}

TEST(HostSemantics, CanonicalNamesIncludeTheVariant) {
    EXPECT_EQ(hostSemanticName({HostValue::WorldViewProjection, MatrixVariant::Inverse}), "WORLDVIEWPROJECTIONINVERSE");
    EXPECT_EQ(hostSemanticName({HostValue::Time}), "TIME");
    EXPECT_FALSE(hostSemanticTable().empty());
}

}  // namespace
}  // namespace fxrt

namespace fxrt {
namespace {

TEST(HostSemantics, TheHostsLightGivesWayToTheAuthorsDefault) {
    ParameterDesc color = param("LampColor", "LightColor", 1, 3);
    EXPECT_TRUE(hostBindingFor(color)) << "no default: the host's light";
    color.defaultValue = Value{color.type, {1.0, 0.97, 0.9}, ""};
    EXPECT_FALSE(hostBindingFor(color)) << "the author's light stands";
    ParameterDesc camera = param("Eye", "CameraPosition", 1, 3);
    camera.defaultValue = Value{camera.type, {0, 0, 5}, ""};
    EXPECT_TRUE(hostBindingFor(camera)) << "a camera default is only a placeholder: the host's camera wins";
}

TEST(HostSemantics, SceneInputTexturesByTheNamesAndSemanticsPostProcessingHostsUse) {
    auto texture = [](std::string name, std::string semantic = "") {
        TextureDesc t;
        t.name = std::move(name);
        t.semantic = std::move(semantic);
        return t;
    };
    for (const char* name : {"SourceTexture", "SceneTexture", "g_txSceneColor", "g_txSrcColor", "ScreenTexture", "texScene",
                             "InputTexture", "BackBuffer"})
        EXPECT_TRUE(isSceneInputTexture(texture(name))) << name;
    EXPECT_TRUE(isSceneInputTexture(texture("Input", "SOURCETEXTURE")));
    for (const char* name : {"DiffuseTexture", "NormalMap", "Texture", "SourceTextureSize", "tsceneless", "BloomTexture"})
        EXPECT_FALSE(isSceneInputTexture(texture(name))) << name;
    TextureDesc withFile = texture("SceneTexture");
    withFile.resourceFile = "scene.png";
    EXPECT_FALSE(isSceneInputTexture(withFile)) << "a file of its own";
    TextureDesc target = texture("SceneTexture");
    target.renderTarget = RenderTargetDesc{};
    EXPECT_FALSE(isSceneInputTexture(target)) << "a render target the effect draws itself";
    TextureDesc cube = texture("SceneTexture");
    cube.kind = TextureKind::TextureCube;
    EXPECT_FALSE(isSceneInputTexture(cube));
}

TEST(HostSemantics, PreviewValuesFillWhatTheApplicationWouldHaveSet) {
    ParameterDesc matrix = param("ShadowMatrix", "");
    auto identity = previewValue(matrix);
    ASSERT_TRUE(identity);
    EXPECT_EQ((*identity)[0], 1.0);
    EXPECT_EQ((*identity)[1], 0.0);
    EXPECT_EQ((*identity)[15], 1.0);
    // A size, time span or scale nobody set: 1, not a zero that divides or collapses.
    ParameterDesc size = param("HeightMapSize", "", 1, 1);
    EXPECT_EQ(previewValue(size), std::vector<double>{1.0});
    ParameterDesc tint = param("Tint", "", 1, 3);
    EXPECT_EQ(previewValue(tint), (std::vector<double>{1.0, 1.0, 1.0}));
    // An offset, bias, angle or single coordinate is added to something: 0 is its neutral value
    // (a shaft moved to z + 1 sat on the far plane and divided by zero there).
    for (const char* additive : {"Offset", "layer1Offset", "g_fDepthBias", "SCREEN_SHIFT", "LightShaftZ", "lights[0].Angle",
                                 "TexelOffsets", "WaveDisplacement2"})
        EXPECT_EQ(previewValue(param(additive, "", 1, 1)), std::vector<double>{0.0}) << additive;
    // A threshold at 1 lets nothing through (NeonShooter's bloom extract divides by 1 - it).
    for (const char* threshold : {"BloomThreshold", "Threshold", "g_fDepthThreshold", "LUMINANCE_THRESHOLD"})
        EXPECT_EQ(previewValue(param(threshold, "", 1, 1)), std::vector<double>{0.5}) << threshold;
    for (const char* factor : {"Zoom", "BiasScale", "OffsetScale", "Size", "XScale", "DEPTHBIAS", "ThresholdScale"})
        EXPECT_EQ(previewValue(param(factor, "", 1, 1)), std::vector<double>{1.0}) << factor;
    // A direction is a unit vector, from where unset positions preview (1,1,1) to the origin
    // (a spot cone test against (1,1,1) failed everywhere); a float4 one has w = 0.
    const double unit = -1.0 / std::sqrt(3.0);
    EXPECT_EQ(previewValue(param("SpotDirection", "", 1, 3)), (std::vector<double>{unit, unit, unit}));
    EXPECT_EQ(previewValue(param("lights[0].Direction", "", 1, 4)), (std::vector<double>{unit, unit, unit, 0.0}));
    EXPECT_EQ(previewValue(param("g_vSpotDir", "", 1, 3)), (std::vector<double>{unit, unit, unit}));
    EXPECT_EQ(previewValue(param("Direction", "", 1, 1)), std::vector<double>{1.0}) << "a float is no direction";
    EXPECT_EQ(previewValue(param("Directions", "", 1, 3)), (std::vector<double>{1.0, 1.0, 1.0}));
    // The author's slider range moves it.
    ParameterDesc exponent = param("Exponent", "", 1, 1);
    exponent.annotations.push_back(Annotation{"UIMin", Value{exponent.type, {8.0}, ""}, {}});
    exponent.annotations.push_back(Annotation{"UIMax", Value{exponent.type, {64.0}, ""}, {}});
    EXPECT_EQ(previewValue(exponent), std::vector<double>{8.0});
    ParameterDesc fraction = param("Threshold", "", 1, 1);
    fraction.annotations.push_back(Annotation{"uimax", Value{fraction.type, {0.25}, ""}, {}});
    EXPECT_EQ(previewValue(fraction), std::vector<double>{0.25});
    // What stays zero: integers (an index), values with a default, values the host binds.
    ParameterDesc index = param("shaderIndex", "", 1, 1);
    index.type.base = BaseType::Int;
    EXPECT_FALSE(previewValue(index));
    ParameterDesc withDefault = param("Scale", "", 1, 1);
    withDefault.defaultValue = Value{withDefault.type, {0.0}, ""};
    EXPECT_FALSE(previewValue(withDefault));
    EXPECT_FALSE(previewValue(param("World", "")));
}

TEST(HostSemantics, SceneInputsOfAPostProcessTechnique) {
    EffectDesc effect;
    TextureDesc scene;
    scene.name = "SceneTexture";
    TextureDesc diffuse;
    diffuse.name = "DiffuseTexture";
    effect.textures = {diffuse, scene};
    TechniqueDesc plain;
    SceneInputs in = sceneInputsOf(effect, plain);
    EXPECT_FALSE(in.scriptDrawsScene);
    EXPECT_EQ(in.textures, std::vector<uint32_t>{1});
    EXPECT_TRUE(in.any());
    TechniqueDesc scripted;
    ScriptStep external;
    external.op = ScriptStep::Op::DrawScene;
    scripted.script.push_back(external);
    effect.textures = {diffuse};
    in = sceneInputsOf(effect, scripted);
    EXPECT_TRUE(in.scriptDrawsScene);
    EXPECT_TRUE(in.textures.empty());
    EXPECT_FALSE(sceneInputsOf(effect, plain).any());
}

}  // namespace
}  // namespace fxrt
