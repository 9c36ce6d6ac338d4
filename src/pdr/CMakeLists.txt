# Sources of src/pdr are added here with target_sources(stepfis_core PRIVATE ...).
# Heading and dead reckoning.
target_sources(stepfis_core PRIVATE
  heading.cpp
  gyro_bias.cpp
  step_length.cpp
  pdr_tracker.cpp
  run_pdr.cpp
)
