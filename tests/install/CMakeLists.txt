# Proves the installed package works for another project: install this build into a
# temporary prefix, then configure and build tests/install/consumer (find_package(fxrt),
# link fxrt::fxrt) against that prefix only, and run it. Needs a complete build (ctest
# after `cmake --build`), as `cmake --install` does.
if(NOT (TARGET fxrt_parse AND TARGET fxrt_compile AND TARGET fxrt_gl AND TARGET fxrt_context AND TARGET fxrt_scene))
  message(STATUS "install test not registered: needs the parse, compile, gl, context and scene modules")
  return()
endif()

set(consumer_flags "")
if(FXRT_SANITIZE)
  set(consumer_flags "-fsanitize=address,undefined")
endif()
if(CMAKE_GENERATOR MATCHES "Ninja")
  set(consumer_generator "Ninja")
else()
  set(consumer_generator "Unix Makefiles")
endif()
add_test(NAME install.ConsumerFindsPackageAndRunsAnEffect
  COMMAND "${CMAKE_COMMAND}"
    -DFXRT_BINARY_DIR=${PROJECT_BINARY_DIR}
    -DCONSUMER_SOURCE_DIR=${CMAKE_CURRENT_SOURCE_DIR}/consumer
    -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/work
    -DCONFIG=$<CONFIG>
    -DGENERATOR=${consumer_generator}
    -DCONSUMER_FLAGS=${consumer_flags}
    -DCXX_COMPILER=${CMAKE_CXX_COMPILER}
    -P ${CMAKE_CURRENT_SOURCE_DIR}/run_install_test.cmake)
# Installing while other tests write into the build tree is fine; two installs of the same
# build into the same prefix are not, hence RESOURCE_LOCK (the asan build uses its own tree).
set_tests_properties(install.ConsumerFindsPackageAndRunsAnEffect PROPERTIES
  LABELS unit TIMEOUT 600 RESOURCE_LOCK fxrt_install_prefix)
