# libFuzzer harnesses (the fuzz preset; scripts/fuzz.sh runs them). Each reads its input as a user's file or
# option would be read; an InputError is the expected answer to a bad input, anything else is a finding.
foreach(target fuzz_case_file fuzz_set fuzz_checkpoint fuzz_series)
  add_executable(${target} ${target}.cpp)
  target_link_libraries(${target} PRIVATE wavesph_analysis)
  target_link_options(${target} PRIVATE -fsanitize=fuzzer)
  target_compile_definitions(${target} PRIVATE WAVESPH_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  set_target_properties(${target} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/fuzz)
endforeach()
