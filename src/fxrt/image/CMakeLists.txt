fxrt_add_module(image
  SOURCES image.cpp image_io.cpp image_compare.cpp html_report.cpp test_card.cpp dds_file.cpp
  DEPS fxrt::core
  PRIVATE_DEPS fmt::fmt PkgConfig::STB)
