# tuning: parameter map, objectives, NLopt, rule search, Weinberg fit,
# cross-validation and the Table-4 report.
stepfis_add_library(stepfis_tuning SOURCES
  algorithms.cpp
  anchor_surface.cpp
  cross_validation.cpp
  law_fit.cpp
  objective.cpp
  parallel_runs.cpp
  recommended_options.cpp
  scale_fit.cpp
  parameter_map.cpp
  step_predictor.cpp
  synthetic_trials.cpp
  table_report.cpp
  trial_data.cpp
  trial_estimate.cpp
  trial_loader.cpp
  tune_options_check.cpp
  tuner.cpp
  walk_coverage.cpp
  walk_selection.cpp
  weinberg.cpp
  PUBLIC stepfis_subject
  PRIVATE NLopt::nlopt Threads::Threads Eigen3::Eigen
)
