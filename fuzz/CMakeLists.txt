# libFuzzer targets (-DFXRT_FUZZ=ON, clang only): the .fx parser, the JSON loader, the
# whole check pipeline, and incremental preprocessing against a full run (differential). tools/fuzz.sh builds them in build-fuzz/ and runs each for a bounded
# time over a seed corpus; with FXRT_FUZZ on, CTest gets a short smoke run of each.
#
# The fxrt modules are instrumented for coverage (-fsanitize=fuzzer-no-link) and built with
# ASan + UBSan; third-party static libraries (glslang, SPIRV-Tools, Boost) stay as Debian
# built them with GCC, which links fine because clang uses the same libstdc++.
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "FXRT_FUZZ needs clang (configure with CC=clang CXX=clang++)")
endif()

set(FXRT_FUZZ_SANITIZERS "address,undefined")
# The CTest smoke runs are deterministic: a fixed seed and a fixed number of executions per
# target (not a wall-clock budget), so a commit that passes here passes in CI, and a finding
# reproduces with the same command. Open-ended exploration is tools/fuzz.sh's job.
set(FXRT_FUZZ_SMOKE_SEED 1 CACHE STRING "libFuzzer -seed of the CTest fuzz smoke runs")
set(FXRT_FUZZ_SMOKE_SCALE 1 CACHE STRING "Multiplies every target's smoke execution count")

# UBSan's vptr check needs RTTI of every polymorphic class it meets; Debian builds glslang
# with -fno-rtti (no typeinfo for glslang::TShader), so that one check is left out.
set(FXRT_FUZZ_NO_VPTR -fno-sanitize=vptr)

get_property(fxrt_modules GLOBAL PROPERTY FXRT_MODULES)
foreach(module IN LISTS fxrt_modules)
  target_compile_options(${module} PRIVATE
    -fsanitize=fuzzer-no-link,${FXRT_FUZZ_SANITIZERS} ${FXRT_FUZZ_NO_VPTR} -fno-sanitize-recover=undefined
    -fno-omit-frame-pointer)
  # Whatever links an instrumented module needs the sanitizer runtimes.
  target_link_options(${module} INTERFACE -fsanitize=${FXRT_FUZZ_SANITIZERS})
endforeach()

function(fxrt_add_fuzzer name)
  cmake_parse_arguments(ARG "" "DICT;SMOKE_RUNS" "SOURCES;DEPS;SEED_DIRS" ${ARGN})
  if(NOT ARG_SEED_DIRS)
    set(ARG_SEED_DIRS ${FXRT_FUZZ_SEED_DIRS})
  endif()
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_DEPS})
  target_compile_options(${name} PRIVATE
    -fsanitize=fuzzer,${FXRT_FUZZ_SANITIZERS} ${FXRT_FUZZ_NO_VPTR} -fno-sanitize-recover=undefined -fno-omit-frame-pointer)
  target_link_options(${name} PRIVATE -fsanitize=fuzzer,${FXRT_FUZZ_SANITIZERS} ${FXRT_FUZZ_NO_VPTR})
  if(FXRT_BUILD_TESTS)
    # Smoke run: new inputs go to a scratch folder in the build tree, seeds are read only;
    # a crash, leak or sanitizer report fails the test and leaves its input in findings/.
    set(scratch "${CMAKE_CURRENT_BINARY_DIR}/smoke-corpus/${name}")
    set(findings "${CMAKE_CURRENT_BINARY_DIR}/findings/${name}")
    file(MAKE_DIRECTORY "${scratch}" "${findings}")
    set(dict_args)
    if(ARG_DICT)
      set(dict_args "-dict=${CMAKE_CURRENT_SOURCE_DIR}/${ARG_DICT}")
    endif()
    math(EXPR runs "${ARG_SMOKE_RUNS} * ${FXRT_FUZZ_SMOKE_SCALE}")
    # The scratch corpus starts empty each run, as in a clean clone, so the run is the same
    # here and in CI (-reload=0: no timed re-reads of the corpus folders).
    add_test(NAME ${name}_smoke
      COMMAND sh -c "rm -rf \"$1\" && mkdir -p \"$1\" && shift && exec \"$@\"" smoke "${scratch}"
              $<TARGET_FILE:${name}> -seed=${FXRT_FUZZ_SMOKE_SEED} -runs=${runs} -reload=0 -timeout=10
              -rss_limit_mb=2048 -max_len=65536 -print_final_stats=1 -artifact_prefix=${findings}/ ${dict_args}
              "${scratch}" ${ARG_SEED_DIRS})
    set_tests_properties(${name}_smoke PROPERTIES LABELS "fuzz" TIMEOUT 300)
  endif()
endfunction()

# Seeds, copied flat into the build tree at configure time (libFuzzer reads folders
# recursively, and tests/fixtures/fuzz/pending/ holds open findings that would stall it).
set(seed_dir "${CMAKE_CURRENT_BINARY_DIR}/seeds")
file(REMOVE_RECURSE "${seed_dir}")
file(MAKE_DIRECTORY "${seed_dir}")
set(seed_roots "${PROJECT_SOURCE_DIR}/effects" "${PROJECT_SOURCE_DIR}/tests/fixtures" "${PROJECT_SOURCE_DIR}/tests/json/fixtures")
if(IS_DIRECTORY "${PROJECT_SOURCE_DIR}/../shared/corpus/fx")
  list(APPEND seed_roots "${PROJECT_SOURCE_DIR}/../shared/corpus/fx")
endif()
foreach(root IN LISTS seed_roots)
  file(GLOB_RECURSE seed_files "${root}/*.fx" "${root}/*.fxh" "${root}/*.json" "${root}/*.hlsl")
  foreach(f IN LISTS seed_files)
    if(f MATCHES "/pending/")
      continue()
    endif()
    # Folders of render fixtures (SAS scripts, meshes, content goldens) say NOT_FUZZ_SEEDS:
    # the smoke runs' inputs are the parser's fixtures, so adding a render test does not
    # change what the deterministic smoke explores.
    get_filename_component(seed_folder "${f}" DIRECTORY)
    if(EXISTS "${seed_folder}/NOT_FUZZ_SEEDS")
      continue()
    endif()
    file(RELATIVE_PATH rel "${PROJECT_SOURCE_DIR}/.." "${f}")
    string(REPLACE "/" "_" flat "${rel}")
    configure_file("${f}" "${seed_dir}/${flat}" COPYONLY)
  endforeach()
endforeach()
set(FXRT_FUZZ_SEED_DIRS "${seed_dir}")

# SMOKE_RUNS: about 15 s of each target on this 2-core machine under ASan.
fxrt_add_fuzzer(fuzz_fx_parser SOURCES fuzz_fx_parser.cpp DEPS fxrt::parse DICT fx.dict SMOKE_RUNS 1200)
fxrt_add_fuzzer(fuzz_json_loader SOURCES fuzz_json_loader.cpp DEPS fxrt::parse DICT json.dict SMOKE_RUNS 5000)
fxrt_add_fuzzer(fuzz_preprocess_memo SOURCES fuzz_preprocess_memo.cpp DEPS fxrt::parse DICT fx.dict SMOKE_RUNS 600)
if(TARGET fxrt_compile)
  fxrt_add_fuzzer(fuzz_check_pipeline SOURCES fuzz_check_pipeline.cpp DEPS fxrt::parse fxrt::compile DICT fx.dict
                  SMOKE_RUNS 900)
endif()
# Untrusted images (goldens, textures) and test manifests: seeded with the shipped goldens
# and the manifest beside them.
if(TARGET fxrt_image)
  fxrt_add_fuzzer(fuzz_image_reader SOURCES fuzz_image_reader.cpp DEPS fxrt::image SMOKE_RUNS 30000
                  SEED_DIRS "${PROJECT_SOURCE_DIR}/tests/cli/golden")
endif()
if(TARGET fxrt_image)
  fxrt_add_fuzzer(fuzz_dds_reader SOURCES fuzz_dds_reader.cpp DEPS fxrt::image SMOKE_RUNS 30000
                  SEED_DIRS "${PROJECT_SOURCE_DIR}/tests/fixtures/dds")
endif()
if(TARGET fxrt_cli)
  fxrt_add_fuzzer(fuzz_test_manifest SOURCES fuzz_test_manifest.cpp "${PROJECT_SOURCE_DIR}/tools/fxrt/test_manifest.cpp"
                  DEPS fxrt::parse fxrt::image fxrt::context fmt::fmt DICT json.dict SMOKE_RUNS 30000
                  SEED_DIRS "${PROJECT_SOURCE_DIR}/tests/cli/golden")
  target_include_directories(fuzz_test_manifest PRIVATE "${PROJECT_SOURCE_DIR}/tools/fxrt")
endif()
