# Helpers that keep every module's CMakeLists short and alike.

function(reckon_warnings target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic -Wshadow
    -Wnon-virtual-dtor -Wconversion -Wno-sign-conversion)
  if(RECKON_WERROR)
    target_compile_options(${target} PRIVATE -Werror)
  endif()
endfunction()

# reckon_module(NAME SOURCES a.cc b.cc DEPS reckon_lti Eigen3::Eigen)
# builds library reckon_NAME with include root src/ (so code writes
# #include "lti/state_space.h").
function(reckon_module name)
  cmake_parse_arguments(M "" "" "SOURCES;DEPS" ${ARGN})
  add_library(reckon_${name} STATIC ${M_SOURCES})
  target_include_directories(reckon_${name} PUBLIC ${PROJECT_SOURCE_DIR}/src)
  target_link_libraries(reckon_${name} PUBLIC ${M_DEPS})
  reckon_warnings(reckon_${name})
endfunction()

# reckon_test(NAME SOURCES x_test.cc DEPS reckon_lti) -> gtest executable
# registered with CTest, test names discovered per TEST().
function(reckon_test name)
  if(NOT RECKON_BUILD_TESTS)
    return()
  endif()
  cmake_parse_arguments(T "" "" "SOURCES;DEPS" ${ARGN})
  add_executable(${name} ${T_SOURCES})
  target_link_libraries(${name} PRIVATE ${T_DEPS} GTest::gtest GTest::gtest_main)
  target_compile_definitions(${name} PRIVATE
    RECKON_DATA_DIR="${RECKON_DATA_DIR}"
    RECKON_THESIS_DATA_DIR="${PROJECT_SOURCE_DIR}/data/thesis")
  reckon_warnings(${name})
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 300)
endfunction()
