# signal: mounting (sensor_to_body parsing, applying, estimating), the sensor
# calibration and the step-detection chain. No files, no fuzzy logic.
stepfis_add_library(stepfis_signal SOURCES
  mounting.cpp
  mounting_estimate.cpp
  calibration_model.cpp
  calibration_fit.cpp
  steady_segments.cpp
  butterworth.cpp
  attitude_filter.cpp
  step_pipeline.cpp
  stride_autocorrelation.cpp
  plausibility.cpp
  step_matching.cpp
  step_feature_span.cpp
  sample_rate.cpp
  resample.cpp
  PUBLIC Eigen3::Eigen
)
