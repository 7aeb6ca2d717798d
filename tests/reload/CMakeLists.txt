fxrt_add_test(fxrt_reload_tests
  SOURCES file_watcher_test.cpp reloader_test.cpp reload_soak_test.cpp
  DEPS fxrt::reload
  LABELS unit)
