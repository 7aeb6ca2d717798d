// fxrt parse: FX Composer / DirectX SAS scripts, from Script annotations into the model.
//
// Both front ends keep annotations as written; this reads the `string Script` annotations of
// passes and techniques and the STANDARDSGLOBAL parameter into typed model values
// (PassTargets and PassDraw, TechniqueDesc::script, EffectDesc::sas). Every target, pass and
// parameter a script names is resolved here; a name that is not there, a malformed command or
// an unbalanced loop is an error at the annotation.
//
//   pass:       RenderColorTarget0..7=, RenderDepthStencilTarget=, ClearSetColor/Depth/Stencil=,
//               Clear=Color|Depth|Stencil, Draw=Geometry|Buffer
//   technique:  the same target and clear commands, Pass=, LoopByCount=, LoopGetIndex=,
//               LoopEnd=, ScriptExternal=color (the scene a post-process effect reads)
//   STANDARDSGLOBAL annotations: ScriptClass, ScriptOrder, Script = "Technique=Name;"
#pragma once

#include <functional>
#include <optional>
#include <string_view>
#include <vector>

#include "fxrt/core/diagnostic.h"
#include "fxrt/model/effect_desc.h"

namespace fxrt {

struct ScriptOptions {
    // Values a script may name besides parameters' defaults (the .fx front end's
    // `static const float4 ClearColor = ...;`); may be empty.
    std::function<std::optional<std::vector<double>>(std::string_view name)> constant;
    // Pass targets from pass Scripts (the .fx front end); the JSON form states them itself
    // under "targets", so it reads only what the passes draw.
    bool passTargets = true;
};

void resolveSasScripts(EffectDesc& effect, const ScriptOptions& options, Diagnostics& diagnostics);

// "RenderColorTarget0=Scene; Pass=Blur;" for a technique's steps (reflect, the JSON writer).
std::string describeScriptStep(const EffectDesc& effect, const TechniqueDesc& technique, const ScriptStep& step);

}  // namespace fxrt
