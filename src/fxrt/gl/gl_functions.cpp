#include "fxrt/gl/gl_functions.h"

namespace fxrt::gl {

std::vector<std::string> Functions::load(const ProcLoader& loader) {
    std::vector<std::string> missing;
#define FXRT_GL_FUNCTION(name, NAME)                                              \
    m_##name = reinterpret_cast<PFNGL##NAME##PROC>(loader("gl" #name));           \
    if (!m_##name) missing.push_back("gl" #name);
#include "fxrt/gl/gl_function_list.inc"
#undef FXRT_GL_FUNCTION
    m_calls = 0;
    return missing;
}

}  // namespace fxrt::gl
