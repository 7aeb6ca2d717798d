// fxrt compile (internal): what compiling one shader produces, cached as a unit.
//
// A ShaderArtifact is the SPIR-V + GLSL of one stage of one pass configuration plus the
// reflection the compiler assembles passes from (interface by semantic, blocks, samplers,
// which parameters the code reads) and the diagnostics it raised, so a cache hit reproduces
// the same warnings as a compile.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "fxrt/compile/compiled_effect.h"
#include "fxrt/core/diagnostic.h"

namespace fxrt::detail {

using InterfaceVariable = ShaderVarying;

struct ShaderArtifact {
    CompiledShader shader;
    std::vector<InterfaceVariable> inputs;   // after location assignment
    std::vector<InterfaceVariable> outputs;
    std::vector<ParameterBlockLayout> blocks;  // blocks the GLSL declares (parameter indices unresolved)
    std::vector<SamplerBinding> samplers;      // samplers the code samples
    std::vector<std::string> samplerNames;     // parallel to samplers: HLSL sampler name
    std::vector<std::string> textureNames;     // parallel to samplers: HLSL texture name or ""
    std::vector<std::string> usedMembers;      // block members the code reads
    std::vector<std::string> missingInputs;    // input semantics the producer does not write
    std::vector<Diagnostic> diagnostics;       // warnings raised while compiling
};

}  // namespace fxrt::detail
