# Tests of the `fxrt` command line: they run the real executable as a user would.
if(NOT TARGET fxrt_cli)
  return()
endif()
fxrt_add_test(fxrt_cli_tests
  SOURCES cli_test.cpp run_process.cpp
  DEPS nlohmann_json::nlohmann_json
  LABELS unit)
target_compile_definitions(fxrt_cli_tests PRIVATE FXRT_CLI_PATH="$<TARGET_FILE:fxrt_cli>")
add_dependencies(fxrt_cli_tests fxrt_cli)

# `fxrt check` over the shared corpus of real-world effect files (outside the repo; the
# test skips itself when the corpus is absent, e.g. on a clean CI clone).
fxrt_add_test(fxrt_cli_corpus_tests
  SOURCES corpus_test.cpp run_process.cpp
  LABELS unit)
target_compile_definitions(fxrt_cli_corpus_tests PRIVATE FXRT_CLI_PATH="$<TARGET_FILE:fxrt_cli>")
add_dependencies(fxrt_cli_corpus_tests fxrt_cli)
