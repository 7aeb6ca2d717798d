# cmake -P script behind install.ConsumerFindsPackageAndRunsAnEffect (see CMakeLists.txt).
# Each step stops the test with the step's output when it fails.
set(prefix "${WORK_DIR}/prefix")
set(consumer_build "${WORK_DIR}/consumer-build")
file(REMOVE_RECURSE "${prefix}" "${consumer_build}")

function(step name)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "install test: step '${name}' failed (${rc})\n${out}\n${err}")
  endif()
  message(STATUS "install test: ${name}: ok")
  set(step_output "${out}" PARENT_SCOPE)
endfunction()

set(config_args "")
if(CONFIG)
  set(config_args --config "${CONFIG}")
endif()
step("cmake --install" "${CMAKE_COMMAND}" --install "${FXRT_BINARY_DIR}" --prefix "${prefix}" ${config_args})
foreach(expected include/fxrt/parse/load_effect.h include/fxrt/compile/compiler.h bin/fxrt libexec/fxrt/fxrt-hlsl-worker
                 lib/cmake/fxrt/fxrtConfig.cmake
                 lib/cmake/fxrt/FxrtEffectTests.cmake)
  if(NOT EXISTS "${prefix}/${expected}")
    message(FATAL_ERROR "install test: ${expected} missing from the installed tree")
  endif()
endforeach()
# CMAKE_FIND_USE_PACKAGE_REGISTRY/-SYSTEM stay default; the prefix comes first, and the
# consumer checks it linked the installed package (fxrt_DIR) rather than the build tree.
step("configure consumer" "${CMAKE_COMMAND}" -S "${CONSUMER_SOURCE_DIR}" -B "${consumer_build}" -G "${GENERATOR}"
  "-DCMAKE_PREFIX_PATH=${prefix}" "-DCMAKE_CXX_COMPILER=${CXX_COMPILER}" "-DCMAKE_BUILD_TYPE=${CONFIG}"
  "-DCMAKE_CXX_FLAGS=${CONSUMER_FLAGS}" "-DCMAKE_EXE_LINKER_FLAGS=${CONSUMER_FLAGS}")
file(READ "${consumer_build}/CMakeCache.txt" cache)
string(REGEX MATCH "fxrt_DIR:PATH=([^\n]*)" _ "${cache}")
if(NOT CMAKE_MATCH_1 STREQUAL "${prefix}/lib/cmake/fxrt")
  message(FATAL_ERROR "install test: consumer found fxrt at '${CMAKE_MATCH_1}', not in the installed prefix")
endif()
step("build consumer" "${CMAKE_COMMAND}" --build "${consumer_build}" ${config_args})
step("run consumer" "${consumer_build}/fxrt_consumer")
message(STATUS "${step_output}")
step("run installed CLI" "${prefix}/bin/fxrt" --version)
# The installed CLI runs glslang in the installed worker, not the build tree's.
string(FIND "${step_output}" "worker processes (${prefix}/libexec/fxrt/fxrt-hlsl-worker)" worker_at)
if(worker_at EQUAL -1)
  message(FATAL_ERROR "install test: the installed fxrt does not use the installed fxrt-hlsl-worker:\n${step_output}")
endif()

# fxrt_add_effect_tests(): one CTest test per manifest case, run by the installed fxrt, with
# labels, -j and CTest's own JUnit output.
step("list consumer effect tests" "${CMAKE_COMMAND}" -E chdir "${consumer_build}" ctest -N -L "^effects$")
foreach(expected "consumer.red" "consumer.green")
  if(NOT step_output MATCHES "Test +#[0-9]+: ${expected}\n")
    message(FATAL_ERROR "install test: ctest does not list '${expected}':\n${step_output}")
  endif()
endforeach()
if(NOT step_output MATCHES "Total Tests: 2\n")
  message(FATAL_ERROR "install test: expected 2 effect tests:\n${step_output}")
endif()
set(junit "${consumer_build}/effects-junit.xml")
step("run consumer effect tests" "${CMAKE_COMMAND}" -E chdir "${consumer_build}"
  ctest -L "^effects$" -j2 --output-on-failure --output-junit "${junit}")
file(READ "${junit}" junit_text)
if(NOT junit_text MATCHES "name=\"consumer.red\"" OR NOT junit_text MATCHES "name=\"consumer.green\"")
  message(FATAL_ERROR "install test: ctest's JUnit lacks the effect tests:\n${junit_text}")
endif()
# A case that does not match its golden fails its CTest test (never a silent pass).
execute_process(COMMAND "${CMAKE_COMMAND}" -E chdir "${consumer_build}" ctest -L "^effects-failing$" --output-on-failure
  RESULT_VARIABLE failing_rc OUTPUT_VARIABLE failing_out ERROR_VARIABLE failing_err)
if(failing_rc EQUAL 0 OR NOT failing_out MATCHES "failing.blue-is-not-red .*Failed")
  message(FATAL_ERROR "install test: the mismatching effect test did not fail (${failing_rc}):\n${failing_out}\n${failing_err}")
endif()
message(STATUS "install test: a mismatching case fails its CTest test: ok")
