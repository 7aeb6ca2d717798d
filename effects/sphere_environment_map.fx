// Sphere environment mapping of the showcase scene (the classic mirror-ball map), for
// comparison with the dual paraboloid and the cube map.
//
// Techniques
//   GenerateSphereMap   one pass: the vertex shader warps the environment onto the disc
//                       the way a mirror ball seen along -z of SphereMapBasis shows it
//                       (xy = d.xy / sqrt(2 (1 + d.z))). The map is singular at -z: the
//                       whole rim is one direction, so triangles near it smear across the
//                       disc. Pixels within SphereMapBackCap of -z are clipped (a hole the
//                       probes report), which keeps the rest of the map intact.
//   SphereReflection    the reflector: the OpenGL sphere-map formula (m = 2|R + z|).
//   Probe*              measurements (include/environment_probe.fxh).
//
// SphereMapBasis is world -> map space; a host points its +z at the camera (the map's good
// side), or uses the paraboloid basis to probe the same directions as the other methods.
// The warp preserves orientation like the front paraboloid (a mirrored view), so it culls CCW.
//
// Knobs (LoadOptions::defines): SPHERE_SIZE (default 512), SPHERE_FLOAT.
#include "include/fxrt_common.fxh"
#include "include/environment_probe.fxh"

#ifndef SPHERE_SIZE
#define SPHERE_SIZE 512
#endif
#ifdef SPHERE_FLOAT
#define SPHERE_FORMAT "A32B32G32R32F"
#else
#define SPHERE_FORMAT "A8R8G8B8"
#endif

float4x4 SphereMapBasis : SPHEREMAPBASIS <
    string UIName = "Sphere map basis";
    string UIWidget = "None";
> = {1.0, 0.0, 0.0, 0.0,
     0.0, 1.0, 0.0, 0.0,
     0.0, 0.0, 1.0, 0.0,
     0.0, 0.0, 0.0, 1.0};

float SphereMapFar : SPHEREMAPFAR <
    string UIName = "Sphere map far distance";
    string UIWidget = "Slider";
    float UIMin = 1.0; float UIMax = 1000.0; float UIStep = 1.0;
> = 200.0;

// Clip directions with z below -(1 - cap): the singular neighbourhood of -z.
float SphereMapBackCap : SPHEREMAPBACKCAP <
    string UIName = "Clipped cap around -z (1 - z)";
    string UIWidget = "Slider";
    float UIMin = 0.0; float UIMax = 0.5; float UIStep = 0.005;
> = 0.05;

float4 SphereClearColor < string UIWidget = "None"; > = {0.0, 0.0, 0.0, 0.0};
float SphereClearDepth < string UIWidget = "None"; > = 1.0;

texture SphereMap : RENDERCOLORTARGET < int2 Dimensions = {SPHERE_SIZE, SPHERE_SIZE}; string Format = SPHERE_FORMAT; >;
texture SphereDepth : RENDERDEPTHSTENCILTARGET < int2 Dimensions = {SPHERE_SIZE, SPHERE_SIZE}; string Format = "D24S8"; >;

sampler SphereSampler = sampler_state
{
    Texture = <SphereMap>;
    MinFilter = Linear;
    MagFilter = Linear;
    MipFilter = None;
    AddressU = Clamp;
    AddressV = Clamp;
};

struct SPHERE_VS_OUTPUT
{
    float4 position : POSITION;
    float4 color    : COLOR0;
    float3 normal   : TEXCOORD0;
    float  z        : TEXCOORD1;  // direction z in map space, for the back-cap clip
};

SPHERE_VS_OUTPUT GenerateSphereMapVS(FxrtVertex IN)
{
    SPHERE_VS_OUTPUT OUT;
    float4 worldPosition = mul(float4(IN.position, 1.0), World);
    float4 P = mul(worldPosition, SphereMapBasis);
    float L = length(P.xyz);
    float3 d = P.xyz / L;
    OUT.z = d.z;
    float k = rsqrt(max(2.0 * (1.0 + d.z), 1e-6));
    OUT.position = float4(d.x * k, d.y * k, L / SphereMapFar, 1.0);
    OUT.color = IN.color;
    OUT.normal = fxrtWorldNormal(IN.normal);
    return OUT;
}

float4 GenerateSphereMapPS(SPHERE_VS_OUTPUT IN) : COLOR0
{
    clip(IN.z + 1.0 - SphereMapBackCap);
    return fxrtShade(IN.color, IN.normal);
}

float2 sphereMapCoords(float3 R)
{
    float m = 2.0 * sqrt(R.x * R.x + R.y * R.y + (R.z + 1.0) * (R.z + 1.0));
    return float2(R.x / m + 0.5, 0.5 - R.y / m);
}

struct ACCESS_VS_OUTPUT
{
    float4 position : POSITION;
    float3 normal   : TEXCOORD0;
    float3 eye      : TEXCOORD1;
};

ACCESS_VS_OUTPUT SphereReflectionVS(FxrtVertex IN)
{
    ACCESS_VS_OUTPUT OUT;
    float4 worldPosition = mul(float4(IN.position, 1.0), World);
    OUT.position = mul(float4(IN.position, 1.0), WorldViewProjection);
    OUT.normal = fxrtWorldNormal(IN.normal);
    OUT.eye = worldPosition.xyz - CameraPosition;
    return OUT;
}

float4 SphereReflectionPS(ACCESS_VS_OUTPUT IN) : COLOR0
{
    float3 N = normalize(IN.normal);
    float3 E = normalize(IN.eye);
    float3 R = mul(reflect(E, N), (float3x3)SphereMapBasis);
    return tex2D(SphereSampler, sphereMapCoords(R));
}

float4 SphereProbePS(PROBE_VS_OUTPUT IN, uniform int output) : COLOR0
{
    float3 d = probeDirection(IN.texcoord);
    float3 world = mul((float3x3)SphereMapBasis, d);
    float3 R = mul(world, (float3x3)SphereMapBasis);
    float4 looked = tex2D(SphereSampler, sphereMapCoords(R));
    return output == 0 ? encodeProbeError(looked, world) : encodeProbeLuminance(looked);
}

technique GenerateSphereMap
{
    pass Map
    <
        string Script = "RenderColorTarget0=SphereMap; RenderDepthStencilTarget=SphereDepth; ClearSetColor=SphereClearColor; ClearSetDepth=SphereClearDepth; Clear=Color; Clear=Depth; Draw=Geometry;";
    >
    {
        VertexShader = compile vs_3_0 GenerateSphereMapVS();
        PixelShader = compile ps_3_0 GenerateSphereMapPS();
        ZEnable = true;
        ZWriteEnable = true;
        ZFunc = LessEqual;
        CullMode = CW;
        AlphaBlendEnable = false;
    }
}

technique SphereReflection
{
    pass Reflector
    <
        string Script = "RenderColorTarget0=; RenderDepthStencilTarget=; Draw=Geometry;";
    >
    {
        VertexShader = compile vs_3_0 SphereReflectionVS();
        PixelShader = compile ps_3_0 SphereReflectionPS();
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
        PixelShader = compile ps_3_0 SphereProbePS(0);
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
        PixelShader = compile ps_3_0 SphereProbePS(1);
        ZEnable = false;
        ZWriteEnable = false;
        CullMode = None;
    }
}
