# io: model JSON and MATLAB .fis, recordings (stepfis-trial/1), subject
# profiles, atomic saves, and the importers of vendor files (import/: parsing
# and unit conversion). Reads and writes files; holds no algorithms.
stepfis_add_library(stepfis_io SOURCES
  io_error.cpp
  atomic_file.cpp
  output_paths.cpp
  json_fields.cpp
  recording_kind.cpp
  recording_reader.cpp
  recording_writer.cpp
  recording_checks.cpp
  subject_profile.cpp
  model_file.cpp
  fis_file.cpp
  tuning_walks_json.cpp
  import/import_options.cpp
  import/text_table.cpp
  import/imported_stream.cpp
  import/sensor_placement.cpp
  import/phone_streams.cpp
  import/xsens_mt_manager.cpp
  import/movella_dot.cpp
  import/apdm_csv.cpp
  import/shimmer_csv.cpp
  import/sensor_logger.cpp
  import/phyphox.cpp
  import/generic_csv.cpp
  import/axivity_cwa.cpp
  import/apdm_h5.cpp
  import/read_any.cpp
  import/import_target.cpp
  PUBLIC stepfis_fis stepfis_signal nlohmann_json::nlohmann_json
  PRIVATE HDF5::HDF5
)

