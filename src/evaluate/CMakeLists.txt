# Validation on recordings with references (stepfis evaluate, real-data tests).
target_sources(stepfis_core PRIVATE
  evaluate_recording.cpp
  evaluate_summary.cpp
)
