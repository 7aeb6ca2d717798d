#include "fxrt/scene/environment_mapping.h"

#include <algorithm>
#include <cmath>

namespace fxrt {

glm::vec3 encodeDirection(glm::vec3 direction) {
    return glm::normalize(direction) * 0.5f + glm::vec3(0.5f);
}

glm::vec3 decodeDirection(glm::vec3 color) {
    glm::vec3 d = color * 2.0f - glm::vec3(1.0f);
    float len = glm::length(d);
    // Black (cleared texels, holes) decodes to (-1,-1,-1)/sqrt(3): a real direction. Only
    // an exact zero vector is "nothing", which the callers treat as a hole.
    return len > 0.0f ? d / len : glm::vec3(0.0f);
}

double angleBetween(glm::dvec3 a, glm::dvec3 b) {
    // atan2 of |a x b| and a.b keeps precision at tiny angles, where acos(dot) does not.
    return std::atan2(glm::length(glm::cross(a, b)), glm::dot(a, b));
}

ParaboloidCoords paraboloidCoords(glm::vec3 R) {
    // The seed article's formulas, term for term.
    ParaboloidCoords c;
    c.front.x = (R.x / (2 * (1 + R.z))) + 0.5f;
    c.front.y = 1 - ((R.y / (2 * (1 + R.z))) + 0.5f);
    c.back.x = (R.x / (2 * (1 - R.z))) + 0.5f;
    c.back.y = 1 - ((R.y / (2 * (1 - R.z))) + 0.5f);
    return c;
}

glm::vec3 paraboloidDirection(glm::vec2 uv, bool front) {
    float x = (uv.x - 0.5f) * 2.0f;
    float y = (0.5f - uv.y) * 2.0f;
    float r2 = x * x + y * y;
    float z = (1.0f - r2) / (1.0f + r2);
    return glm::vec3(2.0f * x / (1.0f + r2), 2.0f * y / (1.0f + r2), front ? z : -z);
}

float paraboloidRadius(glm::vec2 uv) {
    return glm::length((uv - glm::vec2(0.5f)) * 2.0f);
}

CubeFaceBasis cubeFaceBasis(uint32_t face) {
    switch (face) {
        case 0: return {{1, 0, 0}, {0, 0, -1}, {0, 1, 0}};
        case 1: return {{-1, 0, 0}, {0, 0, 1}, {0, 1, 0}};
        case 2: return {{0, 1, 0}, {1, 0, 0}, {0, 0, -1}};
        case 3: return {{0, -1, 0}, {1, 0, 0}, {0, 0, 1}};
        case 4: return {{0, 0, 1}, {1, 0, 0}, {0, 1, 0}};
        default: return {{0, 0, -1}, {-1, 0, 0}, {0, 1, 0}};
    }
}

CubeCoords cubeCoords(glm::vec3 d) {
    glm::vec3 a = glm::abs(d);
    uint32_t face;
    if (a.x >= a.y && a.x >= a.z) face = d.x >= 0 ? 0 : 1;
    else if (a.y >= a.z) face = d.y >= 0 ? 2 : 3;
    else face = d.z >= 0 ? 4 : 5;
    CubeFaceBasis b = cubeFaceBasis(face);
    float ma = glm::dot(d, b.forward);
    CubeCoords c;
    c.face = face;
    c.uv.x = (glm::dot(d, b.right) / ma + 1.0f) * 0.5f;
    c.uv.y = (1.0f - glm::dot(d, b.up) / ma) * 0.5f;
    return c;
}

glm::vec3 cubeDirection(uint32_t face, glm::vec2 uv) {
    CubeFaceBasis b = cubeFaceBasis(face);
    float s = uv.x * 2.0f - 1.0f;
    float t = 1.0f - uv.y * 2.0f;
    return glm::normalize(b.forward + s * b.right + t * b.up);
}

glm::vec2 sphereMapCoords(glm::vec3 r) {
    float m = 2.0f * std::sqrt(r.x * r.x + r.y * r.y + (r.z + 1.0f) * (r.z + 1.0f));
    return {r.x / m + 0.5f, 0.5f - r.y / m};
}

glm::vec3 sphereMapDirection(glm::vec2 uv) {
    float x = (uv.x - 0.5f) * 2.0f;
    float y = (0.5f - uv.y) * 2.0f;
    float nz = std::sqrt(std::max(0.0f, 1.0f - x * x - y * y));
    // Reflection of the view ray (0,0,-1) off the ball's normal (x, y, nz).
    return {2.0f * nz * x, 2.0f * nz * y, 2.0f * nz * nz - 1.0f};
}

namespace {
double texelCentre(uint32_t i, uint32_t n) { return -1.0 + (2.0 * i + 1.0) / n; }
}  // namespace

double paraboloidTexelSolidAngle(uint32_t x, uint32_t y, uint32_t n) {
    // dOmega = 4 / (1 + r^2)^2 dx dy on the disc (x, y in [-1, 1]).
    double px = texelCentre(x, n), py = texelCentre(y, n);
    double r2 = px * px + py * py;
    double texelArea = (2.0 / n) * (2.0 / n);
    return 4.0 / ((1.0 + r2) * (1.0 + r2)) * texelArea;
}

double cubeTexelSolidAngle(uint32_t x, uint32_t y, uint32_t n) {
    // dOmega = dA / (1 + s^2 + t^2)^(3/2) on a face (s, t in [-1, 1]).
    double s = texelCentre(x, n), t = texelCentre(y, n);
    double texelArea = (2.0 / n) * (2.0 / n);
    return texelArea / std::pow(1.0 + s * s + t * t, 1.5);
}

double paraboloidDensityRatio(uint32_t n) {
    double lo = 1e300, hi = 0.0;
    for (uint32_t y = 0; y < n; ++y)
        for (uint32_t x = 0; x < n; ++x) {
            double px = texelCentre(x, n), py = texelCentre(y, n);
            if (px * px + py * py > 1.0) continue;
            double w = paraboloidTexelSolidAngle(x, y, n);
            lo = std::min(lo, w);
            hi = std::max(hi, w);
        }
    return hi / lo;
}

double cubeDensityRatio(uint32_t n) {
    double lo = 1e300, hi = 0.0;
    for (uint32_t y = 0; y < n; ++y)
        for (uint32_t x = 0; x < n; ++x) {
            double w = cubeTexelSolidAngle(x, y, n);
            lo = std::min(lo, w);
            hi = std::max(hi, w);
        }
    return hi / lo;
}

// theta = 2 atan(r): dtheta/dr = 2 at the centre, 1 at the rim; a texel is 2/N in r.
double paraboloidCentreTexelAngle(uint32_t n) { return 4.0 / n; }
double paraboloidRimTexelAngle(uint32_t n) { return 2.0 / n; }
// theta = atan(s): dtheta/ds = 1 at the face centre; a texel is 2/M in s.
double cubeCentreTexelAngle(uint32_t m) { return 2.0 / m; }

}  // namespace fxrt
