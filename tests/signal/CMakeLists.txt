# Tests of signal: stepfis_add_gtest(test_signal ...).
stepfis_add_gtest(test_mounting test_mounting.cpp)
# The step-detection chain on real recordings.
stepfis_add_gtest(test_step_counting test_step_counting.cpp)
stepfis_add_gtest(test_calibration_fit test_calibration_fit.cpp)
stepfis_add_gtest(test_step_pipeline test_step_pipeline.cpp)
# The chain's fast atan2 / incremental sin-cos.
stepfis_add_gtest(test_fast_math test_fast_math.cpp)
# The front end's fast path against reference code (helper e2).
stepfis_add_gtest(test_attitude_fast_path test_attitude_fast_path.cpp)
# Resampling to the chain's 100 Hz.
stepfis_add_gtest(test_resample test_resample.cpp)
# The mounting estimate on real recordings: re-mountings, the by-eye forward
# axes of movingreality-lumbar, the confidence threshold leave-one-person-out.
stepfis_add_gtest(test_mounting_real test_mounting_rotation.cpp test_mounting_confidence.cpp test_mounting_standing.cpp)
stepfis_add_gtest(test_plausibility test_plausibility.cpp)
stepfis_add_gtest(test_real_walks test_real_walks.cpp)
# The feature span: per-step features over the step pair or the centred stride.
stepfis_add_gtest(test_step_feature_span test_step_feature_span.cpp)
