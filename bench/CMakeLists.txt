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

# showcase: dual paraboloid vs cube vs sphere map — speed (with hand-written GL beside),
# angular error, seam and sampling density (figures in the README).
if(TARGET fxrt_showcase)
  fxrt_add_bench(paraboloid_bench SOURCES paraboloid_bench.cpp paraboloid_hand_gl.cpp DEPS fxrt_showcase)
endif()

# parse: preprocessing vs parsing of .fx effects (hot-reload budget).
if(TARGET fxrt_parse)
  fxrt_add_bench(fxrt_parse_bench SOURCES parse_bench.cpp DEPS fxrt::parse)
endif()

# gl: pass.apply()+parameter updates vs hand-written GL for a 200-draw frame (same run).
if(TARGET fxrt_gl AND TARGET fxrt_context AND TARGET fxrt_compile)
  fxrt_add_bench(fxrt_runtime_bench SOURCES runtime_bench.cpp DEPS fxrt::gl fxrt::context fxrt::compile fxrt::scene)
endif()

# browser: hot-reload latency (save -> first frame with the new effect), Mesa cache off/on.
if(TARGET fxrt_sample_host AND TARGET fxrt_context)
  fxrt_add_bench(reload_bench SOURCES reload_bench.cpp DEPS fxrt_sample_host fxrt::context)
  fxrt_use_fast_allocator(reload_bench)  # measures what the browser does, with its allocator
endif()

# corpus: `fxrt check` throughput over ../shared/corpus/fx, cold and cached (issue: real-world effects).
if(TARGET fxrt_parse AND TARGET fxrt_compile)
  fxrt_add_bench(corpus_check_bench SOURCES corpus_check_bench.cpp DEPS fxrt::compile fxrt::parse)
endif()
