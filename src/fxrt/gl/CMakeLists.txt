# The GL runtime. It uses compile/ only for the CompiledEffect data types and scene/ only
# for MeshData, never glslang or SPIRV-Cross (those stay PRIVATE to fxrt_compile).
set(fxrt_gl_deps fxrt::core fxrt::model fxrt::image glm::glm)
foreach(dep compile scene)
  if(TARGET fxrt_${dep})
    list(APPEND fxrt_gl_deps fxrt::${dep})
  endif()
endforeach()
fxrt_add_module(gl
  SOURCES gl_functions.cpp gl_object.cpp device.cpp state_cache.cpp pipeline_state.cpp
          host_target.cpp mesh.cpp texture_loader.cpp parameter_store.cpp semantic_binding.cpp
          effect.cpp pass.cpp technique.cpp program_warmup.cpp gpu_query.cpp
  DEPS ${fxrt_gl_deps}
  PRIVATE_DEPS fmt::fmt)
