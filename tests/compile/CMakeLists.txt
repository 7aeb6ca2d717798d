fxrt_add_test(fxrt_compile_tests
  SOURCES compile_test.cpp
  DEPS fxrt::compile
  LABELS unit)
