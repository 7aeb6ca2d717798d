// Dual paraboloid environment mapping (after Jason Zink, "Dual Paraboloid Mapping in the
// Vertex Shader"): the fxrt showcase effect.
//
// Techniques
//   GenerateParaboloidMaps  two passes: the host draws the environment (everything but
//                           the reflector) once per pass; the vertex shader warps it into
//                           the front (+z) and back (-z) paraboloid of ParaboloidBasis.
//   RenderScene             the environment drawn normally into the host's framebuffer.
//   ParaboloidReflection    the reflector; its pixel shader is the article's code as
//                           written (reflect, mul by ParaboloidBasis, front/back
//                           coordinates, border-black samplers, max).
//
// Host contract: ParaboloidBasis is the world -> paraboloid-space view matrix of the
// reflector (inverse of its rigid transform, a GLM matrix like every other); it rotates
// with the reflector. fxrt::scene builds it (paraboloidBasis()). Meshes wind
// counter-clockwise seen from their front (GLM convention); with a right-handed camera the
// front faces appear counter-clockwise on screen, so the frame passes cull CW. The front
// paraboloid mirrors (it looks down +z with x right, y up), so it culls CCW; the back map
// negates z and mirrors again, so it culls CW.
//
// Build-time knobs (LoadOptions::defines): PARABOLOID_SIZE (N, default 512) and
// PARABOLOID_FLOAT (32-bit float maps, for the direction-encoding quality measurements).
#include "include/fxrt_common.fxh"

#ifndef PARABOLOID_SIZE
#define PARABOLOID_SIZE 512
#endif

float4x4 ParaboloidBasis : PARABOLOIDBASIS <
    string UIName = "Paraboloid basis";
    string UIWidget = "None";
> = {1.0, 0.0, 0.0, 0.0,
     0.0, 1.0, 0.0, 0.0,
     0.0, 0.0, 1.0, 0.0,
     0.0, 0.0, 0.0, 1.0};

// Distance that maps to depth 1 in the maps (depth = distance / far).
float ParaboloidFar : PARABOLOIDFAR <
    string UIName = "Paraboloid far distance";
    string UIWidget = "Slider";
    float UIMin = 1.0; float UIMax = 1000.0; float UIStep = 1.0;
> = 200.0;

// Black with alpha 0: outside the disc the maps read as nothing, so max() picks the
// other hemisphere's value.
float4 ParaboloidClearColor < string UIWidget = "None"; > = {0.0, 0.0, 0.0, 0.0};
float ParaboloidClearDepth < string UIWidget = "None"; > = 1.0;
float4 FrameClearColor <
    string UIName = "Background";
    string UIWidget = "Color";
    float UIMin = 0.0; float UIMax = 1.0;
> = {0.05, 0.05, 0.08, 1.0};
float FrameClearDepth < string UIWidget = "None"; > = 1.0;

#ifdef PARABOLOID_FLOAT
texture FrontMap : RENDERCOLORTARGET < int2 Dimensions = {PARABOLOID_SIZE, PARABOLOID_SIZE}; string Format = "A32B32G32R32F"; >;
texture BackMap : RENDERCOLORTARGET < int2 Dimensions = {PARABOLOID_SIZE, PARABOLOID_SIZE}; string Format = "A32B32G32R32F"; >;
#else
texture FrontMap : RENDERCOLORTARGET < int2 Dimensions = {PARABOLOID_SIZE, PARABOLOID_SIZE}; string Format = "A8R8G8B8"; >;
texture BackMap : RENDERCOLORTARGET < int2 Dimensions = {PARABOLOID_SIZE, PARABOLOID_SIZE}; string Format = "A8R8G8B8"; >;
#endif
texture ParaboloidDepth : RENDERDEPTHSTENCILTARGET < int2 Dimensions = {PARABOLOID_SIZE, PARABOLOID_SIZE}; string Format = "D24S8"; >;

sampler FrontSampler = sampler_state
{
    Texture = <FrontMap>;
    MinFilter = Linear;
    MagFilter = Linear;
    MipFilter = None;
    AddressU = Border;
    AddressV = Border;
    BorderColor = 0x00000000;
};

sampler BackSampler = sampler_state
{
    Texture = <BackMap>;
    MinFilter = Linear;
    MagFilter = Linear;
    MipFilter = None;
    AddressU = Border;
    AddressV = Border;
    BorderColor = 0x00000000;
};

// ---------------------------------------------------------------------------------------
// Generation
struct GENERATE_VS_OUTPUT
{
    float4 position   : POSITION;
    float4 color      : COLOR0;
    float3 normal     : TEXCOORD0;
    float  hemisphere : TEXCOORD1;  // z on the unit sphere of this map; < 0 = other map
};

GENERATE_VS_OUTPUT GenerateParaboloidVS(FxrtVertex IN, uniform float direction)
{
    GENERATE_VS_OUTPUT OUT;
    float4 worldPosition = mul(float4(IN.position, 1.0), World);
    float4 P = mul(worldPosition, ParaboloidBasis);
    P /= P.w;
    P.z *= direction;          // the back map looks down -z

    float L = length(P.xyz);   // distance from the paraboloid's centre
    P.xyz /= L;                // direction on the unit sphere
    OUT.hemisphere = P.z;      // kept for the per-pixel hemisphere clip

    P.z += 1.0;                // project onto the paraboloid
    P.x /= P.z;
    P.y /= P.z;
    P.z = L / ParaboloidFar;   // depth = distance / far
    P.w = 1.0;

    OUT.position = P;
    OUT.color = IN.color;
    OUT.normal = fxrtWorldNormal(IN.normal);
    return OUT;
}

float4 GenerateParaboloidPS(GENERATE_VS_OUTPUT IN) : COLOR0
{
    clip(IN.hemisphere);       // the other hemisphere belongs to the other map
    return fxrtShade(IN.color, IN.normal);
}

// ---------------------------------------------------------------------------------------
// The environment in the frame
struct SCENE_VS_OUTPUT
{
    float4 position : POSITION;
    float4 color    : COLOR0;
    float3 normal   : TEXCOORD0;
};

SCENE_VS_OUTPUT SceneVS(FxrtVertex IN)
{
    SCENE_VS_OUTPUT OUT;
    OUT.position = mul(float4(IN.position, 1.0), WorldViewProjection);
    OUT.color = IN.color;
    OUT.normal = fxrtWorldNormal(IN.normal);
    return OUT;
}

float4 ScenePS(SCENE_VS_OUTPUT IN) : COLOR0
{
    return fxrtShade(IN.color, IN.normal);
}

// ---------------------------------------------------------------------------------------
// Access: the reflector
struct ACCESS_VS_OUTPUT
{
    float4 position : POSITION;
    float3 normal   : TEXCOORD0;  // world space
    float3 eye      : TEXCOORD1;  // world space, from the camera to the surface point
};

ACCESS_VS_OUTPUT ParaboloidReflectionVS(FxrtVertex IN)
{
    ACCESS_VS_OUTPUT OUT;
    float4 worldPosition = mul(float4(IN.position, 1.0), World);
    OUT.position = mul(float4(IN.position, 1.0), WorldViewProjection);
    OUT.normal = fxrtWorldNormal(IN.normal);
    OUT.eye = worldPosition.xyz - CameraPosition;
    return OUT;
}

struct PS_OUTPUT
{
    float4 color : COLOR0;
};

// The seed article's access code, as written.
PS_OUTPUT ParaboloidReflectionPS(ACCESS_VS_OUTPUT IN)
{
    PS_OUTPUT OUT;

    float3 N = normalize( IN.normal );
    float3 E = normalize( IN.eye );
    float3 R = reflect( E, N );

    R = mul( R, (float3x3)ParaboloidBasis );

    float2 front;
    front.x = (R.x / (2*(1 + R.z))) + 0.5;
    front.y = 1-((R.y / (2*(1 + R.z))) + 0.5);

    float2 back;
    back.x = (R.x / (2*(1 - R.z))) + 0.5;
    back.y = 1-((R.y / (2*(1 - R.z))) + 0.5);

    float4 forward = tex2D( FrontSampler, front );
    float4 backward = tex2D( BackSampler, back );

    OUT.color = max(forward, backward);
    return OUT;
}

// ---------------------------------------------------------------------------------------
technique GenerateParaboloidMaps
{
    pass Front
    <
        string Script = "RenderColorTarget0=FrontMap; RenderDepthStencilTarget=ParaboloidDepth; ClearSetColor=ParaboloidClearColor; ClearSetDepth=ParaboloidClearDepth; Clear=Color; Clear=Depth; Draw=Geometry;";
    >
    {
        VertexShader = compile vs_3_0 GenerateParaboloidVS(1.0);
        PixelShader = compile ps_3_0 GenerateParaboloidPS();
        ZEnable = true;
        ZWriteEnable = true;
        ZFunc = LessEqual;
        CullMode = CCW;
        AlphaBlendEnable = false;
    }

    pass Back
    <
        string Script = "RenderColorTarget0=BackMap; RenderDepthStencilTarget=ParaboloidDepth; ClearSetColor=ParaboloidClearColor; ClearSetDepth=ParaboloidClearDepth; Clear=Color; Clear=Depth; Draw=Geometry;";
    >
    {
        VertexShader = compile vs_3_0 GenerateParaboloidVS(-1.0);
        PixelShader = compile ps_3_0 GenerateParaboloidPS();
        ZEnable = true;
        ZWriteEnable = true;
        ZFunc = LessEqual;
        CullMode = CW;
        AlphaBlendEnable = false;
    }
}

technique RenderScene
{
    pass Environment
    <
        string Script = "RenderColorTarget0=; RenderDepthStencilTarget=; Draw=Geometry;";
    >
    {
        VertexShader = compile vs_3_0 SceneVS();
        PixelShader = compile ps_3_0 ScenePS();
        ZEnable = true;
        ZWriteEnable = true;
        ZFunc = LessEqual;
        CullMode = CW;
        AlphaBlendEnable = false;
    }
}

technique ParaboloidReflection
{
    pass Reflector
    <
        string Script = "RenderColorTarget0=; RenderDepthStencilTarget=; Draw=Geometry;";
    >
    {
        VertexShader = compile vs_3_0 ParaboloidReflectionVS();
        PixelShader = compile ps_3_0 ParaboloidReflectionPS();
        ZEnable = true;
        ZWriteEnable = true;
        ZFunc = LessEqual;
        CullMode = CW;
        AlphaBlendEnable = false;
    }
}
