#include "fxrt/context/context_util.h"

#include <GL/glcorearb.h>
#include <dlfcn.h>
#include <link.h>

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

void pinLoadedLibraries() {
    // RTLD_NOLOAD | RTLD_NODELETE loads nothing: it only marks an already loaded library.
    dl_iterate_phdr(
        [](dl_phdr_info* info, size_t, void*) {
            if (info->dlpi_name && *info->dlpi_name) dlopen(info->dlpi_name, RTLD_LAZY | RTLD_NOLOAD | RTLD_NODELETE);
            return 0;
        },
        nullptr);
}

}  // namespace fxrt::detail
