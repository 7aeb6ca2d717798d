fxrt_add_test(fxrt_model_tests
  SOURCES host_semantics_test.cpp semantics_test.cpp
  DEPS fxrt::model
  LABELS unit)
