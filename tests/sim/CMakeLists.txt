stepfis_add_gtest(stepfis_sim_tests test_simulator.cpp test_simulate_cli.cpp test_gait_style.cpp test_population_walks.cpp)
# test_simulate_cli.cpp runs the stepfis binary.
add_dependencies(stepfis_sim_tests stepfis)
