# The pipeline every host runs: stages, where a build stops, the one options value.
if(NOT TARGET fxrt_pipeline)
  return()
endif()
fxrt_add_test(fxrt_pipeline_tests
  SOURCES build_effect_test.cpp
  DEPS fxrt::pipeline
  LABELS unit)
if(TARGET fxrt_context AND TARGET fxrt_scene)
  fxrt_add_test(fxrt_pipeline_gl_tests
    SOURCES build_effect_gl_test.cpp
    DEPS fxrt::pipeline fxrt::context fxrt::scene
    LABELS gl)
endif()
