// fxrt samples: a sample is data — a JSON file (samples/*.json) naming its effect(s),
// technique(s), scene, camera and parameter values. This reads one into a typed
// SampleDefinition; mistakes (unknown keys, wrong types, missing effect) are Diagnostics
// at the JSON file, never a silent default. Paths in the file are relative to it.
//
// Two kinds of scene:
//   "mesh"         one effect, its chosen technique drawn on one mesh (sphere, cube, plane,
//                  or a .gltf/.glb/.obj file as `fxrt render --mesh` reads it)
//   "environment"  the showcase: a reflector in the sample scene, with one effect per
//                  environment mapping (paraboloid, cube, sphere) the user switches between.
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "fxrt/core/diagnostic.h"

namespace fxrt::samples {

enum class SceneKind : uint8_t { Mesh, Environment };
enum class MeshKind : uint8_t { Sphere, Cube, Plane, File };
enum class EnvironmentMapping : uint8_t { Paraboloid, Cube, Sphere };
inline constexpr uint32_t kMappingCount = 3;

std::string_view toString(EnvironmentMapping mapping);

// The techniques a mapping's effect is drawn with (`generate` may be empty: no maps).
struct EnvironmentTechniques {
    std::string generate;   // draws the environment into the map(s), once per pass
    std::string reflector;  // draws the reflector, sampling the map(s)
};

struct SampleEffect {
    std::string file;                 // absolute (resolved against the JSON file)
    std::string technique;            // mesh scenes: the technique drawn
    EnvironmentTechniques techniques; // environment scenes
    std::vector<std::string> defines;
    // Render-target names shown beside the frame (the paraboloid's FrontMap, BackMap).
    std::vector<std::string> showTargets;
};

struct CameraSetup {
    glm::vec3 target{0.0f};
    float distance = 6.0f;
    float yaw = 0.0f;    // radians
    float pitch = 0.0f;  // radians
};

// A parameter value the sample sets (numbers in HLSL order, as Effect::set takes them).
struct ParameterValue {
    std::string name;
    std::vector<float> numbers;
};

struct SampleDefinition {
    std::string path;  // the JSON file
    std::string name;
    std::string description;
    SceneKind scene = SceneKind::Mesh;
    MeshKind mesh = MeshKind::Sphere;
    std::string meshFile;  // MeshKind::File: a glTF 2.0 or OBJ file (absolute), framed to radius 1
    // Mesh scenes use effects[0]; environment scenes one per mapping (absent = unavailable).
    std::vector<SampleEffect> effects;
    std::array<std::optional<SampleEffect>, kMappingCount> mappings;
    // Environment scenes: the effect + technique that draws the environment in the frame
    // (shared by all mappings; when it is the current mapping's file, one effect serves both).
    std::optional<SampleEffect> environment;
    EnvironmentMapping mapping = EnvironmentMapping::Paraboloid;
    uint32_t objectCount = 200;
    uint32_t tessellation = 32;  // slices of the environment objects (stacks = half)
    bool rotateReflector = true;
    CameraSetup camera;
    std::vector<ParameterValue> parameters;

    // The effect drawn now: effects[0], or the current mapping's.
    const SampleEffect* currentEffect() const;
    // The techniques a frame draws from the effect `file` (the current effect and/or the
    // environment's), given the technique picked in the UI ("" = the sample's). Empty when
    // the sample does not say (a mesh sample drawing the effect's first technique): then
    // every technique is needed.
    std::vector<std::string> techniquesDrawnFrom(const std::string& file, const std::string& pickedTechnique = {}) const;
};

struct SampleResult {
    std::optional<SampleDefinition> sample;
    Diagnostics diagnostics;
};

SampleResult loadSampleFile(const std::string& path);
SampleResult parseSample(const std::string& text, const std::string& path);

// *.json files in `dir` that load as samples, sorted by file name.
std::vector<std::string> listSampleFiles(const std::string& dir);

}  // namespace fxrt::samples
