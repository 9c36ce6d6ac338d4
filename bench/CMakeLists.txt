find_package(benchmark REQUIRED)
# Benchmarks print figures; they are never timed tests.
function(stepfis_add_benchmark name)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE stepfis_core stepfis_warnings benchmark::benchmark)
  target_compile_definitions(${name} PRIVATE STEPFIS_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endfunction()
stepfis_add_benchmark(bench_eval bench_eval.cpp)
stepfis_add_benchmark(bench_tuning bench_tuning.cpp)
stepfis_add_benchmark(bench_signal bench_signal.cpp)
stepfis_add_benchmark(bench_import bench_import.cpp)
# A population study (minutes): prints figures, times nothing (docs/tuning.md).
add_executable(study_population study_population.cpp)
target_link_libraries(study_population PRIVATE stepfis_core stepfis_warnings)
# The same model in fuzzylite (Debian libfuzzylite-dev), for the issue's speed ratio.
find_path(FUZZYLITE_INCLUDE_DIR fl/Headers.h)
find_library(FUZZYLITE_LIBRARY fuzzylite)
if(FUZZYLITE_INCLUDE_DIR AND FUZZYLITE_LIBRARY)
  stepfis_add_benchmark(bench_fuzzylite bench_fuzzylite.cpp)
  target_include_directories(bench_fuzzylite SYSTEM PRIVATE ${FUZZYLITE_INCLUDE_DIR})
  target_link_libraries(bench_fuzzylite PRIVATE ${FUZZYLITE_LIBRARY})
else()
  message(STATUS "fuzzylite not found: bench_fuzzylite is not built (apt-get install libfuzzylite-dev)")
endif()
# Step-length laws on mobgap-lab's real per-step lengths (seconds): prints figures (docs/tuning.md).
# The command line parsed by the CLI's own parser (src/cli/cli_args.cpp).
add_executable(study_mobgap study_mobgap.cpp ${PROJECT_SOURCE_DIR}/src/cli/cli_args.cpp)
target_link_libraries(study_mobgap PRIVATE stepfis_core stepfis_warnings Eigen3::Eigen)
target_compile_definitions(study_mobgap PRIVATE STEPFIS_SHARED_DIR="${STEPFIS_SHARED_DIR}")
# The simulator against mobgap-lab's real steps at matched length and cadence (seconds): figures for docs/simulator.md.
add_executable(study_sim_vs_real study_sim_vs_real.cpp ${PROJECT_SOURCE_DIR}/src/cli/cli_args.cpp)
target_link_libraries(study_sim_vs_real PRIVATE stepfis_core stepfis_warnings Eigen3::Eigen)
target_compile_definitions(study_sim_vs_real PRIVATE STEPFIS_SHARED_DIR="${STEPFIS_SHARED_DIR}")
