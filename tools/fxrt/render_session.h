// fxrt CLI: renders one effect on a built-in scene headless and reads the image back.
//
// Shared by `fxrt render` (one image) and `fxrt test` (a manifest of golden cases): one
// headless context and GL device serve every render of a run. Every problem (effect
// errors, unknown technique/parameter/scene, wrong value count, GL errors) comes back as
// Diagnostics positioned where the request came from (the command line or the manifest's
// file:line:col), never as a silent default.
#pragma once

#include <array>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "fxrt/context/graphics_context.h"
#include "fxrt/core/diagnostic.h"
#include "fxrt/image/image.h"
#include "fxrt/parse/load_options.h"

namespace fxrt::cli {

// A value for a parameter as the user wrote it, with where it was written.
struct ParameterSetting {
    std::string name;
    std::vector<double> values;
    SourceLocation location;
};

struct TextureSetting {
    std::string name;
    std::string path;
    SourceLocation location;
};

struct CameraSpec {
    std::optional<std::array<float, 3>> eye;  // unset: a per-scene default framing the mesh
    std::array<float, 3> target{0, 0, 0};
    std::array<float, 3> up{0, 1, 0};
    float fovYDegrees = 45.0f;
};

struct RenderRequest {
    bool allowMissingTextures = false;  // a texture file that cannot be used is then no error
    bool previewValues = true;  // parameters nothing sets get model previewValue() instead of zeros
    std::string effectPath;
    LoadOptions loadOptions;
    std::string technique;  // "" = the first runnable technique
    std::string scene = "sphere";
    uint32_t width = 256, height = 256;
    std::vector<ParameterSetting> parameters;
    std::vector<TextureSetting> textures;
    CameraSpec camera;
    float time = 0.0f;         // seconds: TIME and ELAPSEDTIME semantics of the (first) frame
    std::string meshPath;      // "" = the built-in `scene`; else a .obj/.gltf/.glb file drawn instead
    std::string inputImage;    // "" = none; else the scene colour a post-process effect receives
    uint32_t timedFrames = 0;  // extra frames after the first, for a steady frame time
    uint32_t frameCount = 1;   // > 1: an image sequence, TIME advancing by 1/fps a frame
    float fps = 30.0f;
    SourceLocation origin;     // where the request came from (manifest case), for diagnostics
};

struct RenderOutput {
    std::optional<Image> image;  // present when the frame was drawn without errors
    std::vector<Image> sequence;  // frames 2..frameCount of an image sequence
    // Textures drawn with the error texture because their file could not be used: an error
    // each in `diagnostics` (unless RenderRequest::allowMissingTextures), and the image is
    // still there so a person sees what is wrong.
    std::vector<std::string> missingTextures;
    // Matrices the technique reads that nothing sets (a warning each in `diagnostics`; drawn
    // with the identity unless RenderRequest::previewValues is off).
    std::vector<std::string> unsetMatrices;
    // Every file the render read (the effect, its includes, texture files), so the caller
    // never writes its output onto one of them (core/output_policy.h).
    std::vector<std::string> inputs;
    Diagnostics diagnostics;
    std::string technique;        // the technique drawn
    // Whether a pass drew the scene's mesh: false when every pass drew a full-screen quad
    // (Draw=Buffer, screen-space vertex shaders) or nothing.
    bool drewMesh = false;
    double firstFrameMs = 0.0;    // includes llvmpipe's shader JIT on first use
    double medianFrameMs = 0.0;   // of timedFrames later frames (0 when none)
};

// The scene names render accepts (for help text and "did you mean").
const std::vector<std::string>& sceneNames();

// Parses "1,0,0,1", "[1, 0, 0, 1]", "0.5", "true"/"false" into numbers; nullopt on bad text.
std::optional<std::vector<double>> parseValueList(const std::string& text);

class RenderSession {
public:
    static std::unique_ptr<RenderSession> create(ContextKind kind, Diagnostics& diagnostics);
    ~RenderSession();

    RenderOutput render(const RenderRequest& request);
    std::string renderer() const;

private:
    RenderSession() = default;
    struct Impl;
    std::unique_ptr<Impl> m_impl;
};

}  // namespace fxrt::cli
