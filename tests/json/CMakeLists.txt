# The JSON front end (src/fxrt/parse/json_*.cpp) and its schema. Built once the parse
# module exists (its CMakeLists.txt is the "parse" engineer's).
if(TARGET fxrt_parse)
  fxrt_add_test(fxrt_json_tests
    SOURCES json_effect_test.cpp json_schema_test.cpp effect_compare.cpp ../cli/run_process.cpp
    DEPS fxrt::parse nlohmann_json::nlohmann_json fmt::fmt
    LABELS unit)
  # The schema is checked by a real validator: Debian's python3-jsonschema (Draft 2020-12),
  # /usr/bin first (a venv's python3 lacks Debian's modules).
  find_program(FXRT_PYTHON3 NAMES python3 PATHS /usr/bin NO_DEFAULT_PATH)
  find_program(FXRT_PYTHON3 NAMES python3)
  target_include_directories(fxrt_json_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/../cli)
  target_compile_definitions(fxrt_json_tests PRIVATE FXRT_PYTHON3="${FXRT_PYTHON3}")
  # Round trips through the .fx parser and the compiler, once those modules exist.
  if(TARGET fxrt_compile)
    fxrt_add_test(fxrt_json_fx_tests
      SOURCES json_fx_roundtrip_test.cpp fuzz_regression_test.cpp effect_compare.cpp
      DEPS fxrt::parse fxrt::compile fmt::fmt
      LABELS unit)
  endif()
endif()
