# Command-line tools. The CLI needs the pipeline (parse, compile, gl) and image modules;
# while a checkout lacks them it is skipped with a note rather than breaking the build.
if(TARGET fxrt_pipeline AND TARGET fxrt_image)
  add_subdirectory(fxrt)
else()
  message(STATUS "fxrt CLI not built: needs the pipeline and image modules")
endif()
# The dual paraboloid showcase program (and the library bench/ and tests/showcase share).
if(TARGET fxrt_pipeline AND TARGET fxrt_context AND TARGET fxrt_image AND TARGET fxrt_scene)
  add_subdirectory(showcase)
endif()
