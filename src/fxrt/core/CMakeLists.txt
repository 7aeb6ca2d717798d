fxrt_add_module(core
  SOURCES diagnostic.cpp file_system.cpp path_sandbox.cpp
  PRIVATE_DEPS fmt::fmt)
