# The Qt workbench (issue 6/7). Built only when Qt 6 is found.
find_package(Qt6 6.4 COMPONENTS Widgets Charts DataVisualization Test OpenGL QUIET)
if(NOT Qt6_FOUND)
  message(STATUS "stepfis: Qt 6 (Widgets, DataVisualization) not found; the workbench is not built")
  return()
endif()

# stepfis_ui: document, item models and panels; the executable is a thin main().
add_library(stepfis_ui STATIC
  models/surface_grid.cpp
  models/term_table_model.cpp
  models/rule_table_model.cpp
  models/term_colors.cpp
  models/step_points.cpp
  views/error_legend.cpp
  views/residual_bars.cpp
  views/calibration_panel.cpp
  views/membership_chart.cpp
  views/variable_editor.cpp
  views/membership_editor.cpp
  views/rule_table_view.cpp
  views/heat_map_view.cpp
  views/map_painting.cpp
  views/surface_3d_view.cpp
  views/surface_panel.cpp
  views/rule_viewer.cpp
  views/validation_panel.cpp
  views/time_series_chart.cpp
  views/subject_panel.cpp
  views/recording_view.cpp
  views/live_fit_panel.cpp
  views/trajectory_view.cpp
  models/true_path.cpp
  models/trajectory_model.cpp
  models/surface_difference.cpp
  models/table4_model.cpp
  models/model_comparison.cpp
  views/compare_difference_map.cpp
  views/compare_view.cpp
  views/tuning_panel.cpp
  views/export_panel.cpp
  app/model_document.cpp
  app/message_sink.cpp
  app/autosave.cpp
  app/subject_session.cpp
  app/tuning_run.cpp
  app/startup.cpp
  app/main_window.cpp
)
target_include_directories(stepfis_ui PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(stepfis_ui
  PUBLIC stepfis_core Qt6::Widgets Qt6::DataVisualization Qt6::Charts
  PRIVATE stepfis_warnings)
set_target_properties(stepfis_ui PROPERTIES AUTOMOC ON)

add_executable(stepfis-workbench app/main.cpp)
target_link_libraries(stepfis-workbench PRIVATE stepfis_ui stepfis_warnings)

# Model update + 41 x 41 surface recomputation; only built with Qt.
if(STEPFIS_BUILD_BENCHMARKS)
  find_package(benchmark REQUIRED)
  add_executable(bench_ui_update ${PROJECT_SOURCE_DIR}/bench/bench_ui_update.cpp)
  target_link_libraries(bench_ui_update PRIVATE stepfis_ui stepfis_warnings benchmark::benchmark)
  target_compile_definitions(bench_ui_update PRIVATE STEPFIS_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endif()
