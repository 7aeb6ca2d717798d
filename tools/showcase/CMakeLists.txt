# The dual paraboloid showcase: a small library (renderer + probe statistics) shared by
# the fxrt-showcase program, bench/paraboloid_bench.cpp and tests/showcase, and the
# program tools/demo.sh runs.
add_library(fxrt_showcase STATIC showcase_renderer.cpp probe_stats.cpp)
target_include_directories(fxrt_showcase PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(fxrt_showcase PUBLIC fxrt::gl fxrt::context fxrt::scene fxrt::image
                                    PRIVATE fxrt::pipeline)
target_compile_options(fxrt_showcase PRIVATE -Wall -Wextra -Wno-unused-parameter)
target_compile_definitions(fxrt_showcase PUBLIC FXRT_EFFECTS_DIR="${PROJECT_SOURCE_DIR}/effects")

add_executable(fxrt-showcase main.cpp)
target_link_libraries(fxrt-showcase PRIVATE fxrt_showcase fmt::fmt)
target_compile_options(fxrt-showcase PRIVATE -Wall -Wextra -Wno-unused-parameter)
set_target_properties(fxrt-showcase PROPERTIES RUNTIME_OUTPUT_DIRECTORY "${PROJECT_BINARY_DIR}/bin")
install(TARGETS fxrt-showcase RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
