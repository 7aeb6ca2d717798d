// fxrt shared effect include: the transforms, light and material every shipped effect uses.
//
// Owned by the showcase effects (effects/). Host contract (see /tmp/team.md and
// ARCHITECTURE.md section 3): matrices are GLM matrices (column vectors, clip = P*V*W*p)
// uploaded as their memory; HLSL sees them row_major, so `mul(v, M)` computes M_glm * v
// and effects are written the Direct3D way. Meshes from fxrt::scene carry the streams
// POSITION0, NORMAL0, TEXCOORD0 and COLOR0. Errors in this file surface as diagnostics at
// this file's line and column through the parser's #line directives.
#ifndef FXRT_COMMON_FXH
#define FXRT_COMMON_FXH

float4x4 World : WORLD < string UIWidget = "None"; >;
float4x4 View : VIEW < string UIWidget = "None"; >;
float4x4 Projection : PROJECTION < string UIWidget = "None"; >;
float4x4 WorldViewProjection : WORLDVIEWPROJECTION < string UIWidget = "None"; >;
// Camera position in world space; the eye vector of reflections starts here.
float3 CameraPosition : CAMERAPOSITION < string UIWidget = "None"; > = {0.0, 0.0, 5.0};

// Direction *towards* the light, world space.
float3 LightDirection : DIRECTION <
    string UIName = "Light direction";
    string UIWidget = "Direction";
    float UIMin = -1.0; float UIMax = 1.0;
> = {0.4, 0.8, 0.45};
float3 LightColor : LIGHTCOLOR <
    string UIName = "Light colour";
    string UIWidget = "Color";
    float UIMin = 0.0; float UIMax = 1.0;
> = {1.0, 0.97, 0.9};
float3 AmbientColor : AMBIENT <
    string UIName = "Ambient colour";
    string UIWidget = "Color";
    float UIMin = 0.0; float UIMax = 1.0;
> = {0.18, 0.2, 0.24};

// Per-object material, set by the host before each draw.
float4 MaterialColor : DIFFUSE <
    string UIName = "Material colour";
    string UIWidget = "Color";
    float UIMin = 0.0; float UIMax = 1.0;
> = {1.0, 1.0, 1.0, 1.0};
// 1 = unlit (sky, direction-encoding environments): the vertex colour is the radiance.
float Emissive : EMISSIVE <
    string UIName = "Emissive";
    string UIWidget = "Slider";
    float UIMin = 0.0; float UIMax = 1.0; float UIStep = 0.01;
> = 0.0;

struct FxrtVertex
{
    float3 position : POSITION;
    float3 normal   : NORMAL;
    float2 texcoord : TEXCOORD0;
    float4 color    : COLOR0;
};

float3 fxrtWorldNormal(float3 objectNormal)
{
    // Scene objects are scaled uniformly, so World's upper 3x3 keeps normals' directions.
    return normalize(mul(objectNormal, (float3x3)World));
}

// Lambert + ambient, blended towards unlit by Emissive.
float4 fxrtShade(float4 vertexColor, float3 worldNormal)
{
    float3 n = normalize(worldNormal);
    float lambert = saturate(dot(n, normalize(LightDirection)));
    float3 lit = AmbientColor + LightColor * lambert;
    float3 light = lerp(lit, float3(1.0, 1.0, 1.0), Emissive);
    float4 base = vertexColor * MaterialColor;
    return float4(base.rgb * light, base.a);
}

#endif  // FXRT_COMMON_FXH
