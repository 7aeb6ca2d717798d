# All third-party code fxrt uses, found from Debian 12 packages (see tools/deps.sh).
find_package(PkgConfig REQUIRED)
find_package(Threads REQUIRED)
find_package(fmt REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(glm REQUIRED)
find_package(glslang REQUIRED)          # glslang-dev (HLSL front end, SPIR-V back end)
find_package(SPIRV-Tools REQUIRED)      # needed by glslang's static SPIRV library
find_package(SPIRV-Tools-opt REQUIRED)
find_package(spirv_cross_core REQUIRED) # spirv-cross (C++ API)
find_package(spirv_cross_glsl REQUIRED)
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
pkg_check_modules(EGL REQUIRED IMPORTED_TARGET egl)
pkg_check_modules(STB REQUIRED IMPORTED_TARGET stb)
find_package(glfw3 3.3 REQUIRED)
# Mesh files (`--mesh`): Wavefront OBJ (libtinyobjloader-dev) and glTF 2.0 (libtinygltf-dev,
# which Debian builds as a shared library with its JSON and image code inside).
find_package(tinyobjloader REQUIRED)
find_package(TinyGLTF REQUIRED)
pkg_check_modules(IMGUI IMPORTED_TARGET imgui)
# tcmalloc (libgoogle-perftools-dev) for the programs that hot-reload (the browser and its
# benchmark): Boost.Wave and glslang allocate per token, and tcmalloc cuts the showcase's
# load from 6.6 to 4.6 ms CPU (fxrt_parse_bench with and without LD_PRELOAD). Not for the
# library (its users choose their allocator) nor for sanitizer builds (ASan owns malloc).
pkg_check_modules(TCMALLOC IMPORTED_TARGET libtcmalloc_minimal)
if(FXRT_BUILD_TESTS)
  find_package(GTest REQUIRED)
  include(GoogleTest)
endif()
if(FXRT_BUILD_BENCHMARKS)
  find_package(benchmark REQUIRED)
endif()
# Boost.Wave (libboost-wave-dev): the C preprocessor of the .fx front end. Debian ships no
# CMake config for boost_thread/chrono/atomic (which boost_wave-config requires), so the
# libraries are found directly; Wave's headers reference boost::thread's once-flag code.
find_package(Boost 1.74 REQUIRED)
find_library(FXRT_BOOST_WAVE_LIBRARY NAMES boost_wave REQUIRED)
find_library(FXRT_BOOST_FILESYSTEM_LIBRARY NAMES boost_filesystem REQUIRED)
find_library(FXRT_BOOST_THREAD_LIBRARY NAMES boost_thread libboost_thread.so.1.74.0 REQUIRED)
if(NOT TARGET fxrt_boost_wave)
  add_library(fxrt_boost_wave INTERFACE IMPORTED)
  target_link_libraries(fxrt_boost_wave INTERFACE Boost::headers ${FXRT_BOOST_WAVE_LIBRARY}
    ${FXRT_BOOST_FILESYSTEM_LIBRARY} ${FXRT_BOOST_THREAD_LIBRARY} Threads::Threads)
endif()
