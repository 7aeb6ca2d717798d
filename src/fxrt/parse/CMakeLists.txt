# The effect front ends: .fx (Boost.Wave preprocessor + effect parser) and JSON.
set(parse_sources
  constant_intrinsics.cpp finish_effect.cpp hlsl_compat.cpp sas_script.cpp preprocessor.cpp hlsl_writer.cpp fx_states.cpp fx_parser.cpp load_effect.cpp)
# The JSON front end (json_*.cpp) is written separately; build it when it is in the tree.
file(GLOB json_sources CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/json_*.cpp")
fxrt_add_module(parse
  SOURCES ${parse_sources} ${json_sources}
  DEPS fxrt::model fxrt::core
  PRIVATE_DEPS fmt::fmt fxrt_boost_wave nlohmann_json::nlohmann_json)
if(EXISTS "${CMAKE_CURRENT_SOURCE_DIR}/json_effect.cpp")
  target_compile_definitions(fxrt_parse PRIVATE FXRT_HAVE_JSON_EFFECT=1)
endif()
