fxrt_add_test(fxrt_compile_tests
  SOURCES compile_test.cpp isolated_frontend_test.cpp
  DEPS fxrt::compile
  LABELS unit)
# A worker that misbehaves on request, for the isolation tests; and the real one.
add_executable(fxrt_fake_hlsl_worker fake_hlsl_worker.cpp)
target_link_libraries(fxrt_fake_hlsl_worker PRIVATE fxrt::compile)
add_dependencies(fxrt_compile_tests fxrt_fake_hlsl_worker)
target_compile_definitions(fxrt_compile_tests PRIVATE
  FXRT_FAKE_HLSL_WORKER="$<TARGET_FILE:fxrt_fake_hlsl_worker>"
  FXRT_HLSL_WORKER="$<TARGET_FILE:fxrt-hlsl-worker>")
# Through the .fx front end (fixtures with exact diagnostics, shipped effects, corpus).
if(TARGET fxrt_parse)
  fxrt_add_test(fxrt_compile_fx_tests
    SOURCES compile_fx_test.cpp
    DEPS fxrt::compile fxrt::parse
    LABELS unit)
endif()
