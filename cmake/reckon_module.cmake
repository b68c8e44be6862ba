# Helpers that keep every module's CMakeLists short and alike.
include(GNUInstallDirs)

function(reckon_warnings target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic -Wshadow
    -Wnon-virtual-dtor -Wconversion -Wno-sign-conversion)
  if(RECKON_WERROR)
    target_compile_options(${target} PRIVATE -Werror)
  endif()
endfunction()

# Where the installed package keeps its headers: <prefix>/include/reckon,
# so installed code includes "lti/state_space.h" as the tree does.
set(RECKON_INSTALL_INCLUDEDIR ${CMAKE_INSTALL_INCLUDEDIR}/reckon)

# reckon_module(NAME SOURCES a.cc b.cc DEPS reckon_lti Eigen3::Eigen)
# builds library reckon_NAME (alias reckon::NAME) with include root src/ (so
# code writes #include "lti/state_space.h"), and installs it: the library,
# the headers of every folder its sources are in (at the same path below
# include/reckon), and the target in the reckonTargets export set as
# reckon::NAME. The package's find_dependency calls are derived from the
# DEPS of all modules (cmake/reckon_package.cmake), so a new module needs no
# install code of its own.
function(reckon_module name)
  cmake_parse_arguments(M "" "" "SOURCES;DEPS" ${ARGN})
  add_library(reckon_${name} STATIC ${M_SOURCES})
  add_library(reckon::${name} ALIAS reckon_${name})
  set_target_properties(reckon_${name} PROPERTIES EXPORT_NAME ${name})
  target_include_directories(reckon_${name} PUBLIC
    $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/src>
    $<INSTALL_INTERFACE:${RECKON_INSTALL_INCLUDEDIR}>)
  target_link_libraries(reckon_${name} PUBLIC ${M_DEPS})
  reckon_warnings(reckon_${name})

  install(TARGETS reckon_${name} EXPORT reckonTargets
    ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
  set(dirs ${CMAKE_CURRENT_SOURCE_DIR})
  foreach(src IN LISTS M_SOURCES)
    get_filename_component(src ${src} ABSOLUTE BASE_DIR ${CMAKE_CURRENT_SOURCE_DIR})
    get_filename_component(dir ${src} DIRECTORY)
    list(APPEND dirs ${dir})
  endforeach()
  list(REMOVE_DUPLICATES dirs)
  foreach(dir IN LISTS dirs)
    file(RELATIVE_PATH rel ${PROJECT_SOURCE_DIR}/src ${dir})
    if(rel MATCHES "^\\.\\.")  # a generated source outside src/
      continue()
    endif()
    file(GLOB headers CONFIGURE_DEPENDS ${dir}/*.h)
    if(headers)
      install(FILES ${headers} DESTINATION ${RECKON_INSTALL_INCLUDEDIR}/${rel})
    endif()
  endforeach()
  set_property(GLOBAL APPEND PROPERTY RECKON_MODULES reckon_${name})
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
