// Cube environment mapping of the showcase scene, for comparison with the dual paraboloid.
//
// Techniques
//   GenerateCubeMap         six passes, one per face (+X, -X, +Y, -Y, +Z, -Z); the host
//                           draws the environment once per pass.
//   GenerateCubeMapLayered  one pass: a geometry shader sends each triangle to the faces
//                           whose frustum it touches (SV_RenderTargetArrayIndex), so the
//                           scene is read once and the faces it misses cost nothing.
//   CubeReflection          the reflector: texCUBE of the reflected vector.
//   Probe*                  measurements (include/environment_probe.fxh).
//
// The cube is centred on the reflector and aligned with ParaboloidBasis (the same basis
// as the paraboloid maps, so the probes compare like with like). Face views are
// Direct3D's left-handed ones; with the runtime's upper-left origin the rendered rows are
// the rows texCUBE reads (fxrt::cubeCoords, proven by the orientation test). Mirrored
// views see the scene's counter-clockwise front faces as clockwise: the passes cull CCW.
//
// Knobs (LoadOptions::defines): CUBE_SIZE (M, default 256), CUBE_FLOAT (32-bit float faces).
#include "include/fxrt_common.fxh"
#include "include/environment_probe.fxh"

#ifndef CUBE_SIZE
#define CUBE_SIZE 256
#endif
#ifdef CUBE_FLOAT
#define CUBE_FORMAT "A32B32G32R32F"
#else
#define CUBE_FORMAT "A8R8G8B8"
#endif

float4x4 ParaboloidBasis : PARABOLOIDBASIS <
    string UIName = "Environment basis";
    string UIWidget = "None";
> = {1.0, 0.0, 0.0, 0.0,
     0.0, 1.0, 0.0, 0.0,
     0.0, 0.0, 1.0, 0.0,
     0.0, 0.0, 0.0, 1.0};

float CubeNear : CUBENEAR <
    string UIName = "Cube near plane";
    string UIWidget = "Slider";
    float UIMin = 0.01; float UIMax = 10.0; float UIStep = 0.01;
> = 0.05;
float CubeFar : CUBEFAR <
    string UIName = "Cube far plane";
    string UIWidget = "Slider";
    float UIMin = 1.0; float UIMax = 1000.0; float UIStep = 1.0;
> = 200.0;

float4 CubeClearColor < string UIWidget = "None"; > = {0.0, 0.0, 0.0, 0.0};
float CubeClearDepth < string UIWidget = "None"; > = 1.0;

texture EnvCube : RENDERCOLORTARGET < int2 Dimensions = {CUBE_SIZE, CUBE_SIZE}; string Format = CUBE_FORMAT; string ResourceType = "Cube"; >;
texture CubeDepth : RENDERDEPTHSTENCILTARGET < int2 Dimensions = {CUBE_SIZE, CUBE_SIZE}; string Format = "D24S8"; >;
texture CubeDepthLayered : RENDERDEPTHSTENCILTARGET < int2 Dimensions = {CUBE_SIZE, CUBE_SIZE}; string Format = "D24S8"; string ResourceType = "Cube"; >;

samplerCUBE CubeSampler = sampler_state
{
    Texture = <EnvCube>;
    MinFilter = Linear;
    MagFilter = Linear;
    MipFilter = None;
    AddressU = Clamp;
    AddressV = Clamp;
    AddressW = Clamp;
};

// Face axes in the environment basis: right (+u), up (-v), forward (fxrt::cubeFaceBasis).
static const float3 CubeRight[6] = {
    float3(0, 0, -1), float3(0, 0, 1), float3(1, 0, 0), float3(1, 0, 0), float3(1, 0, 0), float3(-1, 0, 0) };
static const float3 CubeUp[6] = {
    float3(0, 1, 0), float3(0, 1, 0), float3(0, 0, -1), float3(0, 0, 1), float3(0, 1, 0), float3(0, 1, 0) };
static const float3 CubeForward[6] = {
    float3(1, 0, 0), float3(-1, 0, 0), float3(0, 1, 0), float3(0, -1, 0), float3(0, 0, 1), float3(0, 0, -1) };

// 90-degree left-handed projection with D3D depth of a point in the environment basis.
float4 cubeFaceClip(float3 p, int face)
{
    float3 f = float3(dot(p, CubeRight[face]), dot(p, CubeUp[face]), dot(p, CubeForward[face]));
    float a = CubeFar / (CubeFar - CubeNear);
    return float4(f.x, f.y, f.z * a - CubeNear * a, f.z);
}

struct CUBE_VS_OUTPUT
{
    float4 position : POSITION;
    float4 color    : COLOR0;
    float3 normal   : TEXCOORD0;
};

CUBE_VS_OUTPUT CubeFaceVS(FxrtVertex IN, uniform int face)
{
    CUBE_VS_OUTPUT OUT;
    float4 worldPosition = mul(float4(IN.position, 1.0), World);
    float3 p = mul(worldPosition, ParaboloidBasis).xyz;
    OUT.position = cubeFaceClip(p, face);
    OUT.color = IN.color;
    OUT.normal = fxrtWorldNormal(IN.normal);
    return OUT;
}

float4 CubeFacePS(CUBE_VS_OUTPUT IN) : COLOR0
{
    return fxrtShade(IN.color, IN.normal);
}

// --- layered ---------------------------------------------------------------------------
struct CUBE_WORLD_VERTEX
{
    float4 basisPosition : TEXCOORD2;  // in the environment basis
    float4 color         : COLOR0;
    float3 normal        : TEXCOORD0;
};

CUBE_WORLD_VERTEX CubeLayeredVS(FxrtVertex IN)
{
    CUBE_WORLD_VERTEX OUT;
    float4 worldPosition = mul(float4(IN.position, 1.0), World);
    OUT.basisPosition = mul(worldPosition, ParaboloidBasis);
    OUT.color = IN.color;
    OUT.normal = fxrtWorldNormal(IN.normal);
    return OUT;
}

struct CUBE_GS_OUTPUT
{
    float4 position : POSITION;
    float4 color    : COLOR0;
    float3 normal   : TEXCOORD0;
    uint   face     : SV_RenderTargetArrayIndex;
};

// True when all three clip-space points are outside one frustum plane of the face.
bool outsideFace(float4 a, float4 b, float4 c)
{
    if (a.x > a.w && b.x > b.w && c.x > c.w) return true;
    if (a.x < -a.w && b.x < -b.w && c.x < -c.w) return true;
    if (a.y > a.w && b.y > b.w && c.y > c.w) return true;
    if (a.y < -a.w && b.y < -b.w && c.y < -c.w) return true;
    if (a.z < 0 && b.z < 0 && c.z < 0) return true;
    return false;
}

[maxvertexcount(18)]
void CubeLayeredGS(triangle CUBE_WORLD_VERTEX IN[3], inout TriangleStream<CUBE_GS_OUTPUT> stream)
{
    for (int face = 0; face < 6; ++face)
    {
        float4 c0 = cubeFaceClip(IN[0].basisPosition.xyz, face);
        float4 c1 = cubeFaceClip(IN[1].basisPosition.xyz, face);
        float4 c2 = cubeFaceClip(IN[2].basisPosition.xyz, face);
        if (outsideFace(c0, c1, c2))
            continue;
        CUBE_GS_OUTPUT v;
        v.face = face;
        v.position = c0; v.color = IN[0].color; v.normal = IN[0].normal; stream.Append(v);
        v.position = c1; v.color = IN[1].color; v.normal = IN[1].normal; stream.Append(v);
        v.position = c2; v.color = IN[2].color; v.normal = IN[2].normal; stream.Append(v);
        stream.RestartStrip();
    }
}

float4 CubeLayeredPS(CUBE_GS_OUTPUT IN) : COLOR0
{
    return fxrtShade(IN.color, IN.normal);
}

// --- access -----------------------------------------------------------------------------
struct ACCESS_VS_OUTPUT
{
    float4 position : POSITION;
    float3 normal   : TEXCOORD0;
    float3 eye      : TEXCOORD1;
};

ACCESS_VS_OUTPUT CubeReflectionVS(FxrtVertex IN)
{
    ACCESS_VS_OUTPUT OUT;
    float4 worldPosition = mul(float4(IN.position, 1.0), World);
    OUT.position = mul(float4(IN.position, 1.0), WorldViewProjection);
    OUT.normal = fxrtWorldNormal(IN.normal);
    OUT.eye = worldPosition.xyz - CameraPosition;
    return OUT;
}

float4 CubeReflectionPS(ACCESS_VS_OUTPUT IN) : COLOR0
{
    float3 N = normalize(IN.normal);
    float3 E = normalize(IN.eye);
    float3 R = reflect(E, N);
    R = mul(R, (float3x3)ParaboloidBasis);
    return texCUBE(CubeSampler, R);
}

float4 CubeProbePS(PROBE_VS_OUTPUT IN, uniform int output) : COLOR0
{
    float3 d = probeDirection(IN.texcoord);
    float3 world = mul((float3x3)ParaboloidBasis, d);
    float3 R = mul(world, (float3x3)ParaboloidBasis);
    float4 looked = texCUBE(CubeSampler, R);
    return output == 0 ? encodeProbeError(looked, world) : encodeProbeLuminance(looked);
}

// ---------------------------------------------------------------------------------------
technique GenerateCubeMap
{
    pass PositiveX
    <
        string Script = "RenderColorTarget0=EnvCube[0]; RenderDepthStencilTarget=CubeDepth; ClearSetColor=CubeClearColor; ClearSetDepth=CubeClearDepth; Clear=Color; Clear=Depth; Draw=Geometry;";
    >
    {
        VertexShader = compile vs_3_0 CubeFaceVS(0);
        PixelShader = compile ps_3_0 CubeFacePS();
        ZEnable = true;
        ZWriteEnable = true;
        ZFunc = LessEqual;
        CullMode = CW;
        AlphaBlendEnable = false;
    }
    pass NegativeX
    <
        string Script = "RenderColorTarget0=EnvCube[1]; RenderDepthStencilTarget=CubeDepth; ClearSetColor=CubeClearColor; ClearSetDepth=CubeClearDepth; Clear=Color; Clear=Depth; Draw=Geometry;";
    >
    {
        VertexShader = compile vs_3_0 CubeFaceVS(1);
        PixelShader = compile ps_3_0 CubeFacePS();
        ZEnable = true;
        ZWriteEnable = true;
        ZFunc = LessEqual;
        CullMode = CW;
        AlphaBlendEnable = false;
    }
    pass PositiveY
    <
        string Script = "RenderColorTarget0=EnvCube[2]; RenderDepthStencilTarget=CubeDepth; ClearSetColor=CubeClearColor; ClearSetDepth=CubeClearDepth; Clear=Color; Clear=Depth; Draw=Geometry;";
    >
    {
        VertexShader = compile vs_3_0 CubeFaceVS(2);
        PixelShader = compile ps_3_0 CubeFacePS();
        ZEnable = true;
        ZWriteEnable = true;
        ZFunc = LessEqual;
        CullMode = CW;
        AlphaBlendEnable = false;
    }
    pass NegativeY
    <
        string Script = "RenderColorTarget0=EnvCube[3]; RenderDepthStencilTarget=CubeDepth; ClearSetColor=CubeClearColor; ClearSetDepth=CubeClearDepth; Clear=Color; Clear=Depth; Draw=Geometry;";
    >
    {
        VertexShader = compile vs_3_0 CubeFaceVS(3);
        PixelShader = compile ps_3_0 CubeFacePS();
        ZEnable = true;
        ZWriteEnable = true;
        ZFunc = LessEqual;
        CullMode = CW;
        AlphaBlendEnable = false;
    }
    pass PositiveZ
    <
        string Script = "RenderColorTarget0=EnvCube[4]; RenderDepthStencilTarget=CubeDepth; ClearSetColor=CubeClearColor; ClearSetDepth=CubeClearDepth; Clear=Color; Clear=Depth; Draw=Geometry;";
    >
    {
        VertexShader = compile vs_3_0 CubeFaceVS(4);
        PixelShader = compile ps_3_0 CubeFacePS();
        ZEnable = true;
        ZWriteEnable = true;
        ZFunc = LessEqual;
        CullMode = CW;
        AlphaBlendEnable = false;
    }
    pass NegativeZ
    <
        string Script = "RenderColorTarget0=EnvCube[5]; RenderDepthStencilTarget=CubeDepth; ClearSetColor=CubeClearColor; ClearSetDepth=CubeClearDepth; Clear=Color; Clear=Depth; Draw=Geometry;";
    >
    {
        VertexShader = compile vs_3_0 CubeFaceVS(5);
        PixelShader = compile ps_3_0 CubeFacePS();
        ZEnable = true;
        ZWriteEnable = true;
        ZFunc = LessEqual;
        CullMode = CW;
        AlphaBlendEnable = false;
    }
}

technique GenerateCubeMapLayered
{
    pass AllFaces
    <
        string Script = "RenderColorTarget0=EnvCube; RenderDepthStencilTarget=CubeDepthLayered; ClearSetColor=CubeClearColor; ClearSetDepth=CubeClearDepth; Clear=Color; Clear=Depth; Draw=Geometry;";
    >
    {
        VertexShader = compile vs_4_0 CubeLayeredVS();
        GeometryShader = compile gs_4_0 CubeLayeredGS();
        PixelShader = compile ps_4_0 CubeLayeredPS();
        ZEnable = true;
        ZWriteEnable = true;
        ZFunc = LessEqual;
        CullMode = CW;
        AlphaBlendEnable = false;
    }
}

technique CubeReflection
{
    pass Reflector
    <
        string Script = "RenderColorTarget0=; RenderDepthStencilTarget=; Draw=Geometry;";
    >
    {
        VertexShader = compile vs_3_0 CubeReflectionVS();
        PixelShader = compile ps_3_0 CubeReflectionPS();
        ZEnable = true;
        ZWriteEnable = true;
        ZFunc = LessEqual;
        CullMode = CCW;
        AlphaBlendEnable = false;
    }
}

technique ProbeError
{
    pass Probe
    <
        string Script = "RenderColorTarget0=; RenderDepthStencilTarget=; Draw=Geometry;";
    >
    {
        VertexShader = compile vs_3_0 ProbeVS();
        PixelShader = compile ps_3_0 CubeProbePS(0);
        ZEnable = false;
        ZWriteEnable = false;
        CullMode = None;
    }
}

technique ProbeLuminance
{
    pass Probe
    <
        string Script = "RenderColorTarget0=; RenderDepthStencilTarget=; Draw=Geometry;";
    >
    {
        VertexShader = compile vs_3_0 ProbeVS();
        PixelShader = compile ps_3_0 CubeProbePS(1);
        ZEnable = false;
        ZWriteEnable = false;
        CullMode = None;
    }
}
