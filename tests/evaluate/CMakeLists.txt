# Tests of evaluate: scoring against a recording's references.
stepfis_add_gtest(test_evaluate test_evaluate.cpp)
