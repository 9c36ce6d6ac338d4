target_sources(stepfis_core PRIVATE
  io_error.cpp
  atomic_file.cpp
  json_fields.cpp
  recording_reader.cpp
  recording_writer.cpp
  recording_checks.cpp
  subject_profile.cpp
  model_file.cpp
  fis_file.cpp
)

# Importers of vendor files (parsing and unit conversion only).
target_sources(stepfis_core PRIVATE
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
  import/read_any.cpp
)
# The binary importers (axivity_cwa.cpp, apdm_h5.cpp) come from another branch;
# until both are here, read_any refuses .cwa and .h5.
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/import/axivity_cwa.cpp AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/import/apdm_h5.cpp)
  target_compile_definitions(stepfis_core PRIVATE STEPFIS_HAVE_BINARY_IMPORTERS=1)
endif()
