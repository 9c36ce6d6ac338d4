# Tests of io: stepfis_add_gtest(test_io ...).
stepfis_add_gtest(test_model_io test_model_io.cpp)
stepfis_add_gtest(test_recording_io test_recording_io.cpp)
stepfis_add_gtest(test_profile_io test_profile_io.cpp)
stepfis_add_gtest(test_import_samples test_import_samples.cpp)
stepfis_add_gtest(test_import_generated test_import_generated.cpp)
add_dependencies(test_import_generated stepfis)
