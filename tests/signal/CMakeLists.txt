# Tests of signal: stepfis_add_gtest(test_signal ...).
stepfis_add_gtest(test_mounting test_mounting.cpp)
# The step-detection chain on real recordings (helper C).
stepfis_add_gtest(test_step_counting test_step_counting.cpp)
stepfis_add_gtest(test_calibration_fit test_calibration_fit.cpp)
stepfis_add_gtest(test_step_pipeline test_step_pipeline.cpp)
# The chain's fast atan2 / incremental sin-cos (lead).
stepfis_add_gtest(test_fast_math test_fast_math.cpp)
# The front end's fast path against reference code (helper e2).
stepfis_add_gtest(test_attitude_fast_path test_attitude_fast_path.cpp)
stepfis_add_gtest(test_real_walks test_real_walks.cpp)
