# The stepfis command: one file per command (cmd_<name>.cpp), listed in commands.cpp.
add_executable(stepfis
  main.cpp
  cli_args.cpp
  commands.cpp
  subject_args.cpp
  signal_args.cpp
  tuning_trials.cpp
  coverage_output.cpp
  cmd_eval.cpp
  cmd_surface.cpp
  cmd_convert.cpp
  cmd_simulate.cpp
  cmd_inspect.cpp
  cmd_profile.cpp
  cmd_tune.cpp
  cmd_report.cpp
  cmd_export_c.cpp
  cmd_steps.cpp
  cmd_calibrate.cpp
  cmd_pdr.cpp
  cmd_import.cpp
  cmd_evaluate.cpp
)
target_link_libraries(stepfis PRIVATE
  stepfis_fis stepfis_signal stepfis_io stepfis_subject stepfis_pdr stepfis_tuning stepfis_evaluate stepfis_export stepfis_sim
  stepfis_warnings stepfis_sanitizers)
