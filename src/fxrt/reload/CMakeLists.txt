# The watcher and reloader need only core/model; the standard build (load + compile)
# is added when the parse and compile modules exist in this tree.
set(reload_sources file_watcher.cpp recording_file_system.cpp reloader.cpp)
set(reload_deps fxrt::core fxrt::model Threads::Threads)
if(TARGET fxrt_parse AND TARGET fxrt_compile)
  list(APPEND reload_sources effect_builder.cpp)
  list(APPEND reload_deps fxrt::parse fxrt::compile)
endif()
fxrt_add_module(reload
  SOURCES ${reload_sources}
  DEPS ${reload_deps})
