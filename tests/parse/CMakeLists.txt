fxrt_add_test(fxrt_parse_tests
  SOURCES preprocessor_test.cpp states_test.cpp parameters_test.cpp d3d10_test.cpp hlsl_text_test.cpp
          targets_test.cpp fixtures_test.cpp corpus_test.cpp load_effect_test.cpp preprocess_memo_test.cpp
          compat_test.cpp hostile_test.cpp
  DEPS fxrt::parse
  LABELS unit)
