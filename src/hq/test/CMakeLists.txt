reckon_test(hq_test
  SOURCES bandwidth_test.cc neal_smith_test.cc ocm_test.cc bounded_test.cc
  DEPS reckon_hq)

# Command-line contracts of reckon hq / reproduce hq.
if(RECKON_BUILD_TESTS)
  find_package(Python3 REQUIRED COMPONENTS Interpreter)
  add_test(NAME hq_cli COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/cli_hq_test.py $<TARGET_FILE:reckon>
           WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
  set_tests_properties(hq_cli PROPERTIES TIMEOUT 600)
endif()
