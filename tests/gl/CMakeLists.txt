# GL runtime tests: headless OSMesa (each fails when fxrt's context cannot be made, and skips
# with the reason only when GL is absent altogether: tests/gl_presence.h).
if(NOT TARGET fxrt_gl OR NOT TARGET fxrt_context OR NOT TARGET fxrt_compile)
  message(STATUS "gl tests not built: need the gl, context and compile modules")
  return()
endif()
fxrt_add_test(fxrt_gl_tests
  SOURCES context_test.cpp state_mapping_test.cpp state_cache_test.cpp render_test.cpp parameter_test.cpp texture_test.cpp matrix_upload_test.cpp
  DEPS fxrt::gl fxrt::context fxrt::compile fxrt::scene PkgConfig::STB
  LABELS gl
  EXCLUDE GlContext.WindowPresentFlipsOnce)
# The state tables are pure functions of the gl module: no context, label unit.
fxrt_add_test(fxrt_gl_unit_tests
  SOURCES state_mapping_unit_test.cpp public_headers_test.cpp
  DEPS fxrt::gl
  LABELS unit)
# The window test needs an X server: CTest gives it its own Xvfb, as the browser tests get,
# so it runs (and can fail) on a machine without a display, CI included.
find_program(XVFB_RUN xvfb-run)
if(NOT XVFB_RUN)
  set(XVFB_RUN xvfb-run)  # not installed: the test fails saying so (tools/deps.sh installs xvfb)
endif()
add_test(NAME GlContext.WindowPresentFlipsOnce
         COMMAND ${XVFB_RUN} -a -s "-screen 0 640x480x24" $<TARGET_FILE:fxrt_gl_tests>
                 --gtest_filter=GlContext.WindowPresentFlipsOnce)
set_tests_properties(GlContext.WindowPresentFlipsOnce PROPERTIES
  LABELS gl SKIP_REGULAR_EXPRESSION "\\[  SKIPPED \\]")

# The shipped .fx effects through parse -> compile -> gl (needs the .fx front end).
if(TARGET fxrt_parse)
  fxrt_add_test(fxrt_gl_fx_tests
    SOURCES fx_effects_test.cpp
    DEPS fxrt::gl fxrt::context fxrt::compile fxrt::parse
    LABELS gl)
endif()
