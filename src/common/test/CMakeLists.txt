reckon_test(common_test SOURCES number_test.cc progress_test.cc DEPS reckon_common)
reckon_test(common_inputs_test SOURCES error_line_test.cc json_file_test.cc limits_test.cc output_file_test.cc
            DEPS reckon_common)

# libFuzzer + ASan/UBSan on the input readers (JSON, TOML, CSV) and the error
# line for a bounded 30 s (tests/input_fuzz, built with clang as its own
# small project).
find_program(RECKON_CLANGXX NAMES clang++-14 clang++)
if(RECKON_BUILD_TESTS AND RECKON_CLANGXX)
  add_test(NAME common.fuzz_inputs
    COMMAND bash ${PROJECT_SOURCE_DIR}/tests/input_fuzz/run.sh ${CMAKE_BINARY_DIR}/input_fuzz 30)
  set_tests_properties(common.fuzz_inputs PROPERTIES TIMEOUT 300)
else()
  message(WARNING "clang++ not found: the input-reader fuzzer (common.fuzz_inputs) is not registered")
endif()
