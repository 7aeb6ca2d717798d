# The watcher and reloader need only core/model; the standard build (the pipeline's load
# and compile stages) is added when the pipeline module exists in this tree.
set(reload_sources file_watcher.cpp recording_file_system.cpp reloader.cpp)
set(reload_deps fxrt::core fxrt::model Threads::Threads)
if(TARGET fxrt_pipeline)
  list(APPEND reload_sources effect_builder.cpp)
  list(APPEND reload_deps fxrt::pipeline)
endif()
fxrt_add_module(reload
  SOURCES ${reload_sources}
  DEPS ${reload_deps})
