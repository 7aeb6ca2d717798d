// fxrt compile (internal): HLSL -> SPIR-V, behind an interface.
//
// glslang's HLSL front end is deprecated upstream, so nothing outside this file and
// glslang_frontend.cpp sees a glslang type; another HLSL compiler (DXC) can implement
// HlslFrontend later. The front end compiles one entry point of the whole unit; its messages
// come back as Diagnostics positioned through the unit's `#line` directives.
#pragma once

#include <atomic>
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
    std::string_view source;  // the unit as compiled (the entry point's reachable code)
    std::string_view wholeUnit;  // what the SourceLines were made from (sent to a worker process)
    ShaderStage stage = ShaderStage::Vertex;
    std::string entryPoint;
    bool dx9Compatible = false;  // *_1_x/_2_x/_3_0 profiles: tex2D, sampler2D, DX9 semantics
    std::string preamble;  // e.g. the #define that enables one generated wrapper entry point
    // Set by another thread to abandon this compile (CompileOptions::cancel); an isolated
    // front end stops its child at once, an in-process one cannot stop glslang midway.
    const std::atomic<bool>* cancel = nullptr;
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
    // One-time process set-up, done before any fork: glslang::InitializeProcess and the
    // stage's built-in symbol table (~100 ms of parsing glslang keeps for the process; a
    // child that built it would throw it away with itself).
    virtual void prepare(ShaderStage) {}
};

// glslang in this process.
HlslFrontend& glslangFrontend();
// What the compiler uses: glslang in fxrt-hlsl-worker processes (isolated_frontend.h), or in
// this process when FXRT_GLSLANG_IN_PROCESS=1 (under a debugger, to profile glslang) or when
// no worker executable is found.
HlslFrontend& defaultHlslFrontend();
// Where defaultHlslFrontend() runs glslang, for `fxrt --version`.
std::string hlslCompilerProcessDescription();
std::string glslangVersionString();

}  // namespace fxrt::detail
