cmake_minimum_required(VERSION 3.25)
project(stepfis VERSION 0.1.0 LANGUAGES C CXX
        DESCRIPTION "Fuzzy step-length estimator workbench for waist-mounted PDR")

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/lib)
set(CMAKE_ARCHIVE_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/lib)

option(STEPFIS_BUILD_UI "Build the Qt workbench" ON)
option(STEPFIS_BUILD_TESTS "Build the tests" ON)
option(STEPFIS_BUILD_BENCHMARKS "Build the benchmarks" ON)

include(cmake/Warnings.cmake)
include(cmake/Sanitizers.cmake)

# Where the tests find the sibling ../shared folder (datasets, reference).
set(STEPFIS_SHARED_DIR "${PROJECT_SOURCE_DIR}/../shared" CACHE PATH "The shared/ folder beside the project")

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(nlohmann_json 3.10 REQUIRED)
find_package(NLopt REQUIRED)
find_package(Threads REQUIRED)
# APDM Opal .h5 recordings (src/io/import/apdm_h5.cpp): the HDF5 C library.
find_package(HDF5 REQUIRED COMPONENTS C)

add_subdirectory(src)

if(STEPFIS_BUILD_UI)
  add_subdirectory(ui)
endif()

if(STEPFIS_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()

if(STEPFIS_BUILD_BENCHMARKS)
  add_subdirectory(bench)
endif()
