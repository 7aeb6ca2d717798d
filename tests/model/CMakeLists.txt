fxrt_add_test(fxrt_model_tests
  SOURCES host_semantics_test.cpp semantics_test.cpp shader_profile_test.cpp
  DEPS fxrt::model
  LABELS unit)
