# Sources of src/tuning are added here with target_sources(stepfis_core PRIVATE ...).
target_sources(stepfis_core PRIVATE
  algorithms.cpp
  cross_validation.cpp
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
  tuner.cpp
  weinberg.cpp
)
