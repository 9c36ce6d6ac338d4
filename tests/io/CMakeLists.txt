# Tests of io: stepfis_add_gtest(test_io ...).
stepfis_add_gtest(test_model_io test_model_io.cpp)
stepfis_add_gtest(test_recording_io test_recording_io.cpp)
stepfis_add_gtest(test_profile_io test_profile_io.cpp)
stepfis_add_gtest(test_atomic_file test_atomic_file.cpp)
stepfis_add_gtest(test_input_safety test_input_safety.cpp)
