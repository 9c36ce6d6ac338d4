# evaluate: validation on recordings with references (stepfis evaluate, the
# real-data tests): steps, mounting and distance against what the sidecar knows.
stepfis_add_library(stepfis_evaluate SOURCES
  evaluate_recording.cpp
  evaluate_summary.cpp
  PUBLIC stepfis_subject
)
