# io: model JSON and MATLAB .fis, recordings (stepfis-trial/1), subject
# profiles, atomic saves. Reads and writes files; holds no algorithms.
stepfis_add_library(stepfis_io SOURCES
  io_error.cpp
  atomic_file.cpp
  json_fields.cpp
  recording_kind.cpp
  recording_reader.cpp
  recording_writer.cpp
  recording_checks.cpp
  subject_profile.cpp
  model_file.cpp
  fis_file.cpp
  import/axivity_cwa.cpp
  import/apdm_h5.cpp
  PUBLIC stepfis_fis stepfis_signal nlohmann_json::nlohmann_json
  PRIVATE HDF5::HDF5
)
