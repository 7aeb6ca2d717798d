fxrt_add_test(fxrt_reload_tests
  SOURCES file_watcher_test.cpp reloader_test.cpp reload_soak_test.cpp
  DEPS fxrt::reload
  LABELS unit)
# The standard build needs the pipeline module.
if(TARGET fxrt_pipeline)
  fxrt_add_test(fxrt_effect_builder_tests
    SOURCES effect_builder_test.cpp reload_soak_real_test.cpp
    DEPS fxrt::reload
    LABELS unit)
endif()
# The same soak with real GL: each new generation becomes a gl::Effect on an OSMesa context.
if(TARGET fxrt_parse AND TARGET fxrt_compile AND TARGET fxrt_gl AND TARGET fxrt_context)
  fxrt_add_test(fxrt_reload_gl_tests
    SOURCES reload_soak_gl_test.cpp
    DEPS fxrt::reload fxrt::gl fxrt::context
    LABELS gl)
endif()
