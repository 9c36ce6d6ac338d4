# The panels, charts and editors.
stepfis_ui_library(stepfis_ui_views
  error_legend.cpp
  residual_bars.cpp
  calibration_panel.cpp
  membership_chart.cpp
  variable_editor.cpp
  membership_editor.cpp
  rule_table_view.cpp
  heat_map_view.cpp
  map_painting.cpp
  surface_3d_view.cpp
  surface_panel.cpp
  rule_viewer.cpp
  validation_panel.cpp
  time_series_chart.cpp
  plot_area_aligner.cpp
  subject_panel.cpp
  recording_view.cpp
  live_fit_panel.cpp
  trajectory_view.cpp
  compare_difference_map.cpp
  compare_view.cpp
  tune_option_label.cpp
  feature_span_text.cpp
  opt_in_tuning_box.cpp
  tuning_panel.cpp
  export_panel.cpp
)
target_link_libraries(stepfis_ui_views
  PUBLIC stepfis_ui_models stepfis_ui_document stepfis_export stepfis_fis stepfis_io stepfis_pdr stepfis_signal
         stepfis_subject stepfis_tuning Qt6::Widgets Qt6::Charts Qt6::DataVisualization)
