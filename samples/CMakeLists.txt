# The sample browser (fxrt-browser) and the sample definitions (samples/*.json).
#
# fxrt_sample_host is the part without a window or UI (sample files, the live effect,
# the frame renderer): the browser, its tests and bench/reload_bench.cpp share it. The
# browser needs GLFW + Dear ImGui (Debian's libimgui-dev ships the GLFW and OpenGL3
# backends inside libimgui.a).
if(NOT (TARGET fxrt_reload AND TARGET fxrt_gl AND TARGET fxrt_scene AND TARGET fxrt_parse AND TARGET fxrt_compile))
  message(STATUS "fxrt-browser not built: needs the reload, gl, scene, parse and compile modules")
  return()
endif()

add_library(fxrt_sample_host STATIC
  browser/sample_definition.cpp
  browser/live_effect.cpp
  browser/sample_renderer.cpp
  browser/browser_script.cpp)
target_include_directories(fxrt_sample_host PUBLIC "${PROJECT_SOURCE_DIR}")
target_link_libraries(fxrt_sample_host PUBLIC fxrt::reload fxrt::gl fxrt::scene nlohmann_json::nlohmann_json glm::glm)
target_compile_options(fxrt_sample_host PRIVATE -Wall -Wextra -Wno-unused-parameter)

if(TARGET fxrt_context AND TARGET fxrt_image AND TARGET PkgConfig::IMGUI)
  add_executable(fxrt_browser
    browser/main.cpp
    browser/browser_app.cpp
    browser/parameter_panel.cpp)
  set_target_properties(fxrt_browser PROPERTIES
    OUTPUT_NAME fxrt-browser
    RUNTIME_OUTPUT_DIRECTORY "${PROJECT_BINARY_DIR}/bin")
  target_include_directories(fxrt_browser PRIVATE /usr/include/imgui/backends)
  target_compile_definitions(fxrt_browser PRIVATE
    FXRT_SAMPLES_SOURCE_DIR="${CMAKE_CURRENT_SOURCE_DIR}"
    FXRT_BROWSER_SOURCE_DIR="${CMAKE_CURRENT_SOURCE_DIR}/browser")
  target_link_libraries(fxrt_browser PRIVATE fxrt_sample_host fxrt::context fxrt::image PkgConfig::IMGUI glfw ${CMAKE_DL_LIBS})
  target_compile_options(fxrt_browser PRIVATE -Wall -Wextra -Wno-unused-parameter)
  fxrt_use_fast_allocator(fxrt_browser)
  install(TARGETS fxrt_browser RUNTIME DESTINATION "${CMAKE_INSTALL_BINDIR}")
else()
  message(STATUS "fxrt-browser not built: needs the context and image modules and libimgui-dev")
endif()

file(GLOB fxrt_sample_files "${CMAKE_CURRENT_SOURCE_DIR}/*.json")
install(FILES ${fxrt_sample_files} DESTINATION "${CMAKE_INSTALL_DATADIR}/fxrt/samples")
install(FILES browser/clear.fx DESTINATION "${CMAKE_INSTALL_DATADIR}/fxrt/browser")
