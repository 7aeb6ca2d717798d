fxrt_add_test(fxrt_scene_tests
  SOURCES primitives_test.cpp tangent_frame_test.cpp environment_mapping_test.cpp transforms_test.cpp sample_scene_test.cpp
  DEPS fxrt::scene
  LABELS unit)
