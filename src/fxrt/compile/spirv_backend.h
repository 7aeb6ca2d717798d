// fxrt compile (internal): SPIR-V -> GLSL 4.50 with SPIRV-Cross, and reflection.
//
// The backend makes glslang's SPIR-V fit the effect: varying locations by semantic (taken
// from the producing stage so both sides agree), POSITION -> gl_Position, COLORn -> output n,
// one texture unit per effect sampler (D3D10 texture + SamplerState pairs combined), fixed
// uniform-block bindings, and the D3D9 alpha test as a discard. The same location and binding
// edits are written into the returned SPIR-V. Only this file's .cpp includes SPIRV-Cross.
#pragma once

#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "fxrt/compile/shader_artifact.h"
#include "fxrt/model/effect_desc.h"
#include "fxrt/model/enums.h"

namespace fxrt::detail {

// Effect-wide binding plan, fixed before any stage compiles.
struct BindingPlan {
    std::map<std::string, uint32_t> blockBindings;  // "$Global" -> 0, cbuffers 1..
    std::map<std::string, uint32_t> samplerUnits;   // D3D9 sampler name -> unit
    std::map<std::pair<std::string, std::string>, uint32_t> pairUnits;  // (texture, sampler) -> unit
    uint32_t nextFreeUnit = 0;  // for pairs the scan did not see
    uint32_t nextFreeBinding = 1;
};

struct AlphaTest {
    CompareFunc func = CompareFunc::Always;
    float ref = 0.0f;
};

struct BackendRequest {
    ShaderStage stage = ShaderStage::Vertex;
    const std::vector<uint32_t>* spirv = nullptr;
    bool feedsRasterizer = false;  // POSITION output becomes gl_Position
    const std::vector<InterfaceVariable>* producerOutputs = nullptr;  // nullptr for the VS
    const BindingPlan* plan = nullptr;
    std::optional<AlphaTest> alphaTest;
    // A stand-in for fixed-function texture stages: inputs the previous stage does not write
    // read D3D9's defaults (COLOR white, anything else 0) instead of being an error.
    bool defaultUnwrittenInputs = false;
};

// Fills everything but shader.entryPoint/profile. Errors go to `diagnostics` at `where`.
bool runSpirvBackend(const BackendRequest& request, ShaderArtifact& out, Diagnostics& diagnostics,
                     const SourceLocation& where);

std::string spirvCrossVersionString();

}  // namespace fxrt::detail
