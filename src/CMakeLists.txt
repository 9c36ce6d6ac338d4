# The Qt-free core: one static library per folder. Each library's
# target_link_libraries lists exactly the parts it may use (the arrows of
# ../shared/ARCHITECTURE.md, docs/architecture.md); a dependency the picture
# does not have fails to link.
#
#   fis      <- nothing            (terms, variables, rules, Mamdani, centroid)
#   signal   <- nothing            (calibration, filters, mounting, steps, features)
#   io       <- fis, signal        (files only: model JSON/.fis, recordings, profiles)
#   subject  <- io, signal, fis    (recording + profile + overrides -> processed steps)
#   pdr      <- subject            (heading and dead reckoning)
#   tuning   <- subject            (parameter map, objectives, NLopt, reports)
#   export   <- fis, io            (firmware C header)
#   sim      <- io, signal         (the gait and sensor simulator)
#   cli      <- all of them        (the stepfis command)
function(stepfis_add_library name)
  cmake_parse_arguments(ARG "" "" "SOURCES;PUBLIC;PRIVATE" ${ARGN})
  add_library(${name} STATIC ${ARG_SOURCES})
  target_include_directories(${name} PUBLIC ${PROJECT_SOURCE_DIR}/src)
  target_link_libraries(${name} PUBLIC ${ARG_PUBLIC} PRIVATE ${ARG_PRIVATE} stepfis_warnings stepfis_sanitizers)
  target_compile_definitions(${name} PUBLIC STEPFIS_VERSION="${PROJECT_VERSION}")
  set_target_properties(${name} PROPERTIES POSITION_INDEPENDENT_CODE ON)
endfunction()

add_subdirectory(fis)
add_subdirectory(signal)
add_subdirectory(io)
add_subdirectory(subject)
add_subdirectory(pdr)
add_subdirectory(tuning)
add_subdirectory(export)
add_subdirectory(sim)
add_subdirectory(evaluate)

# Everything above, for the consumers that use all of it (tests, benchmarks, the workbench).
add_library(stepfis_core INTERFACE)
target_link_libraries(stepfis_core INTERFACE
  stepfis_fis stepfis_signal stepfis_io stepfis_subject stepfis_pdr stepfis_tuning stepfis_export stepfis_sim
  stepfis_evaluate)

add_subdirectory(cli)
