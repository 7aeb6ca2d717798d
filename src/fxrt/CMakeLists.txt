# Modules in dependency order: each may use only those listed before it.
set(FXRT_MODULE_DIRS core model parse compile image scene gl pipeline context reload)
foreach(dir IN LISTS FXRT_MODULE_DIRS)
  if(EXISTS "${CMAKE_CURRENT_SOURCE_DIR}/${dir}/CMakeLists.txt")
    add_subdirectory(${dir})
  endif()
endforeach()
