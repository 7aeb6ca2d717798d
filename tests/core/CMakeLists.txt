fxrt_add_test(fxrt_core_tests
  SOURCES diagnostic_test.cpp enums_test.cpp
  DEPS fxrt::model
  LABELS unit)
