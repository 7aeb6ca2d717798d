fxrt_add_module(model
  SOURCES enums.cpp effect_desc.cpp
  DEPS fxrt::core)
