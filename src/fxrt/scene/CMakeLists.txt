fxrt_add_module(scene
  SOURCES primitives.cpp tangent_frame.cpp mesh_file.cpp environment_mapping.cpp transforms.cpp orbit_camera.cpp sample_scene.cpp
  DEPS fxrt::core glm::glm
  PRIVATE_DEPS tinyobjloader::tinyobjloader TinyGLTF::TinyGLTF)
