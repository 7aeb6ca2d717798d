# The JSON front end (src/fxrt/parse/json_*.cpp) and its schema. Built once the parse
# module exists (its CMakeLists.txt is the "parse" engineer's).
if(TARGET fxrt_parse)
  fxrt_add_test(fxrt_json_tests
    SOURCES json_effect_test.cpp json_schema_test.cpp effect_compare.cpp schema_checker.cpp
    DEPS fxrt::parse nlohmann_json::nlohmann_json fmt::fmt
    LABELS unit)
  # Round trips through the .fx parser and the compiler, once those modules exist.
  if(TARGET fxrt_compile)
    fxrt_add_test(fxrt_json_fx_tests
      SOURCES json_fx_roundtrip_test.cpp fuzz_regression_test.cpp effect_compare.cpp
      DEPS fxrt::parse fxrt::compile fmt::fmt
      LABELS unit)
  endif()
endif()
