# subject: the one road from a recording, an optional profile and what the
# user typed to what the chain needs (each value with its source) and to the
# processed recording. The CLI, the workbench and the tuner all take it.
stepfis_add_library(stepfis_subject SOURCES
  value_source.cpp
  subject.cpp
  resolve.cpp
  process.cpp
  calibrate_recording.cpp
  model_feature_span.cpp
  PUBLIC stepfis_io stepfis_signal stepfis_fis
)
