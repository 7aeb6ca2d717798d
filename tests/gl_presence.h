// When fxrt's own headless context cannot be made, is GL truly absent from this machine?
//
// A GL test may skip only when no GL exists at all: libOSMesa cannot be loaded, or it
// cannot create any context (the legacy OSMesaCreateContext, no version or profile asked
// for). When OSMesa can make a context but fxrt's GL 4.5 core context or gl::Device::create
// failed, that is fxrt's failure and the test must fail. Used by every test that makes its
// own OSMesa context (tests/gl, tests/reload, tests/browser).
#pragma once

#include <GL/osmesa.h>
#include <dlfcn.h>

#include <string>

namespace fxrt::test {

// Empty when libOSMesa loads and creates a context; otherwise why GL is absent.
inline std::string glAbsentReason() {
    void* lib = nullptr;
    for (const char* name : {"libOSMesa.so.8", "libOSMesa.so.6", "libOSMesa.so"})
        if ((lib = dlopen(name, RTLD_NOW | RTLD_LOCAL))) break;
    if (!lib) {
        const char* why = dlerror();
        return std::string("libOSMesa cannot be loaded (") + (why ? why : "no reason given") + ")";
    }
    auto create = reinterpret_cast<decltype(&OSMesaCreateContext)>(dlsym(lib, "OSMesaCreateContext"));
    auto destroy = reinterpret_cast<decltype(&OSMesaDestroyContext)>(dlsym(lib, "OSMesaDestroyContext"));
    if (!create || !destroy) return "libOSMesa exports no OSMesaCreateContext/OSMesaDestroyContext";
    OSMesaContext any = create(OSMESA_RGBA, nullptr);
    if (!any) return "libOSMesa loads but OSMesaCreateContext(OSMESA_RGBA) creates no context of any version";
    destroy(any);
    return {};  // GL is here: any failure to get fxrt's context is fxrt's
}

// The message for a test that could not get fxrt's context; sets `skip` when GL is absent.
inline std::string noContextMessage(const std::string& fxrtDiagnostics, bool& skip) {
    const std::string absent = glAbsentReason();
    skip = !absent.empty();
    if (skip) return "GL is absent on this machine: " + absent + " (fxrt said: " + fxrtDiagnostics + ")";
    return "fxrt's headless OSMesa context failed although libOSMesa creates contexts here: " + fxrtDiagnostics;
}

}  // namespace fxrt::test
