# libFuzzer targets for every reader of user files, built only with
# -DSTEPFIS_BUILD_FUZZERS=ON and clang (the top-level CMakeLists then compiles
# everything with ASan, UBSan and fuzzer coverage). Run them with scripts/fuzz.
function(stepfis_add_fuzzer name)
  add_executable(${name} ${name}.cpp)
  target_link_libraries(${name} PRIVATE stepfis_io)
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
endfunction()

stepfis_add_fuzzer(fuzz_model_json)
stepfis_add_fuzzer(fuzz_fis)
stepfis_add_fuzzer(fuzz_recording)
stepfis_add_fuzzer(fuzz_profile)
