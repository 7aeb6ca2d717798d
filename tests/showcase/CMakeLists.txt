# Headless GL guards of the showcase's figures (orientation, seam, angular error) and the
# pure probe statistics. The GL tests need the showcase library (tools/showcase).
if(TARGET fxrt_showcase)
  fxrt_add_test(fxrt_showcase_gl_tests
    SOURCES orientation_test.cpp seam_test.cpp angular_error_test.cpp gpu_query_test.cpp
    DEPS fxrt_showcase
    LABELS gl)
  fxrt_add_test(fxrt_showcase_unit_tests
    SOURCES probe_stats_test.cpp
    DEPS fxrt_showcase
    LABELS unit)
endif()
