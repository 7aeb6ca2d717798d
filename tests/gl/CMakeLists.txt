# GL runtime tests: headless OSMesa (each skips with the reason when no context can be made).
if(NOT TARGET fxrt_gl OR NOT TARGET fxrt_context OR NOT TARGET fxrt_compile)
  message(STATUS "gl tests not built: need the gl, context and compile modules")
  return()
endif()
fxrt_add_test(fxrt_gl_tests
  SOURCES context_test.cpp state_mapping_test.cpp state_cache_test.cpp render_test.cpp parameter_test.cpp texture_test.cpp
  DEPS fxrt::gl fxrt::context fxrt::compile fxrt::scene PkgConfig::STB
  LABELS gl)

# The shipped .fx effects through parse -> compile -> gl (needs the .fx front end).
if(TARGET fxrt_parse)
  fxrt_add_test(fxrt_gl_fx_tests
    SOURCES fx_effects_test.cpp
    DEPS fxrt::gl fxrt::context fxrt::compile fxrt::parse
    LABELS gl)
endif()
