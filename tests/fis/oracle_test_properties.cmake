# Read by ctest after the tests discovered in test_octave_oracle (listed
# after them in TEST_INCLUDE_FILES). The Octave oracle runs evalfis on 21
# models x 1,000 inputs in one octave-cli process per core: several minutes,
# so it gets a longer timeout than the 600 s of stepfis_add_gtest() and
# reserves two of ctest's -j slots.
cmake_policy(VERSION 3.16)
set_tests_properties("OctaveOracle.EvalfisAgreesWithTheEngine" PROPERTIES TIMEOUT 2400 PROCESSORS 2 LABELS oracle)
