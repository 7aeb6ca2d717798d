cmake_minimum_required(VERSION 3.25)
# RelWithDebInfo here is -O2 with line tables and function names (-g1), not full debug info:
# backtraces and profiles keep their lines, and the build is a third faster (measured on
# src/fxrt/compile/compiler.cpp: 8.9 s at -O2 -g, 5.9 s at -O2 -g1). A build tree that
# already has the flags keeps them; -DCMAKE_CXX_FLAGS_RELWITHDEBINFO=... overrides.
set(CMAKE_C_FLAGS_RELWITHDEBINFO "-O2 -g1 -DNDEBUG" CACHE STRING "Flags of RelWithDebInfo builds (C)")
set(CMAKE_CXX_FLAGS_RELWITHDEBINFO "-O2 -g1 -DNDEBUG" CACHE STRING "Flags of RelWithDebInfo builds (C++)")
project(fxrt VERSION 0.1.0 DESCRIPTION "Direct3D-style effect files on OpenGL" LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "" FORCE)
endif()

option(FXRT_BUILD_TESTS "Build the test suite" ON)
option(FXRT_BUILD_BENCHMARKS "Build the benchmark programs" ON)
option(FXRT_BUILD_BROWSER "Build the GLFW + Dear ImGui sample browser" ON)
option(FXRT_SANITIZE "Build with AddressSanitizer + UndefinedBehaviorSanitizer" OFF)
option(FXRT_FUZZ "Build libFuzzer targets (needs clang)" OFF)

if(FXRT_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

list(APPEND CMAKE_MODULE_PATH "${CMAKE_CURRENT_SOURCE_DIR}/cmake")
include(GNUInstallDirs)
include(FxrtModule)

# Every dependency is a Debian 12 package; nothing is downloaded at configure time.
include(FxrtDependencies)

add_subdirectory(src/fxrt)
if(EXISTS "${CMAKE_CURRENT_SOURCE_DIR}/tools/CMakeLists.txt")
  add_subdirectory(tools)
endif()
if(FXRT_BUILD_BROWSER AND EXISTS "${CMAKE_CURRENT_SOURCE_DIR}/samples/CMakeLists.txt")
  add_subdirectory(samples)
endif()
if(FXRT_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(FXRT_BUILD_BENCHMARKS AND EXISTS "${CMAKE_CURRENT_SOURCE_DIR}/bench/CMakeLists.txt")
  add_subdirectory(bench)
endif()
if(FXRT_FUZZ AND EXISTS "${CMAKE_CURRENT_SOURCE_DIR}/fuzz/CMakeLists.txt")
  add_subdirectory(fuzz)
endif()
if(EXISTS "${CMAKE_CURRENT_SOURCE_DIR}/cmake/FxrtInstall.cmake")
  include(FxrtInstall)
endif()
