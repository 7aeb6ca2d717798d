// Shared set-up of the showcase GL tests: one renderer per configuration (creating a
// context and compiling three effects is the expensive part), environments built from
// fxrt::scene, and diagnostics printed when something fails to load.
#pragma once

#include <gtest/gtest.h>

#include <cstdlib>
#include <memory>
#include <string>

#include "fxrt/scene/primitives.h"
#include "fxrt/scene/sample_scene.h"
#include "fxrt/scene/transforms.h"
#include "showcase_renderer.h"

namespace fxrt::showcase::testing {

inline std::unique_ptr<ShowcaseRenderer> makeRenderer(bool floatMaps, uint32_t n = 512, uint32_t m = 256,
                                                      uint32_t width = 256, uint32_t height = 256) {
    RendererOptions o;
    o.effectsDir = std::string(FXRT_SOURCE_DIR) + "/effects";
    o.width = width;
    o.height = height;
    o.paraboloidSize = n;
    o.cubeSize = m;
    o.floatMaps = floatMaps;
    // FXRT_TEST_CONTEXT=egl: a GPU through EGL instead of OSMesa's llvmpipe.
    if (const char* c = std::getenv("FXRT_TEST_CONTEXT"); c && std::string(c) == "egl") o.context = ContextKind::EGL;
    Diagnostics d;
    auto r = ShowcaseRenderer::create(o, d);
    EXPECT_TRUE(r) << "showcase renderer could not start:\n" << formatGcc(d);
    return r;
}

// A single environment object: an inward sphere centred on the reflector, unlit.
inline void useEnvironmentSphere(ShowcaseRenderer& r, MeshData mesh, float radius = 50.0f) {
    SceneObject o;
    o.mesh = 0;
    o.world = composeTransform(glm::vec3(0.0f), glm::vec3(0, 1, 0), 0.0f, 1.0f);
    o.emissive = 1.0f;
    o.boundsRadius = radius;
    std::vector<MeshData> meshes;
    // Mesh 0 is the environment; the reflector keeps its own sphere as mesh 1.
    meshes.push_back(std::move(mesh));
    meshes.push_back(makeUvSphere({1.0f, 64, 32}));
    SampleScene s = r.scene();
    s.meshes = meshes;
    s.environment = {o};
    s.reflector.mesh = 1;
    r.setScene(s);
}

// A reflector orientation that is no symmetry of the axes, so a swapped or mirrored axis
// anywhere in generation or lookup shows.
inline glm::mat4 tiltedReflector() {
    return composeTransform(glm::vec3(0.0f), glm::vec3(0.3f, 1.0f, 0.2f), 0.9f, 1.0f);
}

}  // namespace fxrt::showcase::testing
