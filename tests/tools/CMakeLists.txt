# The scripts tools/test.sh runs around ctest.
find_program(FXRT_TOOLS_PYTHON3 NAMES python3 REQUIRED)
add_test(NAME tools.CheckSkips
         COMMAND "${FXRT_TOOLS_PYTHON3}" "${CMAKE_CURRENT_SOURCE_DIR}/check_skips_test.py"
                 "${PROJECT_SOURCE_DIR}/tools/check_skips.py")
set_tests_properties(tools.CheckSkips PROPERTIES LABELS unit)
