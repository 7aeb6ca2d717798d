# Benchmark programs (Google Benchmark). One fxrt_add_bench() line per program; each owner
# adds its own. Figures and commands are reported from these programs, not from unit tests.
function(fxrt_add_bench name)
  cmake_parse_arguments(ARG "" "" "SOURCES;DEPS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_DEPS} benchmark::benchmark)
  target_compile_definitions(${name} PRIVATE FXRT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  target_compile_options(${name} PRIVATE -Wall -Wextra -Wno-unused-parameter)
endfunction()

# compile: cold vs cached compileEffect beside glslangValidator + spirv-cross (same run).
if(TARGET fxrt_parse)
  fxrt_add_bench(fxrt_compile_bench SOURCES compile_bench.cpp DEPS fxrt::compile fxrt::parse)
  target_compile_definitions(fxrt_compile_bench PRIVATE FXRT_BENCH_HAVE_PARSE=1)
else()
  fxrt_add_bench(fxrt_compile_bench SOURCES compile_bench.cpp DEPS fxrt::compile)
endif()

# parse: preprocessing vs parsing of .fx effects (hot-reload budget).
if(TARGET fxrt_parse)
  fxrt_add_bench(fxrt_parse_bench SOURCES parse_bench.cpp DEPS fxrt::parse)
endif()
