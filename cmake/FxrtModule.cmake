# fxrt_add_module(NAME SOURCES ... [DEPS ...] [PRIVATE_DEPS ...])
# One static library per folder of src/fxrt; DEPS are the fxrt modules and libraries
# its headers expose, PRIVATE_DEPS what only its .cpp files use. Keeping glslang and
# SPIRV-Cross PRIVATE to `compile` is what stops the GL layer from including them.
function(fxrt_add_module name)
  cmake_parse_arguments(ARG "" "" "SOURCES;DEPS;PRIVATE_DEPS" ${ARGN})
  set(target fxrt_${name})
  add_library(${target} STATIC ${ARG_SOURCES})
  add_library(fxrt::${name} ALIAS ${target})
  target_include_directories(${target} PUBLIC
    $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/src>
    $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
  target_link_libraries(${target} PUBLIC ${ARG_DEPS} PRIVATE ${ARG_PRIVATE_DEPS})
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wno-unused-parameter)
  set_target_properties(${target} PROPERTIES EXPORT_NAME ${name})
  set_property(GLOBAL APPEND PROPERTY FXRT_MODULES ${target})
endfunction()

# fxrt_add_test(NAME SOURCES ... [DEPS ...] [LABELS ...])
# A GoogleTest executable; each TEST becomes one CTest test carrying LABELS
# (unit = no GL context, gl = needs a headless context).
# EXCLUDE names tests (Suite.Name) left out of discovery, for a test that the caller registers
# itself (e.g. under xvfb-run).
function(fxrt_add_test name)
  cmake_parse_arguments(ARG "" "" "SOURCES;DEPS;LABELS;EXCLUDE" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_DEPS} GTest::gtest GTest::gtest_main)
  # The test code itself at -O0 without debug info: less than half the compile time of -O2 -g
  # (measured 14.1 s -> 6.5 s at -O1 for tests/compile/compile_test.cpp, 15% less again at -O0),
  # and the suite is half the build; its bodies drive the libraries, which keep the build
  # type's flags. The sanitizer build keeps line tables in test code (for its reports).
  if(FXRT_SANITIZE)
    target_compile_options(${name} PRIVATE -O0)
  elseif(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
    target_compile_options(${name} PRIVATE -O0 -g0)
  endif()
  target_compile_definitions(${name} PRIVATE
    FXRT_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    FXRT_BINARY_DIR="${PROJECT_BINARY_DIR}")
  set(filter)
  if(ARG_EXCLUDE)
    list(JOIN ARG_EXCLUDE ":" excluded)
    set(filter TEST_FILTER "-${excluded}")
  endif()
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 ${filter} PROPERTIES LABELS "${ARG_LABELS}")
endfunction()

# Links tcmalloc into an executable that hot-reloads effects (see FxrtDependencies.cmake),
# when it was found and no sanitizer owns malloc; otherwise glibc's malloc stays.
function(fxrt_use_fast_allocator target)
  if(TARGET PkgConfig::TCMALLOC AND NOT FXRT_SANITIZE)
    # --no-as-needed: the executable calls malloc through libc's symbols; keep the library.
    target_link_libraries(${target} PRIVATE -Wl,--no-as-needed PkgConfig::TCMALLOC -Wl,--as-needed)
  endif()
endfunction()
