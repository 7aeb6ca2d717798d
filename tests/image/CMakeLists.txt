fxrt_add_test(fxrt_image_tests
  SOURCES image_test.cpp image_io_test.cpp image_compare_test.cpp html_report_test.cpp dds_test.cpp
  DEPS fxrt::image
  LABELS unit)
