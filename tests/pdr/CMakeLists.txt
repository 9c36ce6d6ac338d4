# Tests of pdr: stepfis_add_gtest(test_pdr ...).
# Heading, dead reckoning, loop closure.
stepfis_add_gtest(test_pdr test_pdr.cpp)
stepfis_add_gtest(test_cli_pdr test_cli_pdr.cpp)
add_dependencies(test_cli_pdr stepfis)
