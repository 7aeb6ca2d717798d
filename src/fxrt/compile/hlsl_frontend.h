// fxrt compile (internal): HLSL -> SPIR-V, behind an interface.
//
// glslang's HLSL front end is deprecated upstream, so nothing outside this file and
// glslang_frontend.cpp sees a glslang type; another HLSL compiler (DXC) can implement
// HlslFrontend later. The front end compiles one entry point of the whole unit; its messages
// come back as Diagnostics positioned through the unit's `#line` directives.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "fxrt/compile/source_lines.h"
#include "fxrt/core/diagnostic.h"
#include "fxrt/model/enums.h"

namespace fxrt::detail {

struct FrontendRequest {
    std::string_view source;  // the whole unit
    ShaderStage stage = ShaderStage::Vertex;
    std::string entryPoint;
    bool dx9Compatible = false;
    std::string preamble;  // e.g. the #define that enables one generated wrapper entry point  // *_1_x/_2_x/_3_0 profiles: tex2D, sampler2D, DX9 semantics
};

struct FrontendResult {
    bool ok = false;
    std::vector<uint32_t> spirv;
    Diagnostics diagnostics;  // warnings (and errors when !ok), at user positions
};

class HlslFrontend {
public:
    virtual ~HlslFrontend() = default;
    // Thread-safe: may be called from several threads at once.
    virtual FrontendResult compile(const FrontendRequest& request, const SourceLines& lines,
                                   const SourceLocation& fallback) = 0;
};

HlslFrontend& glslangFrontend();
std::string glslangVersionString();

}  // namespace fxrt::detail
