# Contexts: headless (OSMesa, EGL) and the GLFW window (its own file; linking GLFW needs no
# display, only creating a window does).
fxrt_add_module(context
  SOURCES graphics_context.cpp context_util.cpp osmesa_context.cpp egl_context.cpp glfw_window_context.cpp
  DEPS fxrt::core fxrt::gl
  PRIVATE_DEPS PkgConfig::EGL glfw ${CMAKE_DL_LIBS})
# OSMesa is dlopen()ed (osmesa_context.cpp says why); only its header is used here.
target_include_directories(fxrt_context PRIVATE ${OSMESA_INCLUDE_DIRS})
