// fxrt gl: the OpenGL 4.5 function table, loaded through a context's getProcAddress.
//
// No loader library (glad, packaged as python3-glad, reports a missing entry point only as a
// null pointer at its first call; the README says why): gl_function_list.inc names every
// entry point fxrt uses, checked against Khronos' gl.xml by tools.GlFunctionListIsCoreGl45,
// and load() fetches them all, reporting the missing ones by name. GL headers
// are used only for types and enums (glcorearb.h). Every call made through the table is
// counted (calls()), which is how the benchmark compares fxrt's GL traffic with
// hand-written GL that goes through the same table. Only src/fxrt/gl calls GL.
#pragma once

#include <GL/glcorearb.h>

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

namespace fxrt::gl {

using ProcAddress = void (*)();
using ProcLoader = std::function<ProcAddress(const char*)>;

class Functions {
public:
    // Fetches every entry point; returns the names of those missing (empty = complete).
    std::vector<std::string> load(const ProcLoader& loader);

#define FXRT_GL_FUNCTION(name, NAME)                                    \
    template <class... A>                                               \
    auto name(A... args) const {                                        \
        ++m_calls;                                                      \
        return m_##name(args...);                                       \
    }
#include "fxrt/gl/gl_function_list.inc"
#undef FXRT_GL_FUNCTION

    // GL calls made through this table since it was loaded.
    uint64_t calls() const { return m_calls; }

private:
    mutable uint64_t m_calls = 0;
#define FXRT_GL_FUNCTION(name, NAME) PFNGL##NAME##PROC m_##name = nullptr;
#include "fxrt/gl/gl_function_list.inc"
#undef FXRT_GL_FUNCTION
};

}  // namespace fxrt::gl
