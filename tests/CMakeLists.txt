find_package(GTest REQUIRED)
include(GoogleTest)

# A test executable per part; links stepfis_core (never recompiles its sources).
function(stepfis_add_gtest name)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE stepfis_core stepfis_warnings stepfis_sanitizers GTest::gtest_main)
  target_compile_definitions(${name} PRIVATE
    STEPFIS_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    STEPFIS_SHARED_DIR="${STEPFIS_SHARED_DIR}"
    STEPFIS_BIN_DIR="${CMAKE_RUNTIME_OUTPUT_DIRECTORY}")
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/..)
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)
endfunction()

add_subdirectory(fis)
add_subdirectory(io)
add_subdirectory(signal)
add_subdirectory(pdr)
add_subdirectory(tuning)
add_subdirectory(export)
add_subdirectory(sim)
add_subdirectory(cli)
add_subdirectory(evaluate)
if(STEPFIS_BUILD_UI AND TARGET stepfis_ui_app)
  add_subdirectory(ui)
endif()
