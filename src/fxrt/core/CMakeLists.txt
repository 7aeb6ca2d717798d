fxrt_add_module(core
  SOURCES diagnostic.cpp file_system.cpp path_sandbox.cpp output_policy.cpp
  PRIVATE_DEPS fmt::fmt)
