# stepfis_core: the Qt-free library. Each folder adds its own sources with
# target_sources() in its CMakeLists.txt (explicit lists, no globbing).
add_library(stepfis_core STATIC)
target_include_directories(stepfis_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(stepfis_core
  PUBLIC Eigen3::Eigen nlohmann_json::nlohmann_json
  PRIVATE stepfis_warnings stepfis_sanitizers NLopt::nlopt Threads::Threads)
target_compile_definitions(stepfis_core PUBLIC STEPFIS_VERSION="${PROJECT_VERSION}")
set_target_properties(stepfis_core PROPERTIES POSITION_INDEPENDENT_CODE ON)

add_subdirectory(fis)
add_subdirectory(io)
add_subdirectory(signal)
add_subdirectory(pdr)
add_subdirectory(tuning)
add_subdirectory(export)
add_subdirectory(sim)
add_subdirectory(evaluate)
add_subdirectory(cli)
