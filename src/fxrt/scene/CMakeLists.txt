fxrt_add_module(scene
  SOURCES primitives.cpp environment_mapping.cpp transforms.cpp orbit_camera.cpp sample_scene.cpp
  DEPS fxrt::core glm::glm)
