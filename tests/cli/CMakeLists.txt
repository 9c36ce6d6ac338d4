# Tests of cli: stepfis_add_gtest(test_cli ...).
stepfis_add_gtest(test_cli_model test_cli_model.cpp)
add_dependencies(test_cli_model stepfis)
stepfis_add_gtest(test_cli_inspect test_cli_inspect.cpp)
add_dependencies(test_cli_inspect stepfis)
stepfis_add_gtest(test_cli_evaluate test_cli_evaluate.cpp)
add_dependencies(test_cli_evaluate stepfis)
