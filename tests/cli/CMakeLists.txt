# Tests of the `fxrt` command line: they run the real executable as a user would.
if(NOT TARGET fxrt_cli)
  return()
endif()

# The CI reports are checked by real consumers: Debian's python3 with python3-jsonschema
# (JSON Schema Draft 2020-12) and python3-junitparser, and xmllint against docs/schema/junit.xsd
# (tools/deps.sh installs all three). /usr/bin first: a python3 of pyenv or a venv earlier on
# PATH lacks Debian's modules. Not found: the tests that need them fail and say what to install.
find_program(FXRT_PYTHON3 NAMES python3 PATHS /usr/bin NO_DEFAULT_PATH)
find_program(FXRT_PYTHON3 NAMES python3)
find_program(FXRT_XMLLINT NAMES xmllint)
set(fxrt_cli_tool_defs
  FXRT_PYTHON3="${FXRT_PYTHON3}" FXRT_XMLLINT="${FXRT_XMLLINT}")
fxrt_add_test(fxrt_cli_tests
  SOURCES cli_test.cpp run_process.cpp
  DEPS nlohmann_json::nlohmann_json
  LABELS unit)
target_compile_definitions(fxrt_cli_tests PRIVATE FXRT_CLI_PATH="$<TARGET_FILE:fxrt_cli>" ${fxrt_cli_tool_defs})
add_dependencies(fxrt_cli_tests fxrt_cli)

# `fxrt check` over the shared corpus of real-world effect files (outside the repo; the
# test skips itself when the corpus is absent, e.g. on a clean CI clone).
fxrt_add_test(fxrt_cli_corpus_tests
  SOURCES corpus_test.cpp run_process.cpp
  LABELS unit)
target_compile_definitions(fxrt_cli_corpus_tests PRIVATE FXRT_CLI_PATH="$<TARGET_FILE:fxrt_cli>")
add_dependencies(fxrt_cli_corpus_tests fxrt_cli)

# render/test on a headless context, and the project's own golden images.
if(TARGET fxrt_gl AND TARGET fxrt_context AND TARGET fxrt_scene)
  fxrt_add_test(fxrt_cli_gl_tests
    SOURCES cli_gl_test.cpp hostile_cli_test.cpp ci_reports_test.cpp run_process.cpp
    DEPS fxrt::image nlohmann_json::nlohmann_json
    LABELS gl)
  target_compile_definitions(fxrt_cli_gl_tests PRIVATE FXRT_CLI_PATH="$<TARGET_FILE:fxrt_cli>" ${fxrt_cli_tool_defs})
  add_dependencies(fxrt_cli_gl_tests fxrt_cli)

  # Goldens were made once with `fxrt test tests/cli/golden/manifest.json --update-goldens`
  # and are committed; this renders and compares (tolerances), never hashes.
  add_test(NAME golden.ShippedEffects
    COMMAND fxrt_cli test "${CMAKE_CURRENT_SOURCE_DIR}/golden/manifest.json"
            --out "${CMAKE_CURRENT_BINARY_DIR}/golden-output" --root "${PROJECT_SOURCE_DIR}")
  set_tests_properties(golden.ShippedEffects PROPERTIES LABELS gl TIMEOUT 300)
  # What the shipped effects do not cover, from fixtures (tests/cli/golden-features/fx: outside tests/fixtures and tests/cli/golden, the fuzz smoke runs' seed folders, so those deterministic runs stay as they were; and the SAS
  # bloom): a file texture with mipmaps, sampler address modes and an asymmetric border
  # colour, a multi-pass render-target effect, a cube environment map rendered and
  # reflected, and a Draw=Buffer post-process over the built-in test card. Made once with
  # `fxrt test tests/cli/golden-features/manifest.json --update-goldens --root .`.
  add_test(NAME golden.Features
    COMMAND fxrt_cli test "${CMAKE_CURRENT_SOURCE_DIR}/golden-features/manifest.json"
            --out "${CMAKE_CURRENT_BINARY_DIR}/golden-features-output" --root "${PROJECT_SOURCE_DIR}")
  set_tests_properties(golden.Features PROPERTIES LABELS gl TIMEOUT 300)
endif()

# Content written for D3D hosts (SAS scripts, host semantics, mesh files, camera and time).
if(TARGET fxrt_gl AND TARGET fxrt_context AND TARGET fxrt_scene)
  fxrt_add_test(fxrt_cli_content_tests
    SOURCES content_gl_test.cpp run_process.cpp
    DEPS fxrt::image nlohmann_json::nlohmann_json
    LABELS gl)
  target_compile_definitions(fxrt_cli_content_tests PRIVATE FXRT_CLI_PATH="$<TARGET_FILE:fxrt_cli>")
  add_dependencies(fxrt_cli_content_tests fxrt_cli)
endif()

# What a previewing host picks where the application would have (technique, quad states, sizes).
if(TARGET fxrt_gl AND TARGET fxrt_context AND TARGET fxrt_scene)
  fxrt_add_test(fxrt_cli_preview_tests
    SOURCES preview_gl_test.cpp run_process.cpp
    DEPS fxrt::image
    LABELS gl)
  target_compile_definitions(fxrt_cli_preview_tests PRIVATE FXRT_CLI_PATH="$<TARGET_FILE:fxrt_cli>")
  add_dependencies(fxrt_cli_preview_tests fxrt_cli)
endif()

# `fxrt render` over the shared corpus: the share of runnable real effects that draw a picture.
if(TARGET fxrt_gl AND TARGET fxrt_context AND TARGET fxrt_scene)
  fxrt_add_test(fxrt_cli_corpus_render_tests
    SOURCES corpus_render_test.cpp run_process.cpp
    DEPS fxrt::image nlohmann_json::nlohmann_json
    LABELS gl corpus)
  target_compile_definitions(fxrt_cli_corpus_render_tests PRIVATE FXRT_CLI_PATH="$<TARGET_FILE:fxrt_cli>")
  add_dependencies(fxrt_cli_corpus_render_tests fxrt_cli)
endif()

# Goldens of content written the way D3D authors write it (tests/fixtures/content): an FX
# Composer bloom on an input image and on the test card, a SAS loop, normal mapping from a
# DDS normal map on a glTF mesh, default render states on the built-in meshes and an OBJ,
# matrices set by name, TIME. Made once with --update-goldens; this renders and compares.
if(TARGET fxrt_gl AND TARGET fxrt_context AND TARGET fxrt_scene)
  add_test(NAME golden.D3DContent
    COMMAND fxrt_cli test "${PROJECT_SOURCE_DIR}/tests/fixtures/content/manifest.json"
            --out "${CMAKE_CURRENT_BINARY_DIR}/golden-content-output" --root "${PROJECT_SOURCE_DIR}")
  set_tests_properties(golden.D3DContent PROPERTIES LABELS gl TIMEOUT 300)
endif()
