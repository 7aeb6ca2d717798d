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
