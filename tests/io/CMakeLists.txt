# Tests of io: stepfis_add_gtest(test_io ...).
stepfis_add_gtest(test_model_io test_model_io.cpp)
stepfis_add_gtest(test_recording_io test_recording_io.cpp)
stepfis_add_gtest(test_profile_io test_profile_io.cpp)
# Vendor binary formats: Axivity .cwa, APDM .h5 (the test writes .h5 files itself).
stepfis_add_gtest(test_axivity_cwa test_axivity_cwa.cpp)
stepfis_add_gtest(test_apdm_h5 test_apdm_h5.cpp)
target_link_libraries(test_apdm_h5 PRIVATE HDF5::HDF5)
