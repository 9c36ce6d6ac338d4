# Item models and the data the views draw, computed from the document.
stepfis_ui_library(stepfis_ui_models
  surface_grid.cpp
  term_table_model.cpp
  rule_table_model.cpp
  term_colors.cpp
  step_points.cpp
  true_path.cpp
  trajectory_model.cpp
  surface_difference.cpp
  table4_model.cpp
  model_comparison.cpp
)
target_link_libraries(stepfis_ui_models
  PUBLIC stepfis_ui_document stepfis_fis stepfis_io stepfis_pdr stepfis_signal stepfis_sim stepfis_tuning Qt6::Gui)
