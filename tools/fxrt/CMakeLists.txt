# The `fxrt` command line tool. Target fxrt_cli, installed as `fxrt` (the name fxrt::fxrt
# belongs to the library interface target).
add_executable(fxrt_cli
  main.cpp arguments.cpp commands.cpp diagnostics_output.cpp reflection_json.cpp
  cmd_check.cpp cmd_reflect.cpp cmd_compile.cpp cmd_convert.cpp)
set_target_properties(fxrt_cli PROPERTIES OUTPUT_NAME fxrt RUNTIME_OUTPUT_DIRECTORY "${PROJECT_BINARY_DIR}/bin")
target_compile_definitions(fxrt_cli PRIVATE FXRT_VERSION="${PROJECT_VERSION}")
target_compile_options(fxrt_cli PRIVATE -Wall -Wextra -Wno-unused-parameter)
target_link_libraries(fxrt_cli PRIVATE fxrt::pipeline fxrt::parse fxrt::compile fxrt::image fmt::fmt
                                       nlohmann_json::nlohmann_json)

# render/test need the GL runtime, headless contexts and the scene meshes.
if(TARGET fxrt_gl AND TARGET fxrt_context AND TARGET fxrt_scene)
  target_sources(fxrt_cli PRIVATE render_session.cpp cmd_render.cpp cmd_test.cpp cmd_bench.cpp test_manifest.cpp
    test_reports.cpp)
  target_compile_definitions(fxrt_cli PRIVATE FXRT_CLI_HAS_RUNTIME=1)
  target_link_libraries(fxrt_cli PRIVATE fxrt::gl fxrt::context fxrt::scene)
else()
  message(STATUS "fxrt render/test not built: need the gl, context and scene modules")
endif()
