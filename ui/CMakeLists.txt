# The Qt workbench. Built only when Qt 6 is found.
#
# One static library per folder; each links only the layers below it, so the
# target_link_libraries below are the workbench's dependency graph:
#   stepfis_ui_document  the open model (undo stack), the open subject, tuning runs, autosave (no widgets)
#   stepfis_ui_models    item models and data for the views          -> document
#   stepfis_ui_views     panels and charts                           -> models, document
#   stepfis_ui_app       main window, panel table, dialogs, startup  -> views, models, document
# and the executable is a thin main() over stepfis_ui_app.
find_package(Qt6 6.4 COMPONENTS Widgets Charts DataVisualization Test OpenGL QUIET)
if(NOT Qt6_FOUND)
  message(STATUS "stepfis: Qt 6 (Widgets, DataVisualization) not found; the workbench is not built")
  return()
endif()

# Every layer includes by folder ("document/model_document.h") from ui/.
set(STEPFIS_UI_DIR ${CMAKE_CURRENT_SOURCE_DIR})
function(stepfis_ui_library name)
  add_library(${name} STATIC ${ARGN})
  target_include_directories(${name} PUBLIC ${STEPFIS_UI_DIR})
  set_target_properties(${name} PROPERTIES AUTOMOC ON)
  target_link_libraries(${name} PRIVATE stepfis_warnings)
endfunction()

add_subdirectory(document)
add_subdirectory(models)
add_subdirectory(views)
add_subdirectory(app)

# Model update + 41 x 41 surface recomputation; only built with Qt.
if(STEPFIS_BUILD_BENCHMARKS)
  find_package(benchmark REQUIRED)
  add_executable(bench_ui_update ${PROJECT_SOURCE_DIR}/bench/bench_ui_update.cpp)
  target_link_libraries(bench_ui_update PRIVATE stepfis_ui_models stepfis_warnings benchmark::benchmark)
  target_compile_definitions(bench_ui_update PRIVATE STEPFIS_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  # The GUI thread's latency during long work and the time a cancel takes
  # (prints figures; the GUI tests only assert that the work is off the GUI thread).
  find_package(Qt6 REQUIRED COMPONENTS Test)
  add_executable(gui_latency ${PROJECT_SOURCE_DIR}/bench/gui_latency.cpp)
  target_link_libraries(gui_latency PRIVATE stepfis_ui_app stepfis_warnings Qt6::Test)
  target_include_directories(gui_latency PRIVATE ${PROJECT_SOURCE_DIR}/tests/ui)  # the tests' timer-gap probe and message sink
  target_compile_definitions(gui_latency PRIVATE STEPFIS_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endif()
