# Mounting (sensor_to_body parsing, applying, estimating).
target_sources(stepfis_core PRIVATE
  mounting.cpp
  mounting_estimate.cpp
)
# The step-detection chain and the sensor calibration.
target_sources(stepfis_core PRIVATE
  calibration_model.cpp
  calibration_fit.cpp
  calibrate_recording.cpp
  steady_segments.cpp
  butterworth.cpp
  attitude_filter.cpp
  step_pipeline.cpp
  process_recording.cpp
  step_matching.cpp
)
