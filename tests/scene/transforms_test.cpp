#include <gtest/gtest.h>

#include <glm/gtc/matrix_transform.hpp>

#include "fxrt/scene/environment_mapping.h"
#include "fxrt/scene/orbit_camera.h"
#include "fxrt/scene/transforms.h"

namespace fxrt {
namespace {

TEST(Transforms, PerspectiveUsesTheD3DDepthRange) {
    glm::mat4 p = perspectiveD3D(1.0f, 1.5f, 0.5f, 40.0f);
    glm::vec4 n = p * glm::vec4(0, 0, -0.5f, 1), f = p * glm::vec4(0, 0, -40.0f, 1);
    EXPECT_NEAR(n.z / n.w, 0.0f, 1e-6f);
    EXPECT_NEAR(f.z / f.w, 1.0f, 1e-5f);
}

TEST(Transforms, ParaboloidBasisUndoesTheReflectorsRigidTransformAndKeepsDistances) {
    glm::vec3 t(1, -2, 3);
    glm::mat4 world = composeTransform(t, glm::vec3(0.3f, 1.0f, 0.2f), 0.7f, 2.5f);
    glm::mat4 basis = paraboloidBasis(world);
    // The reflector's centre is the origin of paraboloid space, and the reflector's local
    // +z direction is the front map's axis.
    glm::vec4 c = basis * glm::vec4(t, 1);
    EXPECT_LT(glm::length(glm::vec3(c)), 1e-5f);
    glm::vec3 localZ = glm::normalize(glm::vec3(world * glm::vec4(0, 0, 1, 0)));
    glm::vec3 axis = glm::vec3(basis * glm::vec4(localZ, 0));
    EXPECT_LT(glm::length(axis - glm::vec3(0, 0, 1)), 1e-5f);
    // Distances stay world distances (scale removed), so depth = distance / far holds.
    glm::vec3 p = t + glm::vec3(3, 4, 0);
    EXPECT_NEAR(glm::length(glm::vec3(basis * glm::vec4(p, 1))), 5.0f, 1e-4f);
}

TEST(Transforms, CubeFaceViewProjectionLandsOnTheSamplersTexel) {
    // Rendering face f with cubeFaceView/cubeFaceProjection must put direction d at the
    // texel texCUBE reads for d, with the runtime's upper-left origin (NDC y=+1 = row 0).
    glm::vec3 centre(0.5f, -1.0f, 2.0f);
    glm::mat4 proj = cubeFaceProjection(0.1f, 100.0f);
    for (float x : {-0.7f, 0.1f, 0.9f})
        for (float y : {-0.6f, 0.3f})
            for (float z : {-0.8f, 0.2f, 1.0f}) {
                glm::vec3 d = glm::normalize(glm::vec3(x, y, z));
                CubeCoords c = cubeCoords(d);
                glm::vec4 clip = proj * cubeFaceView(c.face, centre) * glm::vec4(centre + d * 7.0f, 1);
                glm::vec3 ndc = glm::vec3(clip) / clip.w;
                EXPECT_NEAR((ndc.x + 1) / 2, c.uv.x, 1e-5f) << "face " << c.face;
                EXPECT_NEAR((1 - ndc.y) / 2, c.uv.y, 1e-5f) << "face " << c.face;
                EXPECT_GT(ndc.z, 0.0f);
                EXPECT_LT(ndc.z, 1.0f);
            }
}

TEST(Transforms, OrbitCameraLooksAtItsTarget) {
    OrbitCamera cam(glm::vec3(1, 2, 3), 5.0f, 0.4f, 0.3f);
    EXPECT_NEAR(glm::length(cam.position() - cam.target()), 5.0f, 1e-5f);
    glm::vec4 t = cam.view() * glm::vec4(cam.target(), 1);
    EXPECT_NEAR(t.x, 0.0f, 1e-5f);
    EXPECT_NEAR(t.y, 0.0f, 1e-5f);
    EXPECT_NEAR(t.z, -5.0f, 1e-5f);
    cam.orbit(0.0f, 10.0f);
    EXPECT_LT(cam.pitch(), 1.5708f) << "pitch must stop short of the pole";
    cam.zoom(0.5f);
    EXPECT_NEAR(cam.distance(), 2.5f, 1e-6f);
}

}  // namespace
}  // namespace fxrt
