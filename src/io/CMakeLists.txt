target_sources(stepfis_core PRIVATE
  io_error.cpp
  atomic_file.cpp
  output_paths.cpp
  json_fields.cpp
  recording_reader.cpp
  recording_writer.cpp
  recording_checks.cpp
  subject_profile.cpp
  model_file.cpp
  fis_file.cpp
)
