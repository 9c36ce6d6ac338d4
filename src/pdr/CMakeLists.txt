# pdr: gyro heading (Eq. 8) and step-and-heading dead reckoning.
stepfis_add_library(stepfis_pdr SOURCES
  heading.cpp
  gyro_bias.cpp
  step_length.cpp
  pdr_tracker.cpp
  run_pdr.cpp
  PUBLIC stepfis_subject
)
