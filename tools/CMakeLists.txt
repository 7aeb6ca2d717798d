# Command-line tools. The CLI needs the parse and compile modules; while a checkout lacks
# them (early in the project) it is skipped with a note rather than breaking the build.
if(TARGET fxrt_parse AND TARGET fxrt_compile AND TARGET fxrt_image)
  add_subdirectory(fxrt)
else()
  message(STATUS "fxrt CLI not built: needs the parse, compile and image modules")
endif()
# The dual paraboloid showcase program (and the library bench/ and tests/showcase share).
if(TARGET fxrt_parse AND TARGET fxrt_compile AND TARGET fxrt_gl AND TARGET fxrt_context AND TARGET fxrt_image AND TARGET fxrt_scene)
  add_subdirectory(showcase)
endif()
