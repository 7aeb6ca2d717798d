fxrt_add_test(fxrt_reload_tests
  SOURCES file_watcher_test.cpp reloader_test.cpp reload_soak_test.cpp
  DEPS fxrt::reload
  LABELS unit)
# The standard build needs the parse and compile modules.
if(TARGET fxrt_parse AND TARGET fxrt_compile)
  fxrt_add_test(fxrt_effect_builder_tests
    SOURCES effect_builder_test.cpp reload_soak_real_test.cpp
    DEPS fxrt::reload
    LABELS unit)
endif()
