# Tests of tuning: stepfis_add_gtest(test_tuning ...).
stepfis_add_gtest(test_tuning
  test_parameter_map.cpp
  test_trial_data.cpp
  test_tuner.cpp
  test_smoothness.cpp
  test_anchor_surface.cpp
  test_law_fit.cpp
  test_ensemble.cpp
  test_trimmed_mean.cpp
  test_tune_options_check.cpp
  test_scale_fit.cpp
  test_walk_selection.cpp
  test_walk_coverage.cpp
  test_grid_cover.cpp
  test_rule_weights.cpp
  test_demo_subject.cpp
)
stepfis_add_gtest(test_tuning_cli test_cli_tune.cpp)
if(TARGET stepfis)
  add_dependencies(test_tuning_cli stepfis)
endif()

