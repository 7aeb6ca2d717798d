// Dual paraboloid environment mapping (after Jason Zink, "Dual Paraboloid Mapping in the
// Vertex Shader"): the fxrt showcase effect.
//
// Techniques
//   GenerateParaboloidMaps  the article: two passes; the host draws the environment
//                           (everything but the reflector) once per pass; the vertex
//                           shader warps it into the front (+z) and back (-z) paraboloid
//                           of ParaboloidBasis, pixels of the other hemisphere are clipped.
//   GenerateParaboloidMapsSeamless   the same plus a guard band: each map is also drawn a
//                           little past its rim, so bilinear taps at the rim read real
//                           texels instead of the black border (the seam treatment).
//   GenerateParaboloidMapsSubdivided the improved generation: a geometry shader splits
//                           each triangle by its projected edge length in paraboloid space
//                           (up to 8 x 8) before the warp, so edges follow the curved
//                           image of the scene and the rim has no straight-edge holes; each
//                           edge splits by its own length, so neighbours meet without cracks.
//   GenerateParaboloidAtlas one pass fills both maps: a geometry shader emits each
//                           triangle into the left (front) and right (back) half of a 2N x N
//                           atlas (layered rendering without an array texture).
//   RenderScene             the environment drawn normally into the host's framebuffer
//                           (it clears the frame first: draw it before the reflector).
//   ParaboloidReflection    the reflector; its pixel shader is the article's code as
//                           written (reflect, mul by ParaboloidBasis, front/back
//                           coordinates, border-black samplers, max).
//   ParaboloidReflectionSeamless / ParaboloidReflectionAtlas  the seam treatment's
//                           lookup: pick the map by the sign of R.z, clamp addressing.
//   Probe*                  measurements (include/environment_probe.fxh).
//
// Host contract: ParaboloidBasis is the world -> paraboloid-space view matrix of the
// reflector (inverse of its rigid transform, a GLM matrix like every other); it rotates
// with the reflector. fxrt::scene builds it (paraboloidBasis()). Meshes wind
// counter-clockwise seen from their front (GLM convention); with a right-handed camera the
// front faces appear counter-clockwise on screen, so the frame passes cull CW. The front
// paraboloid mirrors (it looks down +z with x right, y up), so it culls CCW; the back map
// negates z and mirrors again, so it culls CW.
//
// Build-time knobs (LoadOptions::defines): PARABOLOID_SIZE (N, default 512),
// PARABOLOID_ATLAS_WIDTH (2N, default 1024) and PARABOLOID_FLOAT (32-bit float maps, for
// the direction-encoding quality measurements).
#include "include/fxrt_common.fxh"
#include "include/environment_probe.fxh"

#ifndef PARABOLOID_SIZE
#define PARABOLOID_SIZE 512
#endif
#ifndef PARABOLOID_ATLAS_WIDTH
#define PARABOLOID_ATLAS_WIDTH 1024
#endif
#ifdef PARABOLOID_FLOAT
#define PARABOLOID_FORMAT "A32B32G32R32F"
#else
#define PARABOLOID_FORMAT "A8R8G8B8"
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

// Guard band of the seam treatment, in z on the unit sphere (0.02 is ~5 rim texels at
// N = 512: more than the one texel a bilinear tap reaches past the rim).
float ParaboloidGuardBand : PARABOLOIDGUARDBAND <
    string UIName = "Seam guard band (z)";
    string UIWidget = "Slider";
    float UIMin = 0.0; float UIMax = 0.1; float UIStep = 0.001;
> = 0.02;

// The subdivided generation splits triangles until projected edges are at most this long.
float SubdivisionEdgeTexels : SUBDIVISIONEDGETEXELS <
    string UIName = "Subdivision edge length (texels)";
    string UIWidget = "Slider";
    float UIMin = 2.0; float UIMax = 256.0; float UIStep = 1.0;
> = 12.0;

// The chunked selective generation's split length (SubdivisionEdgeTexels for its GS): 24
// texels, half the GS output of 12 on the sample scene and still within one rim texel at a
// 16x8 environment (tests/showcase).
float ChunkedEdgeTexels : CHUNKEDEDGETEXELS <
    string UIName = "Chunked subdivision edge length (texels)";
    string UIWidget = "Slider";
    float UIMin = 2.0; float UIMax = 256.0; float UIStep = 1.0;
> = 24.0;

// The chunked selective generation splits an edge only where the warp may bow it by more
// than this (texels; the host passes RendererOptions::subdivisionBowTexels, and draws a chunk
// plainly when its own bound is below it: see SubdivideBowFrontGS).
float SubdivisionBowTexels : SUBDIVISIONBOWTEXELS <
    string UIName = "Subdivision bow threshold (texels)";
    string UIWidget = "Slider";
    float UIMin = 0.01; float UIMax = 4.0; float UIStep = 0.01;
> = 0.25;

texture FrontMap : RENDERCOLORTARGET < int2 Dimensions = {PARABOLOID_SIZE, PARABOLOID_SIZE}; string Format = PARABOLOID_FORMAT; >;
texture BackMap : RENDERCOLORTARGET < int2 Dimensions = {PARABOLOID_SIZE, PARABOLOID_SIZE}; string Format = PARABOLOID_FORMAT; >;
texture ParaboloidDepth : RENDERDEPTHSTENCILTARGET < int2 Dimensions = {PARABOLOID_SIZE, PARABOLOID_SIZE}; string Format = "D24S8"; >;
// Front map in the left half, back map in the right half.
texture ParaboloidAtlas : RENDERCOLORTARGET < int2 Dimensions = {PARABOLOID_ATLAS_WIDTH, PARABOLOID_SIZE}; string Format = PARABOLOID_FORMAT; >;
texture ParaboloidAtlasDepth : RENDERDEPTHSTENCILTARGET < int2 Dimensions = {PARABOLOID_ATLAS_WIDTH, PARABOLOID_SIZE}; string Format = "D24S8"; >;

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

// The seam treatment reads with clamp addressing: the guard band holds real texels past
// the rim, and the lookup picks the map by the sign of R.z instead of max().
sampler FrontClampSampler = sampler_state
{
    Texture = <FrontMap>;
    MinFilter = Linear;
    MagFilter = Linear;
    MipFilter = None;
    AddressU = Clamp;
    AddressV = Clamp;
};

sampler BackClampSampler = sampler_state
{
    Texture = <BackMap>;
    MinFilter = Linear;
    MagFilter = Linear;
    MipFilter = None;
    AddressU = Clamp;
    AddressV = Clamp;
};

sampler AtlasSampler = sampler_state
{
    Texture = <ParaboloidAtlas>;
    MinFilter = Linear;
    MagFilter = Linear;
    MipFilter = None;
    AddressU = Clamp;
    AddressV = Clamp;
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

// The guard-band variant: keeps pixels up to ParaboloidGuardBand past the rim.
float4 GenerateParaboloidGuardPS(GENERATE_VS_OUTPUT IN) : COLOR0
{
    clip(IN.hemisphere + ParaboloidGuardBand);
    return fxrtShade(IN.color, IN.normal);
}

// The guard band cut by the clipper instead of per pixel: the hemisphere + guard band leaves
// the vertex shader as a clip distance, so what lies past the guard band (triangles that
// cross behind the map project across the whole square) is never rasterised, and the pixel
// shader has no discard (early depth testing stays possible). Same coverage as the clip()
// above: both interpolate the same linear value (w = 1).
struct GENERATE_CLIPPED_VS_OUTPUT
{
    float4 position   : POSITION;
    float4 color      : COLOR0;
    float3 normal     : TEXCOORD0;
    float  hemisphere : TEXCOORD1;
    float  guardClip  : SV_ClipDistance0;
};

GENERATE_CLIPPED_VS_OUTPUT GenerateParaboloidClippedVS(FxrtVertex IN, uniform float direction)
{
    GENERATE_VS_OUTPUT v = GenerateParaboloidVS(IN, direction);
    GENERATE_CLIPPED_VS_OUTPUT OUT;
    OUT.position = v.position;
    OUT.color = v.color;
    OUT.normal = v.normal;
    OUT.hemisphere = v.hemisphere;
    OUT.guardClip = v.hemisphere + ParaboloidGuardBand;
    return OUT;
}

// (Its input is GENERATE_VS_OUTPUT, without the clip distance: glslang 12 crashes on a stage
// input struct with an SV_ClipDistance member.)
float4 GenerateParaboloidClippedPS(GENERATE_VS_OUTPUT IN) : COLOR0
{
    return fxrtShade(IN.color, IN.normal);
}

// --- geometry-shader generations ------------------------------------------------------
struct WORLD_VERTEX
{
    float4 worldPosition : TEXCOORD2;
    float4 color         : COLOR0;
    float3 normal        : TEXCOORD0;
};

WORLD_VERTEX WorldVertexVS(FxrtVertex IN)
{
    WORLD_VERTEX OUT;
    OUT.worldPosition = mul(float4(IN.position, 1.0), World);
    OUT.color = IN.color;
    OUT.normal = fxrtWorldNormal(IN.normal);
    return OUT;
}

// What the geometry-shader generations emit (one type for all of them: glslang 12 crashes
// on a translation unit with TriangleStreams of two different vertex types).
struct GS_OUTPUT
{
    float4 position   : POSITION;
    float4 color      : COLOR0;
    float3 normal     : TEXCOORD0;
    float  hemisphere : TEXCOORD1;
    float2 inSquare   : TEXCOORD3;  // position inside its own map's square, [-1, 1]
};

// The article's warp of one world-space point; the denominator is kept off zero so points
// straight behind the map stay finite (they are clipped per pixel anyway).
GS_OUTPUT paraboloidVertex(float3 worldPosition, float4 color, float3 normal, float direction)
{
    GS_OUTPUT OUT;
    float4 P = mul(float4(worldPosition, 1.0), ParaboloidBasis);
    P /= P.w;
    P.z *= direction;
    float L = length(P.xyz);
    P.xyz /= L;
    OUT.hemisphere = P.z;
    P.z = max(P.z + 1.0, 1e-3);
    P.x /= P.z;
    P.y /= P.z;
    P.z = L / ParaboloidFar;
    P.w = 1.0;
    OUT.position = P;
    OUT.inSquare = P.xy;
    OUT.color = color;
    OUT.normal = normal;
    return OUT;
}

// What the subdividing GS emits: position, colour, normal and the guard band as a clip
// distance (no atlas inSquare), 12 floats a vertex, so 80 vertices (n = 8) fit GL's minimum
// of 1024 output components
// (80 x 14 did not: NVIDIA refused to link it). Each shader is compiled from the source its
// entry point reaches, so no translation unit holds streams of both types.
struct SUBDIVIDED_OUTPUT
{
    float4 position   : POSITION;
    float4 color      : COLOR0;
    float3 normal     : TEXCOORD0;
    float  guardClip  : SV_ClipDistance0;  // hemisphere + guard band: the clipper cuts the rest
};

// What SubdividedPS reads (no clip distance in a stage input: see GenerateParaboloidClippedPS).
struct SUBDIVIDED_PS_INPUT
{
    float4 position   : POSITION;
    float4 color      : COLOR0;
    float3 normal     : TEXCOORD0;
};

SUBDIVIDED_OUTPUT subdividedVertex(float3 worldPosition, float4 color, float3 normal, float direction)
{
    GS_OUTPUT v = paraboloidVertex(worldPosition, color, normal, direction);
    SUBDIVIDED_OUTPUT OUT;
    OUT.position = v.position;
    OUT.color = v.color;
    OUT.normal = v.normal;
    OUT.guardClip = v.hemisphere + ParaboloidGuardBand;
    return OUT;
}

// Lexicographic order of two points: the two triangles that share an edge see its
// endpoints in opposite order, and must still compute the same points along it.
bool pointBefore(float3 a, float3 b)
{
    if (a.x != b.x) return a.x < b.x;
    if (a.y != b.y) return a.y < b.y;
    return a.z < b.z;
}

// How many pieces an edge is split into: from its own two warped endpoints only, so both
// triangles that share it split it alike (no T-junctions, so no cracks).
int edgeLevelFor(float2 a, float2 b, float edgeTexels)
{
    float texels = length(a - b) * 0.5 * PARABOLOID_SIZE;
    return (int)clamp(ceil(texels / edgeTexels), 1.0, 8.0);
}

int edgeLevel(float2 a, float2 b)
{
    return edgeLevelFor(a, b, SubdivisionEdgeTexels);
}

// fxrt::paraboloidBowTexels (src/fxrt/scene/sample_scene.cpp) in the shader: the bound on
// how far the warp bows a straight edge of length `edge` inside the world sphere
// (centre, radius), in texels of this map (direction +1 front, -1 back).
float paraboloidBowTexels(float3 centre, float radius, float edge, float direction)
{
    float3 p = mul(float4(centre, 1.0), ParaboloidBasis).xyz;
    p.z *= direction;
    float d = length(p);
    if (d <= radius)
        return 1e30;  // encloses the centre
    const float pi = 3.14159265;
    float edgeAngle = 2.0 * asin(min(1.0, edge / (2.0 * (d - radius))));
    float angularRadius = asin(min(1.0, radius / d));
    float polar = acos(clamp(p.z / d, -1.0, 1.0));
    float keep = acos(clamp(-ParaboloidGuardBand, -1.0, 1.0));
    if (polar - angularRadius - edgeAngle > keep)
        return 0.0;
    float worst = min(pi, min(polar + angularRadius + edgeAngle, keep + edgeAngle));
    float magnification = 1.0 / max(1e-3, 1.0 + cos(worst));
    float len = edgeAngle * magnification;
    return len * len / 8.0 * 0.5 * PARABOLOID_SIZE;
}

// edgeLevel at ChunkedEdgeTexels, but 1 (the edge stays straight) where the bound above, taken on the edge's
// own sphere, says the warp bows it by at most SubdivisionBowTexels (with 1% to spare for
// the shader's float and trig rounding against the host's). An edge inside a chunk that
// the host draws plainly lies in the chunk's bounding sphere and is no longer than its
// longest edge, so its own bound is at most the chunk's: the subdivided neighbour keeps
// the shared edge straight too, and plain and subdivided chunks meet without T-junctions.
// The endpoints go in lexicographic order, so both triangles of an edge compute alike.
int edgeLevelBow(WORLD_VERTEX p, WORLD_VERTEX q, float2 a, float2 b, float direction)
{
    float3 lo = p.worldPosition.xyz;
    float3 hi = q.worldPosition.xyz;
    if (pointBefore(hi, lo))
    {
        lo = q.worldPosition.xyz;
        hi = p.worldPosition.xyz;
    }
    float e = length(hi - lo);
    float bow = paraboloidBowTexels(0.5 * (lo + hi), 0.5 * e, e, direction);
    return bow > SubdivisionBowTexels * 1.01 ? edgeLevelFor(a, b, ChunkedEdgeTexels) : 1;
}

// Point m of n along edge p -> q (grid step of the triangle's n x n split), snapped to the
// nearest of the edge's own level + 1 points, which are computed from the endpoints in
// their lexicographic order: bit-identical in both triangles that share the edge.
WORLD_VERTEX edgePoint(WORLD_VERTEX p, WORLD_VERTEX q, int level, int m, int n)
{
    // Nearest integer to m * level / n in float (exact for these small integers; a vector
    // integer division is scalarised on llvmpipe).
    int k = (int)floor((2.0 * m * level + n) / (2.0 * n));
    WORLD_VERTEX lo = p;
    WORLD_VERTEX hi = q;
    if (pointBefore(q.worldPosition.xyz, p.worldPosition.xyz))
    {
        lo = q;
        hi = p;
        k = level - k;
    }
    float s = (float)k / (float)level;
    WORLD_VERTEX v;
    v.worldPosition = lo.worldPosition * (1.0 - s) + hi.worldPosition * s;
    v.color = lo.color * (1.0 - s) + hi.color * s;
    v.normal = lo.normal * (1.0 - s) + hi.normal * s;
    return v;
}

// Splits the triangle into n x n (n <= 8, from its longest edge in paraboloid texels) and
// warps every new vertex; vertices on an edge snap to that edge's own split (edgeLevel),
// so neighbours that split at other levels still meet without cracks (the snapped grid
// has some zero-area triangles, which rasterise nothing). n x n in row strips is n^2 + 2n
// vertices: 80 for n = 8, of SUBDIVIDED_OUTPUT's 12 floats (960), within GL's minimum
// MAX_GEOMETRY_TOTAL_OUTPUT_COMPONENTS of 1024. (With GS_OUTPUT's 14 floats, 80 x 14 = 1120:
// llvmpipe took it, NVIDIA's driver refused to link it, "can only emit 73 vertices of this size".)
void subdivideTriangle(WORLD_VERTEX IN[3], float direction, bool bowLimited, inout TriangleStream<SUBDIVIDED_OUTPUT> stream)
{
    GS_OUTPUT a = paraboloidVertex(IN[0].worldPosition.xyz, IN[0].color, IN[0].normal, direction);
    GS_OUTPUT b = paraboloidVertex(IN[1].worldPosition.xyz, IN[1].color, IN[1].normal, direction);
    GS_OUTPUT c = paraboloidVertex(IN[2].worldPosition.xyz, IN[2].color, IN[2].normal, direction);
    float guard = -ParaboloidGuardBand;
    if (a.hemisphere < guard && b.hemisphere < guard && c.hemisphere < guard)
        return;  // wholly in the other map
    int levelAB, levelCB, levelAC;
    if (bowLimited)
    {
        levelAB = edgeLevelBow(IN[0], IN[1], a.position.xy, b.position.xy, direction);
        levelCB = edgeLevelBow(IN[2], IN[1], c.position.xy, b.position.xy, direction);
        levelAC = edgeLevelBow(IN[0], IN[2], a.position.xy, c.position.xy, direction);
    }
    else
    {
        levelAB = edgeLevel(a.position.xy, b.position.xy);
        levelCB = edgeLevel(c.position.xy, b.position.xy);
        levelAC = edgeLevel(a.position.xy, c.position.xy);
    }
    int n = max(levelAB, max(levelCB, levelAC));
    float invN = 1.0 / n;

    // Grid point (i, j), 0 <= j <= i <= n: A + i/n (C - A) + j/n (B - C); row n is edge
    // C -> B, column 0 edge A -> C, the diagonal j = i edge A -> B. Row strips
    // b0 t0 b1 t1 ... keep the input's winding (n = 1 emits C, A, B).
    for (int i = 0; i < n; ++i)
    {
        for (int j = 0; j <= i + 1; ++j)
        {
            for (int k = 0; k < 2; ++k)
            {
                int row = i + 1 - k;     // bottom (i + 1) first, then top (i)
                if (k == 1 && j > i)
                    break;
                // One edge point per vertex, its edge picked by selects (geometry-shader lanes
                // run every branch), then the interior point where the vertex is on no edge.
                bool onCB = row == n, onAC = !onCB && j == 0;
                WORLD_VERTEX p = IN[0];
                WORLD_VERTEX q = IN[1];
                if (onCB) p = IN[2];
                if (onAC) q = IN[2];
                int level = onCB ? levelCB : onAC ? levelAC : levelAB;
                WORLD_VERTEX v = edgePoint(p, q, level, onCB ? j : row, n);
                if (!onCB && j != 0 && j != row)
                {
                    float s = row * invN, t = j * invN;
                    float wA = 1.0 - s, wC = s - t, wB = t;
                    v.worldPosition = wA * IN[0].worldPosition + wB * IN[1].worldPosition + wC * IN[2].worldPosition;
                    v.color = wA * IN[0].color + wB * IN[1].color + wC * IN[2].color;
                    v.normal = wA * IN[0].normal + wB * IN[1].normal + wC * IN[2].normal;
                }
                stream.Append(subdividedVertex(v.worldPosition.xyz, v.color, v.normal, direction));
            }
        }
        stream.RestartStrip();
    }
}

[maxvertexcount(80)]
void SubdivideFrontGS(triangle WORLD_VERTEX IN[3], inout TriangleStream<SUBDIVIDED_OUTPUT> stream)
{
    subdivideTriangle(IN, 1.0, false, stream);
}

[maxvertexcount(80)]
void SubdivideBackGS(triangle WORLD_VERTEX IN[3], inout TriangleStream<SUBDIVIDED_OUTPUT> stream)
{
    subdivideTriangle(IN, -1.0, false, stream);
}

// The chunked selective generation's GS: edges split only where they bow (edgeLevelBow).
[maxvertexcount(80)]
void SubdivideBowFrontGS(triangle WORLD_VERTEX IN[3], inout TriangleStream<SUBDIVIDED_OUTPUT> stream)
{
    subdivideTriangle(IN, 1.0, true, stream);
}

[maxvertexcount(80)]
void SubdivideBowBackGS(triangle WORLD_VERTEX IN[3], inout TriangleStream<SUBDIVIDED_OUTPUT> stream)
{
    subdivideTriangle(IN, -1.0, true, stream);
}

// Atlas: one pass, each triangle to both halves (front left, back right). The back copy
// is mirrored by z *= -1, so it is re-wound to keep one cull mode for the pass.
GS_OUTPUT atlasVertex(GS_OUTPUT v, float direction)
{
    v.position.x = v.position.x * 0.5 - 0.5 * direction;
    return v;
}

void emitAtlasCopy(WORLD_VERTEX IN[3], float direction, inout TriangleStream<GS_OUTPUT> stream)
{
    GS_OUTPUT v0 = paraboloidVertex(IN[0].worldPosition.xyz, IN[0].color, IN[0].normal, direction);
    GS_OUTPUT v1 = paraboloidVertex(IN[1].worldPosition.xyz, IN[1].color, IN[1].normal, direction);
    GS_OUTPUT v2 = paraboloidVertex(IN[2].worldPosition.xyz, IN[2].color, IN[2].normal, direction);
    float guard = -ParaboloidGuardBand;
    if (v0.hemisphere < guard && v1.hemisphere < guard && v2.hemisphere < guard)
        return;  // wholly in the other map
    GS_OUTPUT a0 = atlasVertex(v0, direction);
    GS_OUTPUT a1 = atlasVertex(v1, direction);
    GS_OUTPUT a2 = atlasVertex(v2, direction);
    stream.Append(a0);
    if (direction > 0.0)
    {
        stream.Append(a1);
        stream.Append(a2);
    }
    else
    {
        stream.Append(a2);
        stream.Append(a1);
    }
    stream.RestartStrip();
}

[maxvertexcount(6)]
void AtlasGS(triangle WORLD_VERTEX IN[3], inout TriangleStream<GS_OUTPUT> stream)
{
    emitAtlasCopy(IN, 1.0, stream);
    emitAtlasCopy(IN, -1.0, stream);
}

float4 SubdividedPS(SUBDIVIDED_PS_INPUT IN) : COLOR0
{
    return fxrtShade(IN.color, IN.normal);  // past the guard band the clipper cut it
}

float4 AtlasPS(GS_OUTPUT IN) : COLOR0
{
    clip(IN.hemisphere + ParaboloidGuardBand);
    clip(1.0 - abs(IN.inSquare));  // stay inside this map's half of the atlas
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

// The seam treatment's lookup: the same coordinates, the map chosen by the hemisphere of
// R (no black border tap is ever blended in), clamp addressing into the guard band.
float4 lookupSeamless(float3 R)
{
    float2 front;
    front.x = (R.x / (2*(1 + R.z))) + 0.5;
    front.y = 1-((R.y / (2*(1 + R.z))) + 0.5);
    float2 back;
    back.x = (R.x / (2*(1 - R.z))) + 0.5;
    back.y = 1-((R.y / (2*(1 - R.z))) + 0.5);
    float4 forward = tex2D( FrontClampSampler, front );
    float4 backward = tex2D( BackClampSampler, back );
    return R.z >= 0 ? forward : backward;
}

// Atlas lookup: each half clamped to its own texels so filtering never crosses into the
// other map.
float4 lookupAtlas(float3 R)
{
    float2 front;
    front.x = (R.x / (2*(1 + R.z))) + 0.5;
    front.y = 1-((R.y / (2*(1 + R.z))) + 0.5);
    float2 back;
    back.x = (R.x / (2*(1 - R.z))) + 0.5;
    back.y = 1-((R.y / (2*(1 - R.z))) + 0.5);
    float edge = 0.5 / PARABOLOID_ATLAS_WIDTH;
    float2 a = float2(clamp(front.x * 0.5, edge, 0.5 - edge), front.y);
    float2 b = float2(clamp(0.5 + back.x * 0.5, 0.5 + edge, 1.0 - edge), back.y);
    float4 forward = tex2D( AtlasSampler, a );
    float4 backward = tex2D( AtlasSampler, b );
    return R.z >= 0 ? forward : backward;
}

// The seed's lookup as a function, for the probes (the access shader above keeps the
// article's text).
float4 lookupSeed(float3 R)
{
    float2 front;
    front.x = (R.x / (2*(1 + R.z))) + 0.5;
    front.y = 1-((R.y / (2*(1 + R.z))) + 0.5);
    float2 back;
    back.x = (R.x / (2*(1 - R.z))) + 0.5;
    back.y = 1-((R.y / (2*(1 - R.z))) + 0.5);
    float4 forward = tex2D( FrontSampler, front );
    float4 backward = tex2D( BackSampler, back );
    return max(forward, backward);
}

float4 lookupParaboloid(float3 R, int lookup)
{
    if (lookup == 1) return lookupSeamless(R);
    if (lookup == 2) return lookupAtlas(R);
    return lookupSeed(R);
}

float3 reflectedDirection(ACCESS_VS_OUTPUT IN)
{
    float3 N = normalize( IN.normal );
    float3 E = normalize( IN.eye );
    return mul( reflect( E, N ), (float3x3)ParaboloidBasis );
}

float4 ParaboloidReflectionLookupPS(ACCESS_VS_OUTPUT IN, uniform int lookup) : COLOR0
{
    return lookupParaboloid(reflectedDirection(IN), lookup);
}

// lookup: 0 seed (border + max), 1 seamless, 2 atlas; output: 0 angular error, 1 luminance.
float4 ParaboloidProbePS(PROBE_VS_OUTPUT IN, uniform int lookup, uniform int output) : COLOR0
{
    float3 d = probeDirection(IN.texcoord);
    float3 world = mul((float3x3)ParaboloidBasis, d);   // basis -> world (transpose)
    float3 R = mul(world, (float3x3)ParaboloidBasis);   // what the access shader computes
    float4 looked = lookupParaboloid(R, lookup);
    return output == 0 ? encodeProbeError(looked, world) : encodeProbeLuminance(looked);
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
        CullMode = CW;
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
        CullMode = CCW;
        AlphaBlendEnable = false;
    }
}

technique GenerateParaboloidMapsSeamless
{
    pass Front
    <
        string Script = "RenderColorTarget0=FrontMap; RenderDepthStencilTarget=ParaboloidDepth; ClearSetColor=ParaboloidClearColor; ClearSetDepth=ParaboloidClearDepth; Clear=Color; Clear=Depth; Draw=Geometry;";
    >
    {
        VertexShader = compile vs_3_0 GenerateParaboloidVS(1.0);
        PixelShader = compile ps_3_0 GenerateParaboloidGuardPS();
        ZEnable = true;
        ZWriteEnable = true;
        ZFunc = LessEqual;
        CullMode = CW;
        AlphaBlendEnable = false;
    }

    pass Back
    <
        string Script = "RenderColorTarget0=BackMap; RenderDepthStencilTarget=ParaboloidDepth; ClearSetColor=ParaboloidClearColor; ClearSetDepth=ParaboloidClearDepth; Clear=Color; Clear=Depth; Draw=Geometry;";
    >
    {
        VertexShader = compile vs_3_0 GenerateParaboloidVS(-1.0);
        PixelShader = compile ps_3_0 GenerateParaboloidGuardPS();
        ZEnable = true;
        ZWriteEnable = true;
        ZFunc = LessEqual;
        CullMode = CCW;
        AlphaBlendEnable = false;
    }
}

technique GenerateParaboloidMapsSubdivided
{
    pass Front
    <
        string Script = "RenderColorTarget0=FrontMap; RenderDepthStencilTarget=ParaboloidDepth; ClearSetColor=ParaboloidClearColor; ClearSetDepth=ParaboloidClearDepth; Clear=Color; Clear=Depth; Draw=Geometry;";
    >
    {
        VertexShader = compile vs_4_0 WorldVertexVS();
        GeometryShader = compile gs_4_0 SubdivideFrontGS();
        PixelShader = compile ps_4_0 SubdividedPS();
        ZEnable = true;
        ZWriteEnable = true;
        ZFunc = LessEqual;
        CullMode = CW;
        AlphaBlendEnable = false;
    }

    pass Back
    <
        string Script = "RenderColorTarget0=BackMap; RenderDepthStencilTarget=ParaboloidDepth; ClearSetColor=ParaboloidClearColor; ClearSetDepth=ParaboloidClearDepth; Clear=Color; Clear=Depth; Draw=Geometry;";
    >
    {
        VertexShader = compile vs_4_0 WorldVertexVS();
        GeometryShader = compile gs_4_0 SubdivideBackGS();
        PixelShader = compile ps_4_0 SubdividedPS();
        ZEnable = true;
        ZWriteEnable = true;
        ZFunc = LessEqual;
        CullMode = CCW;
        AlphaBlendEnable = false;
    }
}

// The seam treatment with the guard band cut by the clipper (GenerateParaboloidClippedVS).
technique GenerateParaboloidMapsClipped
{
    pass Front
    <
        string Script = "RenderColorTarget0=FrontMap; RenderDepthStencilTarget=ParaboloidDepth; ClearSetColor=ParaboloidClearColor; ClearSetDepth=ParaboloidClearDepth; Clear=Color; Clear=Depth; Draw=Geometry;";
    >
    {
        VertexShader = compile vs_4_0 GenerateParaboloidClippedVS(1.0);
        PixelShader = compile ps_4_0 GenerateParaboloidClippedPS();
        ZEnable = true;
        ZWriteEnable = true;
        ZFunc = LessEqual;
        CullMode = CW;
        AlphaBlendEnable = false;
    }

    pass Back
    <
        string Script = "RenderColorTarget0=BackMap; RenderDepthStencilTarget=ParaboloidDepth; ClearSetColor=ParaboloidClearColor; ClearSetDepth=ParaboloidClearDepth; Clear=Color; Clear=Depth; Draw=Geometry;";
    >
    {
        VertexShader = compile vs_4_0 GenerateParaboloidClippedVS(-1.0);
        PixelShader = compile ps_4_0 GenerateParaboloidClippedPS();
        ZEnable = true;
        ZWriteEnable = true;
        ZFunc = LessEqual;
        CullMode = CCW;
        AlphaBlendEnable = false;
    }
}

// Selective subdivision: the host draws each object through one of two passes per map.
// Objects whose triangles the warp can bend by more than a fraction of a texel (those that
// reach a hemisphere's rim band, where the warp magnifies most, or that enclose the centre,
// like the sky) take the subdividing GS pass; the rest take the plain vertex-shader pass.
// Pass order per map: plain (clears the map), then subdivided (draws into the same targets
// without clearing); both cut the guard band by a clip distance. The two kinds of draw share no edges, so no crack can open between them.
technique GenerateParaboloidMapsSelective
{
    pass FrontPlain
    <
        string Script = "RenderColorTarget0=FrontMap; RenderDepthStencilTarget=ParaboloidDepth; ClearSetColor=ParaboloidClearColor; ClearSetDepth=ParaboloidClearDepth; Clear=Color; Clear=Depth; Draw=Geometry;";
    >
    {
        VertexShader = compile vs_4_0 GenerateParaboloidClippedVS(1.0);
        PixelShader = compile ps_4_0 GenerateParaboloidClippedPS();
        ZEnable = true;
        ZWriteEnable = true;
        ZFunc = LessEqual;
        CullMode = CW;
        AlphaBlendEnable = false;
    }

    pass FrontSubdivided
    <
        string Script = "RenderColorTarget0=FrontMap; RenderDepthStencilTarget=ParaboloidDepth; Draw=Geometry;";
    >
    {
        VertexShader = compile vs_4_0 WorldVertexVS();
        GeometryShader = compile gs_4_0 SubdivideFrontGS();
        PixelShader = compile ps_4_0 SubdividedPS();
        ZEnable = true;
        ZWriteEnable = true;
        ZFunc = LessEqual;
        CullMode = CW;
        AlphaBlendEnable = false;
    }

    pass BackPlain
    <
        string Script = "RenderColorTarget0=BackMap; RenderDepthStencilTarget=ParaboloidDepth; ClearSetColor=ParaboloidClearColor; ClearSetDepth=ParaboloidClearDepth; Clear=Color; Clear=Depth; Draw=Geometry;";
    >
    {
        VertexShader = compile vs_4_0 GenerateParaboloidClippedVS(-1.0);
        PixelShader = compile ps_4_0 GenerateParaboloidClippedPS();
        ZEnable = true;
        ZWriteEnable = true;
        ZFunc = LessEqual;
        CullMode = CCW;
        AlphaBlendEnable = false;
    }

    pass BackSubdivided
    <
        string Script = "RenderColorTarget0=BackMap; RenderDepthStencilTarget=ParaboloidDepth; Draw=Geometry;";
    >
    {
        VertexShader = compile vs_4_0 WorldVertexVS();
        GeometryShader = compile gs_4_0 SubdivideBackGS();
        PixelShader = compile ps_4_0 SubdividedPS();
        ZEnable = true;
        ZWriteEnable = true;
        ZFunc = LessEqual;
        CullMode = CCW;
        AlphaBlendEnable = false;
    }
}

// Chunked selective subdivision: the same four passes, but the host decides per chunk of a
// mesh (fxrt::splitMeshIntoChunks: compact groups of triangles with their own bounding
// spheres), so only the chunks of a big object (the sky) that reach the rim band take the
// subdividing pass, and its GS splits only the edges that bow (edgeLevelBow), which keeps
// every edge a plain chunk shares with a subdivided one straight on both sides.
technique GenerateParaboloidMapsChunked
{
    pass FrontPlain
    <
        string Script = "RenderColorTarget0=FrontMap; RenderDepthStencilTarget=ParaboloidDepth; ClearSetColor=ParaboloidClearColor; ClearSetDepth=ParaboloidClearDepth; Clear=Color; Clear=Depth; Draw=Geometry;";
    >
    {
        VertexShader = compile vs_4_0 GenerateParaboloidClippedVS(1.0);
        PixelShader = compile ps_4_0 GenerateParaboloidClippedPS();
        ZEnable = true;
        ZWriteEnable = true;
        ZFunc = LessEqual;
        CullMode = CW;
        AlphaBlendEnable = false;
    }

    pass FrontSubdivided
    <
        string Script = "RenderColorTarget0=FrontMap; RenderDepthStencilTarget=ParaboloidDepth; Draw=Geometry;";
    >
    {
        VertexShader = compile vs_4_0 WorldVertexVS();
        GeometryShader = compile gs_4_0 SubdivideBowFrontGS();
        PixelShader = compile ps_4_0 SubdividedPS();
        ZEnable = true;
        ZWriteEnable = true;
        ZFunc = LessEqual;
        CullMode = CW;
        AlphaBlendEnable = false;
    }

    pass BackPlain
    <
        string Script = "RenderColorTarget0=BackMap; RenderDepthStencilTarget=ParaboloidDepth; ClearSetColor=ParaboloidClearColor; ClearSetDepth=ParaboloidClearDepth; Clear=Color; Clear=Depth; Draw=Geometry;";
    >
    {
        VertexShader = compile vs_4_0 GenerateParaboloidClippedVS(-1.0);
        PixelShader = compile ps_4_0 GenerateParaboloidClippedPS();
        ZEnable = true;
        ZWriteEnable = true;
        ZFunc = LessEqual;
        CullMode = CCW;
        AlphaBlendEnable = false;
    }

    pass BackSubdivided
    <
        string Script = "RenderColorTarget0=BackMap; RenderDepthStencilTarget=ParaboloidDepth; Draw=Geometry;";
    >
    {
        VertexShader = compile vs_4_0 WorldVertexVS();
        GeometryShader = compile gs_4_0 SubdivideBowBackGS();
        PixelShader = compile ps_4_0 SubdividedPS();
        ZEnable = true;
        ZWriteEnable = true;
        ZFunc = LessEqual;
        CullMode = CCW;
        AlphaBlendEnable = false;
    }
}

technique GenerateParaboloidAtlas
{
    pass Both
    <
        string Script = "RenderColorTarget0=ParaboloidAtlas; RenderDepthStencilTarget=ParaboloidAtlasDepth; ClearSetColor=ParaboloidClearColor; ClearSetDepth=ParaboloidClearDepth; Clear=Color; Clear=Depth; Draw=Geometry;";
    >
    {
        VertexShader = compile vs_4_0 WorldVertexVS();
        GeometryShader = compile gs_4_0 AtlasGS();
        PixelShader = compile ps_4_0 AtlasPS();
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
        string Script = "RenderColorTarget0=; RenderDepthStencilTarget=; ClearSetColor=FrameClearColor; ClearSetDepth=FrameClearDepth; Clear=Color; Clear=Depth; Draw=Geometry;";
    >
    {
        VertexShader = compile vs_3_0 SceneVS();
        PixelShader = compile ps_3_0 ScenePS();
        ZEnable = true;
        ZWriteEnable = true;
        ZFunc = LessEqual;
        CullMode = CCW;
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
        CullMode = CCW;
        AlphaBlendEnable = false;
    }
}

technique ParaboloidReflectionSeamless
{
    pass Reflector
    <
        string Script = "RenderColorTarget0=; RenderDepthStencilTarget=; Draw=Geometry;";
    >
    {
        VertexShader = compile vs_3_0 ParaboloidReflectionVS();
        PixelShader = compile ps_3_0 ParaboloidReflectionLookupPS(1);
        ZEnable = true;
        ZWriteEnable = true;
        ZFunc = LessEqual;
        CullMode = CCW;
        AlphaBlendEnable = false;
    }
}

technique ParaboloidReflectionAtlas
{
    pass Reflector
    <
        string Script = "RenderColorTarget0=; RenderDepthStencilTarget=; Draw=Geometry;";
    >
    {
        VertexShader = compile vs_3_0 ParaboloidReflectionVS();
        PixelShader = compile ps_3_0 ParaboloidReflectionLookupPS(2);
        ZEnable = true;
        ZWriteEnable = true;
        ZFunc = LessEqual;
        CullMode = CCW;
        AlphaBlendEnable = false;
    }
}

technique ProbeErrorSeed
{
    pass Probe
    <
        string Script = "RenderColorTarget0=; RenderDepthStencilTarget=; Draw=Geometry;";
    >
    {
        VertexShader = compile vs_3_0 ProbeVS();
        PixelShader = compile ps_3_0 ParaboloidProbePS(0, 0);
        ZEnable = false;
        ZWriteEnable = false;
        CullMode = None;
        AlphaBlendEnable = false;
    }
}

technique ProbeErrorSeamless
{
    pass Probe
    <
        string Script = "RenderColorTarget0=; RenderDepthStencilTarget=; Draw=Geometry;";
    >
    {
        VertexShader = compile vs_3_0 ProbeVS();
        PixelShader = compile ps_3_0 ParaboloidProbePS(1, 0);
        ZEnable = false;
        ZWriteEnable = false;
        CullMode = None;
        AlphaBlendEnable = false;
    }
}

technique ProbeErrorAtlas
{
    pass Probe
    <
        string Script = "RenderColorTarget0=; RenderDepthStencilTarget=; Draw=Geometry;";
    >
    {
        VertexShader = compile vs_3_0 ProbeVS();
        PixelShader = compile ps_3_0 ParaboloidProbePS(2, 0);
        ZEnable = false;
        ZWriteEnable = false;
        CullMode = None;
        AlphaBlendEnable = false;
    }
}

technique ProbeLuminanceSeed
{
    pass Probe
    <
        string Script = "RenderColorTarget0=; RenderDepthStencilTarget=; Draw=Geometry;";
    >
    {
        VertexShader = compile vs_3_0 ProbeVS();
        PixelShader = compile ps_3_0 ParaboloidProbePS(0, 1);
        ZEnable = false;
        ZWriteEnable = false;
        CullMode = None;
        AlphaBlendEnable = false;
    }
}

technique ProbeLuminanceSeamless
{
    pass Probe
    <
        string Script = "RenderColorTarget0=; RenderDepthStencilTarget=; Draw=Geometry;";
    >
    {
        VertexShader = compile vs_3_0 ProbeVS();
        PixelShader = compile ps_3_0 ParaboloidProbePS(1, 1);
        ZEnable = false;
        ZWriteEnable = false;
        CullMode = None;
        AlphaBlendEnable = false;
    }
}

technique ProbeLuminanceAtlas
{
    pass Probe
    <
        string Script = "RenderColorTarget0=; RenderDepthStencilTarget=; Draw=Geometry;";
    >
    {
        VertexShader = compile vs_3_0 ProbeVS();
        PixelShader = compile ps_3_0 ParaboloidProbePS(2, 1);
        ZEnable = false;
        ZWriteEnable = false;
        CullMode = None;
        AlphaBlendEnable = false;
    }
}
