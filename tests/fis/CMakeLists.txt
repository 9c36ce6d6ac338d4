stepfis_add_gtest(test_fis
  test_term.cpp
  test_engine.cpp
  test_centroid.cpp
  test_fast_eval.cpp
)
stepfis_add_gtest(test_octave_oracle test_octave_oracle.cpp)
set_property(DIRECTORY APPEND PROPERTY TEST_INCLUDE_FILES ${CMAKE_CURRENT_SOURCE_DIR}/oracle_test_properties.cmake)
