# The one pipeline every host runs (load -> compile -> GL create); on top of the stages it
# wires, below the hosts (tools, reload, samples) that call it.
fxrt_add_module(pipeline
  SOURCES build_effect.cpp
  DEPS fxrt::core fxrt::model fxrt::parse fxrt::compile fxrt::gl)
