// fxrt CLI: the golden-image test manifest `fxrt test` runs.
//
// JSON, paths relative to the manifest (reference: README "Golden-image test manifests",
// schema: docs/schema/test-manifest.schema.json):
//   {"tolerance": {...default for every case...},
//    "defaults": {any case key but name, effect and golden: the start of every case},
//    "cases": [{"name": "n", "effect": "e.fx", "technique": "T", "scene": "sphere",
//               "camera": {"eye": [0,0,3], "target": [0,0,0], "up": [0,1,0], "fovY": 45},
//               "size": [64, 64], "params": {"Tint": [1, 0, 0, 1]},
//               "textures": {"Diffuse": "t.png"}, "golden": "n.png",
//               "tolerance": {"maxChannelDiff": 2, "maxPixelsOver": 0.001, "minPsnr": 40},
//               "defines": ["NAME", "NAME=VALUE"], "includeDirs": ["inc"], "time": 1.5,
//               "mesh": "m.obj", "allowMissingTextures": false}]}
// A case's params, textures and defines are merged by name over the defaults' (the case
// wins), includeDirs appended, camera and tolerance merged key by key, the rest replaced.
// Every mistake (bad JSON, unknown key, wrong type, duplicate case name) is an error at the
// manifest's file:line:col; unknown keys are never ignored.
#pragma once

#include <string>
#include <vector>

#include "fxrt/core/diagnostic.h"
#include "fxrt/image/image_compare.h"
#include "render_session.h"

namespace fxrt::cli {

struct TestCase {
    std::string name;
    RenderRequest request;  // effectPath resolved against the manifest's folder
    std::string goldenPath;
    CompareTolerance tolerance;
    SourceLocation location;
};

struct TestManifest {
    std::vector<TestCase> cases;
    Diagnostics diagnostics;
};

// `paths`: the sandbox for what the manifest names (PathSandbox: `root`, `allowPathsOutside`):
// effects and textures must lie inside the root, goldens inside the manifest's own folder
// (a golden is written by --update-goldens), and no golden may be an effect, a texture or
// the manifest itself.
struct ManifestPaths {
    std::string root;  // "" = the default root (core/path_sandbox.h) for the manifest
    bool allowPathsOutside = false;
};
// "NAME" or "NAME=VALUE" with NAME a C identifier.
bool isDefine(const std::string& define);
// Appends `define`, replacing an earlier define of the same name.
void mergeDefine(std::vector<std::string>& defines, const std::string& define);

TestManifest parseTestManifest(const std::string& text, const std::string& path, const ManifestPaths& paths = {});
TestManifest loadTestManifest(const std::string& path, const ManifestPaths& paths = {});

}  // namespace fxrt::cli
