# The scripts tools/test.sh runs around ctest.
# /usr/bin first: a python3 of pyenv or a venv earlier on PATH lacks Debian's modules (glad).
find_program(FXRT_PYTHON3 NAMES python3 PATHS /usr/bin NO_DEFAULT_PATH)
find_program(FXRT_PYTHON3 NAMES python3 REQUIRED)
add_test(NAME tools.CheckSkips
         COMMAND "${FXRT_PYTHON3}" "${CMAKE_CURRENT_SOURCE_DIR}/check_skips_test.py"
                 "${PROJECT_SOURCE_DIR}/tools/check_skips.py")
set_tests_properties(tools.CheckSkips PROPERTIES LABELS unit)
# The hand-written GL table against Khronos' registry (gl.xml of Debian's python3-glad): every
# entry point is OpenGL 4.5 core, or an extension its line names.
add_test(NAME tools.GlFunctionListIsCoreGl45
         COMMAND "${FXRT_PYTHON3}" "${CMAKE_CURRENT_SOURCE_DIR}/gl_function_list_test.py"
                 "${PROJECT_SOURCE_DIR}/src/fxrt/gl/gl_function_list.inc")
set_tests_properties(tools.GlFunctionListIsCoreGl45 PROPERTIES LABELS unit)
