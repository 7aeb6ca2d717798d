#include "paraboloid_hand_gl.h"

#include <algorithm>
#include <cstring>

#include <glm/gtc/type_ptr.hpp>

#include "fxrt/scene/environment_mapping.h"
#include "fxrt/scene/primitives.h"

namespace fxrt::showcase::bench {
namespace {

// --- Own GLSL: the effects' math, written directly ------------------------------------
// One std140 block for all programs (column-major matrices: GLM memory as it is).
const char* kOwnCommon = R"(
layout(std140, binding = 0) uniform Object {
    mat4 World; mat4 WorldViewProjection; mat4 ParaboloidBasis; mat4 SphereMapBasis;
    vec4 MaterialColor; vec4 LightDirection; vec4 LightColor; vec4 AmbientColor; vec4 CameraPosition;
    float Emissive; float ParaboloidFar; float ParaboloidGuardBand; float CubeNear;
    float CubeFar; float SphereMapFar; float SphereMapBackCap; float SubdivisionEdgeTexels;
    float ChunkedEdgeTexels; float SubdivisionBowTexels;
};
vec3 worldNormal(vec3 n) { return normalize(mat3(World) * n); }
// fxrtShade: Lambert + ambient from uniforms, blended towards unlit by Emissive. With
// CONSTANT_LIGHT the light is the effects' default baked in (what the first baseline did).
#ifdef CONSTANT_LIGHT
#define LIGHT_DIRECTION vec3(0.4, 0.8, 0.45)
#define LIGHT_COLOR vec3(1.0, 0.97, 0.9)
#define AMBIENT_COLOR vec3(0.18, 0.2, 0.24)
#else
#define LIGHT_DIRECTION LightDirection.xyz
#define LIGHT_COLOR LightColor.rgb
#define AMBIENT_COLOR AmbientColor.rgb
#endif
vec4 shade(vec4 c, vec3 n) {
    float lambert = clamp(dot(normalize(n), normalize(LIGHT_DIRECTION)), 0.0, 1.0);
    vec3 lit = AMBIENT_COLOR + LIGHT_COLOR * lambert;
    vec4 base = c * MaterialColor;
    return vec4(base.rgb * mix(lit, vec3(1.0), Emissive), base.a);
}
)";
// Member, std140 offset, column-major matrix?
struct OwnMember { const char* name; uint32_t offset; uint32_t components; bool matrix; };
const OwnMember kOwnMembers[] = {
    {"World", 0, 16, true}, {"WorldViewProjection", 64, 16, true}, {"ParaboloidBasis", 128, 16, true},
    {"SphereMapBasis", 192, 16, true}, {"MaterialColor", 256, 4, false}, {"LightDirection", 272, 3, false},
    {"LightColor", 288, 3, false}, {"AmbientColor", 304, 3, false}, {"CameraPosition", 320, 3, false},
    {"Emissive", 336, 1, false}, {"ParaboloidFar", 340, 1, false}, {"ParaboloidGuardBand", 344, 1, false},
    {"CubeNear", 348, 1, false}, {"CubeFar", 352, 1, false}, {"SphereMapFar", 356, 1, false},
    {"SphereMapBackCap", 360, 1, false}, {"SubdivisionEdgeTexels", 364, 1, false}, {"ChunkedEdgeTexels", 368, 1, false},
    {"SubdivisionBowTexels", 372, 1, false}};
constexpr uint32_t kOwnBlockSize = 384;

const char* kInputs = R"(
layout(location = 0) in vec3 position; layout(location = 1) in vec3 normal; layout(location = 3) in vec4 color;
)";
const char* kShadedOut = R"(
layout(location = 0) out vec4 vColor; layout(location = 1) out vec3 vNormal; layout(location = 2) out float vClip;
)";
// The article's vertex-shader warp (DIRECTION +1 front, -1 back).
const char* kParaboloidVs = R"(
void main() {
    vec4 P = ParaboloidBasis * (World * vec4(position, 1.0));
    P /= P.w;
    P.z *= DIRECTION;
    float L = length(P.xyz);
    P.xyz /= L;
    vClip = P.z;
#ifdef HW_CLIP
    gl_ClipDistance[0] = P.z + ParaboloidGuardBand;  // the clipper cuts past the guard band
#endif
    P.z += 1.0;
    P.xy /= P.z;
    gl_Position = vec4(P.xy, L / ParaboloidFar, 1.0);
    vColor = color;
    vNormal = worldNormal(normal);
})";
const char* kCubeVs = R"(
const vec3 R[6] = vec3[](vec3(0,0,-1), vec3(0,0,1), vec3(1,0,0), vec3(1,0,0), vec3(1,0,0), vec3(-1,0,0));
const vec3 U[6] = vec3[](vec3(0,1,0), vec3(0,1,0), vec3(0,0,-1), vec3(0,0,1), vec3(0,1,0), vec3(0,1,0));
const vec3 F[6] = vec3[](vec3(1,0,0), vec3(-1,0,0), vec3(0,1,0), vec3(0,-1,0), vec3(0,0,1), vec3(0,0,-1));
void main() {
    vec3 p = (ParaboloidBasis * (World * vec4(position, 1.0))).xyz;
    vec3 f = vec3(dot(p, R[FACE]), dot(p, U[FACE]), dot(p, F[FACE]));
    float a = CubeFar / (CubeFar - CubeNear);
    gl_Position = vec4(f.x, f.y, f.z * a - CubeNear * a, f.z);
    vColor = color;
    vNormal = worldNormal(normal);
    vClip = 1.0;
})";
const char* kSphereVs = R"(
void main() {
    vec4 P = SphereMapBasis * (World * vec4(position, 1.0));
    float L = length(P.xyz);
    vec3 d = P.xyz / L;
    vClip = d.z + 1.0 - SphereMapBackCap;
    float k = inversesqrt(max(2.0 * (1.0 + d.z), 1e-6));
    gl_Position = vec4(d.x * k, d.y * k, L / SphereMapFar, 1.0);
    vColor = color;
    vNormal = worldNormal(normal);
})";
const char* kSceneVs = R"(
void main() { gl_Position = WorldViewProjection * vec4(position, 1.0); vColor = color; vNormal = worldNormal(normal); vClip = 1.0; })";
// CLIP: the per-pixel clip of the pass (vClip + CLIP_OFFSET < 0 is discarded), or none.
const char* kShadeFs = R"(
layout(location = 0) in vec4 vColor; layout(location = 1) in vec3 vNormal; layout(location = 2) in float vClip;
layout(location = 0) out vec4 outColor;
void main() {
#ifdef CLIP_OFFSET
    if (vClip + CLIP_OFFSET < 0.0) discard;
#endif
    outColor = shade(vColor, vNormal);
})";
// Geometry-shader generations: the vertex shader hands world positions on.
const char* kWorldVs = R"(
layout(location = 0) out vec4 wPosition; layout(location = 1) out vec4 wColor; layout(location = 2) out vec3 wNormal;
void main() { wPosition = World * vec4(position, 1.0); wColor = color; wNormal = worldNormal(normal); })";
// The geometry-shader generations' warp (the effect's paraboloidVertex): the denominator is
// kept off zero so points straight behind the map stay finite (they are clipped per pixel).
const char* kGsWarp = R"(
vec4 warp(vec3 p, float direction, out float hemisphere) {
    vec4 P = ParaboloidBasis * vec4(p, 1.0);
    P /= P.w;
    P.z *= direction;
    float L = length(P.xyz);
    P.xyz /= L;
    hemisphere = P.z;
    P.z = max(P.z + 1.0, 1e-3);
    return vec4(P.xy / P.z, L / ParaboloidFar, 1.0);
}
)";
const char* kAtlasGs = R"(
layout(triangles) in; layout(triangle_strip, max_vertices = 6) out;
layout(location = 0) in vec4 wPosition[]; layout(location = 1) in vec4 wColor[]; layout(location = 2) in vec3 wNormal[];
layout(location = 0) out vec4 vColor; layout(location = 1) out vec3 vNormal; layout(location = 2) out float vClip;
layout(location = 3) out vec2 vSquare;
void emitCopy(float direction) {
    vec4 c[3]; float h[3];
    for (int i = 0; i < 3; ++i) c[i] = warp(wPosition[i].xyz, direction, h[i]);
    float guard = -ParaboloidGuardBand;
    if (h[0] < guard && h[1] < guard && h[2] < guard) return;
    for (int k = 0; k < 3; ++k) {
        int i = direction > 0.0 ? k : (3 - k) % 3;  // the back copy is mirrored: re-wind it
        vSquare = c[i].xy;
        gl_Position = vec4(c[i].x * 0.5 - 0.5 * direction, c[i].yzw);
        vColor = wColor[i]; vNormal = wNormal[i]; vClip = h[i];
        EmitVertex();
    }
    EndPrimitive();
}
void main() { emitCopy(1.0); emitCopy(-1.0); })";
const char* kAtlasFs = R"(
layout(location = 0) in vec4 vColor; layout(location = 1) in vec3 vNormal; layout(location = 2) in float vClip;
layout(location = 3) in vec2 vSquare; layout(location = 0) out vec4 outColor;
void main() {
    if (vClip + ParaboloidGuardBand < 0.0 || any(greaterThan(abs(vSquare), vec2(1.0)))) discard;
    outColor = shade(vColor, vNormal);
})";
// The improved generation: the effect's crack-free split (edge levels from each edge's own
// warped length, edge points in lexicographic endpoint order, grid vertices snapped onto them).
const char* kSubdivideGs = R"(
layout(triangles) in; layout(triangle_strip, max_vertices = 80) out;
layout(location = 0) in vec4 wPosition[]; layout(location = 1) in vec4 wColor[]; layout(location = 2) in vec3 wNormal[];
layout(location = 0) out vec4 vColor; layout(location = 1) out vec3 vNormal;
#ifndef HW_CLIP
layout(location = 2) out float vClip;
#endif
bool before(vec3 a, vec3 b) { return a.x != b.x ? a.x < b.x : a.y != b.y ? a.y < b.y : a.z < b.z; }
int edgeLevel(vec2 a, vec2 b) { return int(clamp(ceil(length(a - b) * 0.5 * PARABOLOID_SIZE / SubdivisionEdgeTexels), 1.0, 8.0)); }
#ifdef BOW_LIMITED
// The chunked generation's edge test (the effect's paraboloidBowTexels on the edge's own sphere).
float bowTexels(vec3 centre, float radius, float edge) {
    vec3 p = (ParaboloidBasis * vec4(centre, 1.0)).xyz;
    p.z *= DIRECTION;
    float d = length(p);
    if (d <= radius) return 1e30;
    float edgeAngle = 2.0 * asin(min(1.0, edge / (2.0 * (d - radius))));
    float angularRadius = asin(min(1.0, radius / d));
    float polar = acos(clamp(p.z / d, -1.0, 1.0));
    float keep = acos(clamp(-ParaboloidGuardBand, -1.0, 1.0));
    if (polar - angularRadius - edgeAngle > keep) return 0.0;
    float worst = min(3.14159265, min(polar + angularRadius + edgeAngle, keep + edgeAngle));
    float len = edgeAngle / max(1e-3, 1.0 + cos(worst));
    return len * len / 8.0 * 0.5 * PARABOLOID_SIZE;
}
int edgeLevelBow(vec3 p, vec3 q, vec2 a, vec2 b) {
    bool swap = before(q, p);
    vec3 lo = swap ? q : p, hi = swap ? p : q;
    float e = length(hi - lo);
    return bowTexels(0.5 * (lo + hi), 0.5 * e, e) > SubdivisionBowTexels * 1.01
               ? int(clamp(ceil(length(a - b) * 0.5 * PARABOLOID_SIZE / ChunkedEdgeTexels), 1.0, 8.0)) : 1;
}
#endif
void emitPoint(vec4 p, vec4 c, vec3 n) {
    float h;
    gl_Position = warp(p.xyz, DIRECTION, h);
    vColor = c; vNormal = n;
#ifdef HW_CLIP
    gl_ClipDistance[0] = h + ParaboloidGuardBand;
#else
    vClip = h;
#endif
    EmitVertex();
}
// Endpoints by value (dynamic indexing of the GS inputs is slow on llvmpipe); the caller
// warps and emits once, after the branches (llvmpipe runs GS lanes masked through every branch).
void edgePoint(vec4 pPos, vec4 pCol, vec3 pNrm, vec4 qPos, vec4 qCol, vec3 qNrm, int level, int m, int n,
               out vec4 pos, out vec4 col, out vec3 nrm) {
    int k = int(floor((2.0 * float(m * level) + float(n)) / (2.0 * float(n))));
    if (before(qPos.xyz, pPos.xyz)) {
        vec4 tp = pPos; pPos = qPos; qPos = tp;
        vec4 tc = pCol; pCol = qCol; qCol = tc;
        vec3 tn = pNrm; pNrm = qNrm; qNrm = tn;
        k = level - k;
    }
    float s = float(k) / float(level);
    pos = pPos * (1.0 - s) + qPos * s;
    col = pCol * (1.0 - s) + qCol * s;
    nrm = pNrm * (1.0 - s) + qNrm * s;
}
void main() {
    float h[3]; vec4 c[3];
    c[0] = warp(wPosition[0].xyz, DIRECTION, h[0]); c[1] = warp(wPosition[1].xyz, DIRECTION, h[1]);
    c[2] = warp(wPosition[2].xyz, DIRECTION, h[2]);
    float guard = -ParaboloidGuardBand;
    if (h[0] < guard && h[1] < guard && h[2] < guard) return;
#ifdef BOW_LIMITED
    int levelAB = edgeLevelBow(wPosition[0].xyz, wPosition[1].xyz, c[0].xy, c[1].xy);
    int levelCB = edgeLevelBow(wPosition[2].xyz, wPosition[1].xyz, c[2].xy, c[1].xy);
    int levelAC = edgeLevelBow(wPosition[0].xyz, wPosition[2].xyz, c[0].xy, c[2].xy);
#else
    int levelAB = edgeLevel(c[0].xy, c[1].xy), levelCB = edgeLevel(c[2].xy, c[1].xy), levelAC = edgeLevel(c[0].xy, c[2].xy);
#endif
    int n = max(levelAB, max(levelCB, levelAC));
    float invN = 1.0 / float(n);
    for (int i = 0; i < n; ++i) {
        for (int j = 0; j <= i + 1; ++j)
            for (int k = 0; k < 2; ++k) {
                int row = i + 1 - k;
                if (k == 1 && j > i) break;
                vec4 pos, col; vec3 nrm;
                bool onCB = row == n, onAC = !onCB && j == 0;
                edgePoint(onCB ? wPosition[2] : wPosition[0], onCB ? wColor[2] : wColor[0], onCB ? wNormal[2] : wNormal[0],
                          onAC ? wPosition[2] : wPosition[1], onAC ? wColor[2] : wColor[1], onAC ? wNormal[2] : wNormal[1],
                          onCB ? levelCB : onAC ? levelAC : levelAB, onCB ? j : row, n, pos, col, nrm);
                if (!onCB && j != 0 && j != row) {
                    float s = float(row) * invN, t = float(j) * invN;
                    float wA = 1.0 - s, wC = s - t, wB = t;
                    pos = wA * wPosition[0] + wB * wPosition[1] + wC * wPosition[2];
                    col = wA * wColor[0] + wB * wColor[1] + wC * wColor[2];
                    nrm = wA * wNormal[0] + wB * wNormal[1] + wC * wNormal[2];
                }
                emitPoint(pos, col, nrm);
            }
        EndPrimitive();
    }
})";
const char* kCubeLayeredVs = R"(
layout(location = 0) out vec4 wPosition; layout(location = 1) out vec4 wColor; layout(location = 2) out vec3 wNormal;
void main() { wPosition = ParaboloidBasis * (World * vec4(position, 1.0)); wColor = color; wNormal = worldNormal(normal); })";
const char* kCubeLayeredGs = R"(
layout(triangles) in; layout(triangle_strip, max_vertices = 18) out;
layout(location = 0) in vec4 wPosition[]; layout(location = 1) in vec4 wColor[]; layout(location = 2) in vec3 wNormal[];
layout(location = 0) out vec4 vColor; layout(location = 1) out vec3 vNormal; layout(location = 2) out float vClip;
const vec3 R[6] = vec3[](vec3(0,0,-1), vec3(0,0,1), vec3(1,0,0), vec3(1,0,0), vec3(1,0,0), vec3(-1,0,0));
const vec3 U[6] = vec3[](vec3(0,1,0), vec3(0,1,0), vec3(0,0,-1), vec3(0,0,1), vec3(0,1,0), vec3(0,1,0));
const vec3 F[6] = vec3[](vec3(1,0,0), vec3(-1,0,0), vec3(0,1,0), vec3(0,-1,0), vec3(0,0,1), vec3(0,0,-1));
void main() {
    float a = CubeFar / (CubeFar - CubeNear);
    for (int face = 0; face < 6; ++face) {
        vec4 c[3];
        for (int i = 0; i < 3; ++i) {
            vec3 p = wPosition[i].xyz;
            vec3 f = vec3(dot(p, R[face]), dot(p, U[face]), dot(p, F[face]));
            c[i] = vec4(f.x, f.y, f.z * a - CubeNear * a, f.z);
        }
        if ((c[0].x > c[0].w && c[1].x > c[1].w && c[2].x > c[2].w) || (c[0].x < -c[0].w && c[1].x < -c[1].w && c[2].x < -c[2].w) ||
            (c[0].y > c[0].w && c[1].y > c[1].w && c[2].y > c[2].w) || (c[0].y < -c[0].w && c[1].y < -c[1].w && c[2].y < -c[2].w) ||
            (c[0].z < 0.0 && c[1].z < 0.0 && c[2].z < 0.0))
            continue;
        for (int i = 0; i < 3; ++i) {
            gl_Layer = face; gl_Position = c[i]; vColor = wColor[i]; vNormal = wNormal[i]; vClip = 1.0;
            EmitVertex();
        }
        EndPrimitive();
    }
})";
// The reflector.
const char* kReflectVs = R"(
layout(location = 0) out vec3 vNormal; layout(location = 1) out vec3 vEye;
void main() { vec4 w = World * vec4(position, 1.0); gl_Position = WorldViewProjection * vec4(position, 1.0);
              vNormal = worldNormal(normal); vEye = w.xyz - CameraPosition.xyz; })";
const char* kReflectFsHead = R"(
layout(location = 0) in vec3 vNormal; layout(location = 1) in vec3 vEye; layout(location = 0) out vec4 outColor;
vec3 reflected(mat4 basis) { return mat3(basis) * reflect(normalize(vEye), normalize(vNormal)); }
vec2 frontUv(vec3 R) { return vec2(R.x / (2.0 * (1.0 + R.z)) + 0.5, 1.0 - (R.y / (2.0 * (1.0 + R.z)) + 0.5)); }
vec2 backUv(vec3 R) { return vec2(R.x / (2.0 * (1.0 - R.z)) + 0.5, 1.0 - (R.y / (2.0 * (1.0 - R.z)) + 0.5)); }
)";
const char* kReflectArticleFs = R"(
layout(binding = 0) uniform sampler2D frontMap; layout(binding = 1) uniform sampler2D backMap;
void main() { vec3 R = reflected(ParaboloidBasis); outColor = max(texture(frontMap, frontUv(R)), texture(backMap, backUv(R))); })";
const char* kReflectSeamlessFs = R"(
layout(binding = 0) uniform sampler2D frontMap; layout(binding = 1) uniform sampler2D backMap;
void main() { vec3 R = reflected(ParaboloidBasis); vec4 f = texture(frontMap, frontUv(R)), b = texture(backMap, backUv(R));
              outColor = R.z >= 0.0 ? f : b; })";
const char* kReflectAtlasFs = R"(
layout(binding = 0) uniform sampler2D atlas;
void main() {
    vec3 R = reflected(ParaboloidBasis);
    float edge = 0.5 / ATLAS_WIDTH;
    vec2 f = frontUv(R), b = backUv(R);
    vec4 fc = texture(atlas, vec2(clamp(f.x * 0.5, edge, 0.5 - edge), f.y));
    vec4 bc = texture(atlas, vec2(clamp(0.5 + b.x * 0.5, 0.5 + edge, 1.0 - edge), b.y));
    outColor = R.z >= 0.0 ? fc : bc;
})";
const char* kReflectCubeFs = R"(
layout(binding = 0) uniform samplerCube envMap;
void main() { outColor = texture(envMap, reflected(ParaboloidBasis)); })";
const char* kReflectSphereFs = R"(
layout(binding = 0) uniform sampler2D sphereMap;
void main() {
    vec3 R = reflected(SphereMapBasis);
    float m = 2.0 * sqrt(R.x * R.x + R.y * R.y + (R.z + 1.0) * (R.z + 1.0));
    outColor = texture(sphereMap, vec2(R.x / m + 0.5, 0.5 - R.y / m));
})";

const char* kTechniques[] = {"GenerateParaboloidMaps", "GenerateParaboloidMapsSeamless", "GenerateParaboloidMapsSubdivided",
                             "GenerateParaboloidAtlas", "GenerateCubeMap", "GenerateCubeMapLayered", "GenerateSphereMap",
                             "GenerateParaboloidMapsSelective", "GenerateParaboloidMapsClipped", "GenerateParaboloidMapsChunked"};
constexpr int kMethods = 10;
int effectOf(HandMethod m) {
    return m == HandMethod::CubeSixPass || m == HandMethod::CubeLayered ? 1 : m == HandMethod::Sphere ? 2 : 0;
}
const char* reflectorTechnique(HandMethod m) {
    switch (m) {
        case HandMethod::ParaboloidTwoPass: return "ParaboloidReflection";
        case HandMethod::ParaboloidGuard:
        case HandMethod::ParaboloidSubdivided:
        case HandMethod::ParaboloidSelective:
        case HandMethod::ParaboloidChunked:
        case HandMethod::ParaboloidClipped: return "ParaboloidReflectionSeamless";
        case HandMethod::ParaboloidAtlas: return "ParaboloidReflectionAtlas";
        case HandMethod::CubeSixPass:
        case HandMethod::CubeLayered: return "CubeReflection";
        case HandMethod::Sphere: return "SphereReflection";
    }
    return "";
}

}  // namespace

struct HandGl::Program {
    GLuint name = 0;
    bool clipDistance = false;  // writes gl_ClipDistance[0]: GL_CLIP_DISTANCE0 on while it draws
    std::vector<std::pair<std::string, GLuint>> inputs;  // semantic, location
    struct TextureUse { GLuint unit; std::string texture; bool border; };
    std::vector<TextureUse> textures;
    int effect = 0;  // whose uniform block it reads
};

struct HandGl::PassSpec {
    const Program* program = nullptr;
    std::string target;  // colour texture
    int layer = -1;      // cube face, or -1 for the whole (layered) texture
    std::string depth;
    uint32_t width = 0, height = 0;
    GLenum cull = GL_BACK;
    int hemisphere = 0, face = -1;  // host culling of this pass
    bool clear = true;
    int subdivided = -1;  // selective: -1 every object, 0 the plainly drawn ones of this hemisphere, 1 the subdivided ones
    bool chunked = false;  // selective per chunk (ParaboloidChunked)
};

// The uniform block of one effect: a CPU copy, the members by name, a dirty range; one
// NamedBufferSubData of the changed range before each draw, as fxrt's ParameterStore does.
struct HandGl::Block {
    struct Member { uint32_t offset = 0, components = 0, matrixStride = 16; bool matrix = false, rowMajor = false; };
    std::map<std::string, Member> members;
    std::vector<uint8_t> shadow;
    GLuint buffer = 0, binding = 0;
    uint32_t dirtyBegin = UINT32_MAX, dirtyEnd = 0;

    void put(uint32_t offset, float v) {
        if (offset + 4 > shadow.size()) return;
        float old;
        std::memcpy(&old, &shadow[offset], 4);
        if (old == v) return;
        std::memcpy(&shadow[offset], &v, 4);
        dirtyBegin = std::min(dirtyBegin, offset);
        dirtyEnd = std::max(dirtyEnd, offset + 4);
    }
    void set(const std::string& name, const float* values, uint32_t count) {
        auto it = members.find(name);
        if (it == members.end()) return;
        const Member& m = it->second;
        if (!m.matrix) {
            for (uint32_t k = 0; k < std::min(count, m.components); ++k) put(m.offset + 4 * k, values[k]);
            return;
        }
        // values: GLM memory (column c at 4c). Column-major storage keeps it; row-major
        // storage (fxrt's HLSL blocks) holds row r of the matrix at r * stride.
        for (uint32_t c = 0; c < 4; ++c)
            for (uint32_t r = 0; r < 4; ++r)
                put(m.rowMajor ? m.offset + r * m.matrixStride + 4 * c : m.offset + c * m.matrixStride + 4 * r, values[c * 4 + r]);
    }
    void set(const std::string& name, const glm::mat4& v) { set(name, glm::value_ptr(v), 16); }
    void set(const std::string& name, const glm::vec4& v) { set(name, glm::value_ptr(v), 4); }
    void set(const std::string& name, float v) { set(name, &v, 1); }
    // A scalar member's current value (`fallback` when the block has no such member).
    float get(const std::string& name, float fallback) const {
        auto it = members.find(name);
        if (it == members.end() || it->second.offset + 4 > shadow.size()) return fallback;
        float v;
        std::memcpy(&v, &shadow[it->second.offset], 4);
        return v;
    }
    void commit(const gl::Functions& g) {
        if (dirtyBegin >= dirtyEnd) return;
        g.NamedBufferSubData(buffer, GLintptr(dirtyBegin), GLsizeiptr(dirtyEnd - dirtyBegin), shadow.data() + dirtyBegin);
        dirtyBegin = UINT32_MAX;
        dirtyEnd = 0;
    }
};

struct HandGl::GpuMesh {
    GLsizei count = 0;
    std::vector<GLuint> buffers;                        // per stream, by semantic below
    std::vector<std::pair<std::string, GLuint>> streams;  // semantic -> buffer
    std::vector<uint32_t> components;
    GLuint indices = 0;
    std::map<std::string, GLuint> vaos;  // per program input layout
};

HandGl::HandGl(gl::Device& device, const SampleScene& scene, const HandSizes& sizes, HandShaders shaders)
    : m_gl(device.functions()), m_device(device), m_scene(scene), m_sizes(sizes), m_shaders(shaders) {}

HandGl::~HandGl() {
    const gl::Functions& g = m_gl;
    for (auto& [k, p] : m_programs) g.DeleteProgram(p->name);
    for (auto& [k, t] : m_textures) g.DeleteTextures(1, &t);
    for (auto& [k, f] : m_framebuffers) g.DeleteFramebuffers(1, &f);
    for (auto& m : m_meshes) {
        g.DeleteBuffers(GLsizei(m->buffers.size()), m->buffers.data());
        for (auto& [k, v] : m->vaos) g.DeleteVertexArrays(1, &v);
    }
    for (auto& b : m_blocks)
        if (b) g.DeleteBuffers(1, &b->buffer);
    g.DeleteSamplers(1, &m_border);
    g.DeleteSamplers(1, &m_clamp);
    m_device.state().invalidate();
}

std::unique_ptr<HandGl> HandGl::create(gl::Device& device, const SampleScene& scene, const HandSizes& sizes,
                                       const HandEffects& effects, HandShaders shaders, std::string& error) {
    std::unique_ptr<HandGl> h(new HandGl(device, scene, sizes, shaders));
    if (!h->build(effects, error)) return nullptr;
    return h;
}

bool HandGl::build(const HandEffects& effects, std::string& error) {
    const gl::Functions& g = m_gl;
    const gl::Effect* fx[3] = {effects.paraboloid, effects.cube, effects.sphere};
    for (const gl::Effect* e : fx)
        if (!e) { error = "hand-written GL: an fxrt effect is missing"; return false; }

    auto compileProgram = [&](const std::string& key, const std::vector<std::pair<GLenum, std::string>>& stages) -> GLuint {
        GLuint p = g.CreateProgram();
        std::vector<GLuint> shaders;
        for (const auto& [type, source] : stages) {
            GLuint s = g.CreateShader(type);
            const char* text = source.c_str();
            g.ShaderSource(s, 1, &text, nullptr);
            g.CompileShader(s);
            GLint ok = 0;
            g.GetShaderiv(s, GL_COMPILE_STATUS, &ok);
            if (!ok) {
                char log[4096];
                g.GetShaderInfoLog(s, sizeof log, nullptr, log);
                error += key + ": " + log;
            }
            g.AttachShader(p, s);
            shaders.push_back(s);
        }
        g.LinkProgram(p);
        GLint ok = 0;
        g.GetProgramiv(p, GL_LINK_STATUS, &ok);
        if (!ok) {
            char log[4096];
            g.GetProgramInfoLog(p, sizeof log, nullptr, log);
            error += key + ": " + log;
        }
        for (GLuint s : shaders) g.DeleteShader(s);
        return p;
    };

    // Parameter defaults come from the effects, so both sides shade with the same values.
    auto defaultOf = [&](const std::string& name, std::vector<float>& out) {
        for (const gl::Effect* e : fx)
            for (const ParameterDesc& p : e->desc().parameters)
                if (p.name == name && p.defaultValue && !p.defaultValue->numbers.empty()) {
                    out.assign(p.defaultValue->numbers.begin(), p.defaultValue->numbers.end());
                    return true;
                }
        return false;
    };
    auto fillDefaults = [&](Block& b) {
        for (const auto& [name, m] : b.members) {
            std::vector<float> v;
            if (!defaultOf(name, v)) continue;
            if (m.matrix) {
                if (v.size() != 16) continue;
                glm::mat4 hlsl = glm::make_mat4(v.data());  // HLSL rows as written -> GLM columns
                b.set(name, hlsl);
            } else {
                if (v.size() == 1) v.assign(m.components, v[0]);
                b.set(name, v.data(), uint32_t(v.size()));
            }
        }
    };

    for (int e = 0; e < 3; ++e) {
        auto b = std::make_unique<Block>();
        if (m_shaders != HandShaders::Fxrt) {
            for (const OwnMember& m : kOwnMembers) b->members[m.name] = {m.offset, m.components, 16, m.matrix, false};
            b->shadow.assign(kOwnBlockSize, 0);
            b->binding = 0;
        } else {
            const auto& blocks = fx[e]->compiled().blocks;
            if (blocks.size() != 1) { error = "hand-written GL: expected one uniform block per effect"; return false; }
            for (const BlockMember& m : blocks[0].members)
                b->members[m.name] = {m.offset, m.type.isMatrix() ? 16u : m.type.columns, m.matrixStride ? m.matrixStride : 16,
                                      m.type.isMatrix(), m.rowMajor};
            b->shadow.assign(std::max<uint32_t>(blocks[0].size, 16), 0);
            b->binding = blocks[0].binding;
        }
        // Identity bases until the first frame sets them.
        for (const char* basis : {"ParaboloidBasis", "SphereMapBasis"}) b->set(basis, glm::mat4(1.0f));
        fillDefaults(*b);
        g.CreateBuffers(1, &b->buffer);
        g.NamedBufferData(b->buffer, GLsizeiptr(b->shadow.size()), b->shadow.data(), GL_DYNAMIC_DRAW);
        b->dirtyBegin = UINT32_MAX;
        b->dirtyEnd = 0;
        m_blocks[e] = std::move(b);
    }

    // Programs: per generation pass and per frame technique.
    const std::vector<std::pair<std::string, GLuint>> ownInputs = {{"POSITION0", 0}, {"NORMAL0", 1}, {"COLOR0", 3}};
    auto own = [&](const std::string& key, int effect, const std::string& defines, std::vector<std::pair<GLenum, std::string>> stages,
                   std::vector<Program::TextureUse> textures) {
        const std::string prefix = m_shaders == HandShaders::OwnConstantLight ? "#define CONSTANT_LIGHT\n" : "";
        for (auto& [type, body] : stages) body = "#version 450\n" + prefix + defines + kOwnCommon + (type == GL_VERTEX_SHADER ? kInputs : "") + body;
        auto p = std::make_unique<Program>();
        p->name = compileProgram(key, stages);
        p->clipDistance = defines.find("#define HW_CLIP") != std::string::npos;
        p->inputs = ownInputs;
        p->textures = std::move(textures);
        p->effect = effect;
        m_programs[key] = std::move(p);
    };
    auto fromFxrt = [&](int effect, const std::string& technique, uint32_t passIndex) {
        const CompiledEffect& c = fx[effect]->compiled();
        const std::string key = technique + "." + std::to_string(passIndex);
        if (m_programs.count(key)) return;
        for (size_t t = 0; t < c.techniques.size(); ++t) {
            if (c.techniques[t].name != technique || passIndex >= c.techniques[t].passes.size()) continue;
            const CompiledPass& pass = c.techniques[t].passes[passIndex];
            std::vector<std::pair<GLenum, std::string>> stages;
            for (uint32_t s : pass.shaders) {
                const CompiledShader& sh = c.shaders[s];
                GLenum type = sh.stage == ShaderStage::Vertex ? GL_VERTEX_SHADER
                              : sh.stage == ShaderStage::Geometry ? GL_GEOMETRY_SHADER : GL_FRAGMENT_SHADER;
                stages.push_back({type, sh.glsl});
            }
            auto p = std::make_unique<Program>();
            for (uint32_t si : pass.shaders)
                if (c.shaders[si].stage != ShaderStage::Pixel && c.shaders[si].glsl.find("gl_ClipDistance") != std::string::npos)
                    p->clipDistance = true;
            p->name = compileProgram(key, stages);
            for (const VertexInput& in : pass.vertexInputs) p->inputs.push_back({in.semantic, in.location});
            for (const SamplerBinding& sb : pass.samplers) {
                const SamplerDesc& sd = fx[effect]->desc().samplers[sb.sampler];
                p->textures.push_back({sb.textureUnit, fx[effect]->desc().textures[sb.texture].name,
                                       sd.addressU == AddressMode::Border});
            }
            p->effect = effect;
            m_programs[key] = std::move(p);
            return;
        }
        error += "hand-written GL: technique " + key + " not found in the fxrt effect\n";
    };

    if (m_shaders == HandShaders::Fxrt) {
        for (int m = 0; m < kMethods; ++m) {
            const int e = effectOf(HandMethod(m));
            const CompiledEffect& c = fx[e]->compiled();
            for (const auto& t : c.techniques)
                if (t.name == kTechniques[m])
                    for (uint32_t i = 0; i < t.passes.size(); ++i) fromFxrt(e, t.name, i);
            fromFxrt(e, reflectorTechnique(HandMethod(m)), 0);
        }
        fromFxrt(0, "RenderScene", 0);
    } else {
        const std::string guard = "#define CLIP_OFFSET ParaboloidGuardBand\n";
        for (int i = 0; i < 2; ++i) {
            const std::string dir = std::string("#define DIRECTION ") + (i == 0 ? "1.0\n" : "-1.0\n");
            own(std::string("GenerateParaboloidMaps.") + char('0' + i), 0, dir + "#define CLIP_OFFSET 0.0\n",
                {{GL_VERTEX_SHADER, std::string(kShadedOut) + kParaboloidVs}, {GL_FRAGMENT_SHADER, kShadeFs}}, {});
            own(std::string("GenerateParaboloidMapsSeamless.") + char('0' + i), 0, dir + guard,
                {{GL_VERTEX_SHADER, std::string(kShadedOut) + kParaboloidVs}, {GL_FRAGMENT_SHADER, kShadeFs}}, {});
            // The subdivided GS cuts the guard band by gl_ClipDistance, as the effect's does.
            const std::string hw = "#define HW_CLIP\n";
            own(std::string("GenerateParaboloidMapsSubdivided.") + char('0' + i), 0,
                dir + hw + "#define PARABOLOID_SIZE " + std::to_string(m_sizes.paraboloid) + ".0\n",
                {{GL_VERTEX_SHADER, kWorldVs}, {GL_GEOMETRY_SHADER, std::string(kGsWarp) + kSubdivideGs}, {GL_FRAGMENT_SHADER, kShadeFs}}, {});
            // Selective: the same two programs per map (plain guard band, subdivided).
            own(std::string("GenerateParaboloidMapsClipped.") + char('0' + i), 0, dir + hw,
                {{GL_VERTEX_SHADER, std::string(kShadedOut) + kParaboloidVs}, {GL_FRAGMENT_SHADER, kShadeFs}}, {});
            own(std::string("GenerateParaboloidMapsSelective.") + char('0' + 2 * i), 0, dir + hw,
                {{GL_VERTEX_SHADER, std::string(kShadedOut) + kParaboloidVs}, {GL_FRAGMENT_SHADER, kShadeFs}}, {});
            own(std::string("GenerateParaboloidMapsSelective.") + char('1' + 2 * i), 0,
                dir + hw + "#define PARABOLOID_SIZE " + std::to_string(m_sizes.paraboloid) + ".0\n",
                {{GL_VERTEX_SHADER, kWorldVs}, {GL_GEOMETRY_SHADER, std::string(kGsWarp) + kSubdivideGs}, {GL_FRAGMENT_SHADER, kShadeFs}}, {});
            // Chunked: the same plain program, a GS that splits only the edges that bow.
            own(std::string("GenerateParaboloidMapsChunked.") + char('0' + 2 * i), 0, dir + hw,
                {{GL_VERTEX_SHADER, std::string(kShadedOut) + kParaboloidVs}, {GL_FRAGMENT_SHADER, kShadeFs}}, {});
            own(std::string("GenerateParaboloidMapsChunked.") + char('1' + 2 * i), 0,
                dir + hw + "#define BOW_LIMITED\n#define PARABOLOID_SIZE " + std::to_string(m_sizes.paraboloid) + ".0\n",
                {{GL_VERTEX_SHADER, kWorldVs}, {GL_GEOMETRY_SHADER, std::string(kGsWarp) + kSubdivideGs}, {GL_FRAGMENT_SHADER, kShadeFs}}, {});
        }
        own("GenerateParaboloidAtlas.0", 0, "",
            {{GL_VERTEX_SHADER, kWorldVs}, {GL_GEOMETRY_SHADER, std::string(kGsWarp) + kAtlasGs}, {GL_FRAGMENT_SHADER, kAtlasFs}}, {});
        for (int f = 0; f < 6; ++f)
            own(std::string("GenerateCubeMap.") + char('0' + f), 1, "#define FACE " + std::to_string(f) + "\n",
                {{GL_VERTEX_SHADER, std::string(kShadedOut) + kCubeVs}, {GL_FRAGMENT_SHADER, kShadeFs}}, {});
        own("GenerateCubeMapLayered.0", 1, "",
            {{GL_VERTEX_SHADER, kCubeLayeredVs}, {GL_GEOMETRY_SHADER, kCubeLayeredGs}, {GL_FRAGMENT_SHADER, kShadeFs}}, {});
        own("GenerateSphereMap.0", 2, "#define CLIP_OFFSET 0.0\n",
            {{GL_VERTEX_SHADER, std::string(kShadedOut) + kSphereVs}, {GL_FRAGMENT_SHADER, kShadeFs}}, {});
        own("RenderScene.0", 0, "", {{GL_VERTEX_SHADER, std::string(kShadedOut) + kSceneVs}, {GL_FRAGMENT_SHADER, kShadeFs}}, {});
        const std::string atlasWidth = "#define ATLAS_WIDTH " + std::to_string(2 * m_sizes.paraboloid) + ".0\n";
        auto reflect = [&](const char* key, int effect, const std::string& defines, const char* fs, std::vector<Program::TextureUse> t) {
            own(key, effect, defines, {{GL_VERTEX_SHADER, kReflectVs}, {GL_FRAGMENT_SHADER, std::string(kReflectFsHead) + fs}}, t);
        };
        reflect("ParaboloidReflection.0", 0, "", kReflectArticleFs, {{0, "FrontMap", true}, {1, "BackMap", true}});
        reflect("ParaboloidReflectionSeamless.0", 0, "", kReflectSeamlessFs, {{0, "FrontMap", false}, {1, "BackMap", false}});
        reflect("ParaboloidReflectionAtlas.0", 0, atlasWidth, kReflectAtlasFs, {{0, "ParaboloidAtlas", false}});
        reflect("CubeReflection.0", 1, "", kReflectCubeFs, {{0, "EnvCube", false}});
        reflect("SphereReflection.0", 2, "", kReflectSphereFs, {{0, "SphereMap", false}});
    }
    if (!error.empty()) return false;

    // Targets, as the effects declare them.
    const uint32_t n = m_sizes.paraboloid, m = m_sizes.cube, s = m_sizes.sphere;
    auto tex = [&](const std::string& name, GLenum target, GLenum format, uint32_t w, uint32_t h) {
        GLuint t;
        g.CreateTextures(target, 1, &t);
        g.TextureStorage2D(t, 1, format, GLsizei(w), GLsizei(h));
        m_textures[name] = t;
    };
    tex("FrontMap", GL_TEXTURE_2D, GL_RGBA8, n, n);
    tex("BackMap", GL_TEXTURE_2D, GL_RGBA8, n, n);
    tex("ParaboloidDepth", GL_TEXTURE_2D, GL_DEPTH24_STENCIL8, n, n);
    tex("ParaboloidAtlas", GL_TEXTURE_2D, GL_RGBA8, 2 * n, n);
    tex("ParaboloidAtlasDepth", GL_TEXTURE_2D, GL_DEPTH24_STENCIL8, 2 * n, n);
    tex("EnvCube", GL_TEXTURE_CUBE_MAP, GL_RGBA8, m, m);
    tex("CubeDepth", GL_TEXTURE_2D, GL_DEPTH24_STENCIL8, m, m);
    tex("CubeDepthLayered", GL_TEXTURE_CUBE_MAP, GL_DEPTH24_STENCIL8, m, m);
    tex("SphereMap", GL_TEXTURE_2D, GL_RGBA8, s, s);
    tex("SphereDepth", GL_TEXTURE_2D, GL_DEPTH24_STENCIL8, s, s);
    tex("Frame", GL_TEXTURE_2D, GL_RGBA8, m_sizes.width, m_sizes.height);
    tex("FrameDepth", GL_TEXTURE_2D, GL_DEPTH24_STENCIL8, m_sizes.width, m_sizes.height);

    g.CreateSamplers(1, &m_border);
    g.CreateSamplers(1, &m_clamp);
    for (GLuint smp : {m_border, m_clamp}) {
        g.SamplerParameteri(smp, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
        g.SamplerParameteri(smp, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
        const GLint wrap = smp == m_border ? GL_CLAMP_TO_BORDER : GL_CLAMP_TO_EDGE;
        g.SamplerParameteri(smp, GL_TEXTURE_WRAP_S, wrap);
        g.SamplerParameteri(smp, GL_TEXTURE_WRAP_T, wrap);
        g.SamplerParameteri(smp, GL_TEXTURE_WRAP_R, wrap);
    }
    const float black[4] = {0, 0, 0, 0};
    g.SamplerParameterfv(m_border, GL_TEXTURE_BORDER_COLOR, black);

    for (const MeshData& mesh : m_scene.meshes) {
        upload(mesh);
        m_longestEdge.push_back(longestEdge(mesh));
    }
    // ParaboloidChunked's chunks, as ShowcaseRenderer splits them (its default chunk size).
    for (const MeshData& mesh : m_scene.meshes) {
        m_chunks.push_back(splitMeshIntoChunks(mesh, 128));
        m_chunkMeshes.emplace_back();
        if (m_chunks.back().size() > 1)
            for (MeshChunk& c : m_chunks.back()) {
                m_chunkMeshes.back().push_back(upload(c.mesh));
                c.mesh = MeshData();
            }
    }
    m_device.state().invalidate();
    return true;
}

uint32_t HandGl::upload(const MeshData& mesh) {
    const gl::Functions& g = m_gl;
    auto gm = std::make_unique<GpuMesh>();
    for (const VertexStream& st : mesh.streams) {
        GLuint buf;
        g.CreateBuffers(1, &buf);
        g.NamedBufferStorage(buf, GLsizeiptr(st.data.size() * sizeof(float)), st.data.data(), 0);
        gm->buffers.push_back(buf);
        gm->streams.push_back({st.semantic, buf});
        gm->components.push_back(st.components);
    }
    g.CreateBuffers(1, &gm->indices);
    g.NamedBufferStorage(gm->indices, GLsizeiptr(mesh.indices.size() * sizeof(uint32_t)), mesh.indices.data(), 0);
    gm->buffers.push_back(gm->indices);
    gm->count = GLsizei(mesh.indices.size());
    m_meshes.push_back(std::move(gm));
    return uint32_t(m_meshes.size() - 1);
}

GLuint HandGl::framebuffer(const std::string& color, int layer) {
    const std::string key = color + "[" + std::to_string(layer) + "]";
    auto it = m_framebuffers.find(key);
    if (it != m_framebuffers.end()) return it->second;
    const gl::Functions& g = m_gl;
    static const std::map<std::string, std::string> depthOf = {
        {"FrontMap", "ParaboloidDepth"}, {"BackMap", "ParaboloidDepth"}, {"ParaboloidAtlas", "ParaboloidAtlasDepth"},
        {"EnvCube", "CubeDepth"}, {"SphereMap", "SphereDepth"}, {"Frame", "FrameDepth"}};
    GLuint f;
    g.CreateFramebuffers(1, &f);
    if (layer >= 0) g.NamedFramebufferTextureLayer(f, GL_COLOR_ATTACHMENT0, m_textures[color], 0, layer);
    else g.NamedFramebufferTexture(f, GL_COLOR_ATTACHMENT0, m_textures[color], 0);
    const std::string depth = color == "EnvCube" && layer < 0 ? "CubeDepthLayered" : depthOf.at(color);
    g.NamedFramebufferTexture(f, GL_DEPTH_STENCIL_ATTACHMENT, m_textures[depth], 0);
    m_framebuffers[key] = f;
    return f;
}

std::vector<HandGl::PassSpec> HandGl::passes(HandMethod method) const {
    auto program = [&](const std::string& key) { return m_programs.at(key).get(); };
    const uint32_t n = m_sizes.paraboloid, m = m_sizes.cube;
    std::vector<PassSpec> out;
    // D3D CullMode CCW culls GL_BACK and CW culls GL_FRONT with fxrt's front face (GL_CW); the
    // meshes are wound as D3D content (clockwise outside), so each pass culls what its effect does.
    switch (method) {
        case HandMethod::ParaboloidTwoPass:
        case HandMethod::ParaboloidGuard:
        case HandMethod::ParaboloidSubdivided:
        case HandMethod::ParaboloidClipped: {
            const char* t = kTechniques[int(method)];
            out.push_back({program(std::string(t) + ".0"), "FrontMap", -1, "", n, n, GL_FRONT, 1, -1});
            out.push_back({program(std::string(t) + ".1"), "BackMap", -1, "", n, n, GL_BACK, -1, -1});
            break;
        }
        case HandMethod::ParaboloidSelective:
        case HandMethod::ParaboloidChunked:
            for (int i = 0; i < 4; ++i) {
                PassSpec p{program(std::string(kTechniques[int(method)]) + "." + std::to_string(i)), i < 2 ? "FrontMap" : "BackMap", -1, "",
                           n, n, i < 2 ? GLenum(GL_FRONT) : GLenum(GL_BACK), i < 2 ? 1 : -1, -1};
                p.clear = i % 2 == 0;
                p.subdivided = i % 2;
                p.chunked = method == HandMethod::ParaboloidChunked;
                out.push_back(p);
            }
            break;
        case HandMethod::ParaboloidAtlas:
            out.push_back({program("GenerateParaboloidAtlas.0"), "ParaboloidAtlas", -1, "", 2 * n, n, GL_FRONT, 0, -1});
            break;
        case HandMethod::CubeSixPass:
            for (int f = 0; f < 6; ++f)
                out.push_back({program("GenerateCubeMap." + std::to_string(f)), "EnvCube", f, "", m, m, GL_FRONT, 0, f});
            break;
        case HandMethod::CubeLayered:
            out.push_back({program("GenerateCubeMapLayered.0"), "EnvCube", -1, "", m, m, GL_FRONT, 0, -1});
            break;
        case HandMethod::Sphere:
            out.push_back({program("GenerateSphereMap.0"), "SphereMap", -1, "", m_sizes.sphere, m_sizes.sphere, GL_FRONT, 0, -1});
            break;
    }
    return out;
}

bool HandGl::supports(HandMethod method) const {
    return m_programs.count(std::string(kTechniques[int(method)]) + ".0") != 0;
}

const HandGl::Program& HandGl::reflectorProgram(HandMethod method) const {
    return *m_programs.at(std::string(reflectorTechnique(method)) + ".0");
}

void HandGl::drawMesh(const Program& program, uint32_t mesh) {
    const gl::Functions& g = m_gl;
    GpuMesh& gm = *m_meshes[mesh];
    std::string key;
    for (const auto& [semantic, location] : program.inputs) key += semantic + "@" + std::to_string(location) + ";";
    GLuint& vao = gm.vaos[key];
    if (!vao) {
        g.CreateVertexArrays(1, &vao);
        GLuint binding = 0;
        for (const auto& [semantic, location] : program.inputs)
            for (size_t s = 0; s < gm.streams.size(); ++s) {
                if (gm.streams[s].first != semantic) continue;
                g.VertexArrayVertexBuffer(vao, binding, gm.streams[s].second, 0, GLsizei(gm.components[s] * sizeof(float)));
                g.VertexArrayAttribFormat(vao, location, GLint(gm.components[s]), GL_FLOAT, GL_FALSE, 0);
                g.VertexArrayAttribBinding(vao, location, binding);
                g.EnableVertexArrayAttrib(vao, location);
                ++binding;
            }
        g.VertexArrayElementBuffer(vao, gm.indices);
    }
    m_blocks[program.effect]->commit(g);
    g.BindVertexArray(vao);
    g.DrawElements(GL_TRIANGLES, gm.count, GL_UNSIGNED_INT, nullptr);
}

void HandGl::bindTextures(const Program& program) {
    for (const auto& t : program.textures) {
        m_gl.BindTextureUnit(t.unit, m_textures.at(t.texture));
        m_gl.BindSampler(t.unit, t.border ? m_border : m_clamp);
    }
}

void HandGl::runPass(const PassSpec& pass, const glm::mat4& basis, const glm::mat4* viewProjection, int hemisphere, int face) {
    const gl::Functions& g = m_gl;
    const GLuint fbo = pass.target == "Frame" ? framebuffer("Frame", -1) : framebuffer(pass.target, pass.layer);
    g.BindFramebuffer(GL_DRAW_FRAMEBUFFER, fbo);
    g.Viewport(0, 0, GLsizei(pass.width), GLsizei(pass.height));
    g.Disable(GL_SCISSOR_TEST);
    g.Disable(GL_BLEND);
    g.ColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    g.DepthMask(GL_TRUE);
    const float clear[4] = {0, 0, 0, 0}, frameClear[4] = {0.05f, 0.05f, 0.08f, 1.0f}, depth = 1.0f;
    if (pass.clear) {
        g.ClearNamedFramebufferfv(fbo, GL_COLOR, 0, pass.target == "Frame" ? frameClear : clear);
        g.ClearNamedFramebufferfv(fbo, GL_DEPTH, 0, &depth);
    }
    g.Enable(GL_DEPTH_TEST);
    g.DepthFunc(GL_LEQUAL);
    g.Enable(GL_CULL_FACE);
    g.FrontFace(GL_CW);
    g.CullFace(pass.cull);
    pass.program->clipDistance ? g.Enable(GL_CLIP_DISTANCE0) : g.Disable(GL_CLIP_DISTANCE0);
    g.UseProgram(pass.program->name);
    Block& b = *m_blocks[pass.program->effect];
    g.BindBufferBase(GL_UNIFORM_BUFFER, b.binding, b.buffer);
    b.set("ParaboloidBasis", basis);
    b.set("SphereMapBasis", basis);
    if (pass.chunked) b.set("SubdivisionBowTexels", m_bowTexels);
    std::vector<size_t> order(m_scene.environment.size());
    for (size_t i = 0; i < order.size(); ++i) order[i] = i;
    if (m_frontToBack) order = frontToBackOrder(m_scene.environment, m_centre);
    for (size_t index : order) {
        const SceneObject& o = m_scene.environment[index];
        if (hemisphere != 0 && sphereBehindHemisphere(basis, o.boundsCentre, o.boundsRadius, float(hemisphere))) continue;
        if (face >= 0 && sphereOutsideCubeFace(basis, uint32_t(face), o.boundsCentre, o.boundsRadius)) continue;
        if (pass.subdivided >= 0) {
            const glm::mat4& w = o.world;
            const float scale = std::max({glm::length(glm::vec3(w[0])), glm::length(glm::vec3(w[1])), glm::length(glm::vec3(w[2]))});
            const float guard = b.get("ParaboloidGuardBand", 0.02f), dir = float(pass.hemisphere);
            const bool sub = sphereNeedsSubdivision(basis, o.boundsCentre, o.boundsRadius, m_longestEdge[o.mesh] * scale, dir,
                                                    m_sizes.paraboloid, guard, m_bowTexels);
            if (pass.chunked && sub) {  // chunk by chunk, each into the pass its own bounds pick
                b.set("World", o.world);
                b.set("MaterialColor", o.color);
                b.set("Emissive", o.emissive);
                const std::vector<MeshChunk>& chunks = m_chunks[o.mesh];
                for (size_t c = 0; c < chunks.size(); ++c) {
                    const glm::vec3 centre(w * glm::vec4(chunks[c].centre, 1.0f));
                    const float radius = chunks[c].radius * scale, edge = chunks[c].longestEdge * scale;
                    if (hemisphere != 0 && sphereBehindHemisphere(basis, centre, radius, float(hemisphere))) continue;
                    const float bow = std::min(chunkBowTexels(basis * w, chunks[c].points, edge, dir, m_sizes.paraboloid, guard),
                                               paraboloidBowTexels(basis, centre, radius, edge, dir, m_sizes.paraboloid, guard));
                    if ((bow > m_bowTexels) != (pass.subdivided == 1)) continue;
                    drawMesh(*pass.program, m_chunkMeshes[o.mesh].empty() ? o.mesh : m_chunkMeshes[o.mesh][c]);
                }
                continue;
            }
            if (sub != (pass.subdivided == 1)) continue;
        }
        b.set("World", o.world);
        if (viewProjection) b.set("WorldViewProjection", *viewProjection * o.world);
        b.set("MaterialColor", o.color);
        b.set("Emissive", o.emissive);
        drawMesh(*pass.program, o.mesh);
    }
}

void HandGl::generate(HandMethod method, const glm::mat4& basis, bool hostCull) {
    for (const PassSpec& p : passes(method)) runPass(p, basis, nullptr, hostCull ? p.hemisphere : 0, hostCull ? p.face : -1);
    m_device.state().invalidate();
}

void HandGl::drawFrame(HandMethod method, const glm::mat4& basis, const glm::mat4& viewProjection, const glm::mat4& reflectorWorld,
                       glm::vec3 eye) {
    const gl::Functions& g = m_gl;
    PassSpec scene{m_programs.at("RenderScene.0").get(), "Frame", -1, "", m_sizes.width, m_sizes.height, GL_BACK, 0, -1};
    m_blocks[0]->set("CameraPosition", glm::vec4(eye, 1.0f));
    runPass(scene, basis, &viewProjection, 0, -1);
    const Program& p = reflectorProgram(method);
    g.Disable(GL_CLIP_DISTANCE0);
    g.UseProgram(p.name);
    Block& b = *m_blocks[p.effect];
    g.BindBufferBase(GL_UNIFORM_BUFFER, b.binding, b.buffer);
    bindTextures(p);
    b.set("ParaboloidBasis", basis);
    b.set("SphereMapBasis", basis);
    b.set("CameraPosition", glm::vec4(eye, 1.0f));
    b.set("World", reflectorWorld);
    b.set("WorldViewProjection", viewProjection * reflectorWorld);
    b.set("MaterialColor", glm::vec4(1.0f));
    drawMesh(p, m_scene.reflector.mesh);
    m_device.state().invalidate();
}

std::vector<uint8_t> HandGl::readMap(const std::string& texture, uint32_t layer) const {
    const GLuint t = m_textures.at(texture);
    GLint w = 0, h = 0;
    m_gl.GetTextureLevelParameteriv(t, 0, GL_TEXTURE_WIDTH, &w);
    m_gl.GetTextureLevelParameteriv(t, 0, GL_TEXTURE_HEIGHT, &h);
    std::vector<uint8_t> out(size_t(w) * size_t(h) * 4);
    m_gl.PixelStorei(GL_PACK_ALIGNMENT, 1);
    m_gl.GetTextureSubImage(t, 0, 0, 0, GLint(layer), w, h, 1, GL_RGBA, GL_UNSIGNED_BYTE, GLsizei(out.size()), out.data());
    return out;
}

std::vector<uint8_t> HandGl::readFrame() const { return readMap("Frame"); }

}  // namespace fxrt::showcase::bench
