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
foreach(expected include/fxrt/parse/load_effect.h include/fxrt/compile/compiler.h bin/fxrt lib/cmake/fxrt/fxrtConfig.cmake)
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
