# glslang and SPIRV-Cross stay PRIVATE: nothing that links fxrt::compile sees their headers.
execute_process(COMMAND dpkg-query -W -f=${Version} spirv-cross
  OUTPUT_VARIABLE FXRT_SPIRV_CROSS_VERSION OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
if(NOT FXRT_SPIRV_CROSS_VERSION)
  set(FXRT_SPIRV_CROSS_VERSION "unknown")
endif()
fxrt_add_module(compile
  SOURCES
    compiler.cpp
    glslang_frontend.cpp
    hlsl_scan.cpp
    isolated_frontend.cpp
    shader_cache.cpp
    source_lines.cpp
    spirv_backend.cpp
  DEPS fxrt::model
  PRIVATE_DEPS glslang::glslang glslang::SPIRV glslang::HLSL glslang::glslang-default-resource-limits
    SPIRV-Tools-opt SPIRV-Tools spirv-cross-glsl spirv-cross-core)
# glslang's headers change class layouts on ENABLE_HLSL; Debian builds the library with it.
target_compile_definitions(fxrt_compile PRIVATE ENABLE_HLSL
  FXRT_SPIRV_CROSS_VERSION="${FXRT_SPIRV_CROSS_VERSION}"
  FXRT_VERSION="${PROJECT_VERSION}")
# Debian's glslang is built without RTTI, so UBSan's vptr check cannot link against it.
if(FXRT_SANITIZE)
  set_source_files_properties(glslang_frontend.cpp PROPERTIES COMPILE_OPTIONS "-fno-sanitize=vptr")
endif()

# glslang's own process (isolated_frontend.h): the library starts it with posix_spawn and finds
# it in the build tree, at its install path (libexec/fxrt), beside the running executable, or
# at $FXRT_HLSL_WORKER.
# Built from the front end's own sources rather than linking fxrt_compile, which depends on it.
add_executable(fxrt-hlsl-worker hlsl_worker_main.cpp glslang_frontend.cpp isolated_frontend.cpp source_lines.cpp)
target_include_directories(fxrt-hlsl-worker PRIVATE "${PROJECT_SOURCE_DIR}/src")
target_compile_definitions(fxrt-hlsl-worker PRIVATE ENABLE_HLSL)
target_link_libraries(fxrt-hlsl-worker PRIVATE fxrt::model glslang::glslang glslang::SPIRV glslang::HLSL
  glslang::glslang-default-resource-limits SPIRV-Tools-opt SPIRV-Tools)
target_compile_options(fxrt-hlsl-worker PRIVATE -Wall -Wextra -Wno-unused-parameter)
set_target_properties(fxrt-hlsl-worker PROPERTIES RUNTIME_OUTPUT_DIRECTORY "${PROJECT_BINARY_DIR}/libexec/fxrt")
target_compile_definitions(fxrt_compile PRIVATE
  FXRT_HLSL_WORKER_BUILD_PATH="${PROJECT_BINARY_DIR}/libexec/fxrt/fxrt-hlsl-worker"
  FXRT_HLSL_WORKER_INSTALL_PATH="${CMAKE_INSTALL_FULL_LIBEXECDIR}/fxrt/fxrt-hlsl-worker")
# Everything that compiles effects needs the worker next to it.
add_dependencies(fxrt_compile fxrt-hlsl-worker)
install(TARGETS fxrt-hlsl-worker RUNTIME DESTINATION "${CMAKE_INSTALL_LIBEXECDIR}/fxrt")
