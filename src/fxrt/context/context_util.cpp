#include "fxrt/context/context_util.h"

#include <GL/glcorearb.h>

namespace fxrt::detail {

std::string rendererString(const GraphicsContext& context) {
    auto getString = reinterpret_cast<PFNGLGETSTRINGPROC>(context.getProcAddress("glGetString"));
    if (!getString) return "unknown";
    auto str = [&](GLenum e) {
        const GLubyte* s = getString(e);
        return s ? std::string(reinterpret_cast<const char*>(s)) : std::string("?");
    };
    return str(GL_RENDERER) + " | " + str(GL_VERSION);
}

int currentGlVersion(const GraphicsContext& context) {
    auto getIntegerv = reinterpret_cast<PFNGLGETINTEGERVPROC>(context.getProcAddress("glGetIntegerv"));
    if (!getIntegerv) return 0;
    GLint major = 0, minor = 0;
    getIntegerv(GL_MAJOR_VERSION, &major);
    getIntegerv(GL_MINOR_VERSION, &minor);
    return major * 10 + minor;
}

}  // namespace fxrt::detail
