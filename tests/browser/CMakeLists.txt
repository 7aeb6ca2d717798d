# Sample files and scripts (no GL), and the browser driven under Xvfb (label gl; each test
# fails when xvfb-run is missing or no X server starts, and skips only when fxrt-browser
# was not built).
if(TARGET fxrt_sample_host)
  fxrt_add_test(fxrt_sample_tests
    SOURCES sample_definition_test.cpp
    DEPS fxrt_sample_host
    LABELS unit)
  if(TARGET fxrt_context)
    fxrt_add_test(fxrt_live_effect_tests
      SOURCES live_effect_test.cpp live_effect_warmup_test.cpp
      DEPS fxrt_sample_host fxrt::context
      LABELS gl)
  endif()
endif()
if(TARGET fxrt_browser)
  fxrt_add_test(fxrt_browser_tests
    SOURCES browser_reload_test.cpp
    DEPS fxrt::image nlohmann_json::nlohmann_json
    LABELS gl)
  target_compile_definitions(fxrt_browser_tests PRIVATE FXRT_BROWSER_EXE="$<TARGET_FILE:fxrt_browser>")
  add_dependencies(fxrt_browser_tests fxrt_browser)
endif()
