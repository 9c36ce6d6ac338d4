# Read by ctest after the tests discovered in test_octave_oracle (listed
# after them in TEST_INCLUDE_FILES). The default Octave oracle runs evalfis on
# 21 models x about 32 stratified inputs (half a minute of CPU); it reserves
# two of ctest's -j slots (one octave-cli process per core).
cmake_policy(VERSION 3.16)
set_tests_properties("OctaveOracle.EvalfisAgreesWithTheEngine" PROPERTIES TIMEOUT 600 PROCESSORS 2 LABELS oracle)
# The full random set, 21 models x 1,000 inputs (5-30 minutes): skipped unless
# STEPFIS_ORACLE_FULL=1, run as  STEPFIS_ORACLE_FULL=1 ctest --preset release -L oracle-full
set_tests_properties("OctaveOracle.EvalfisAgreesWithTheEngineOnTheFullRandomSet" PROPERTIES TIMEOUT 2400 PROCESSORS 2
                     LABELS oracle-full)
