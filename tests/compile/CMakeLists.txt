fxrt_add_test(fxrt_compile_tests
  SOURCES compile_test.cpp
  DEPS fxrt::compile
  LABELS unit)
# Through the .fx front end (fixtures with exact diagnostics, shipped effects, corpus).
if(TARGET fxrt_parse)
  fxrt_add_test(fxrt_compile_fx_tests
    SOURCES compile_fx_test.cpp
    DEPS fxrt::compile fxrt::parse
    LABELS unit)
endif()
