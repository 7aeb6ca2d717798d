fxrt_add_module(model
  SOURCES enums.cpp effect_desc.cpp pixel_formats.cpp host_semantics.cpp semantics.cpp shader_profile.cpp
  DEPS fxrt::core)
