fxrt_add_module(core
  SOURCES diagnostic.cpp file_system.cpp
  PRIVATE_DEPS fmt::fmt)
