cmake_minimum_required(VERSION 3.25)
project(reckon VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "" FORCE)
endif()

option(RECKON_WERROR "Treat warnings as errors (CI turns this on)" OFF)
option(RECKON_BUILD_TESTS "Build the test suite" ON)
option(RECKON_BUILD_BENCH "Build the benchmarks" ON)

include(cmake/reckon_module.cmake)

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(nlohmann_json 3.10 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(tomlplusplus REQUIRED)
find_package(fmt REQUIRED)
find_package(NLopt REQUIRED)
find_package(Boost 1.74 REQUIRED)
find_package(SQLite3 REQUIRED)
find_package(Threads REQUIRED)
# Least squares for identification (src/identify): Debian libceres-dev.
find_package(Ceres REQUIRED)

# SLICOT is a Fortran library without a CMake package; it is called through
# extern "C" symbols and needs LAPACK, BLAS and the gfortran runtime
# (cmake/FindSLICOT.cmake, installed for consumers too).
list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/cmake)
find_package(LAPACK REQUIRED)
find_package(SLICOT REQUIRED)
add_library(reckon_slicot INTERFACE)
set_target_properties(reckon_slicot PROPERTIES EXPORT_NAME slicot)
target_link_libraries(reckon_slicot INTERFACE SLICOT::SLICOT)

if(RECKON_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  include(GoogleTest)
endif()

# The built-in aircraft catalogue lives in data/aircraft; binaries find it
# through RECKON_DATA_DIR (overridable at run time with $RECKON_DATA_DIR).
# An installed package has it in <prefix>/share/reckon/data, which its
# consumers are told by reckonConfig.cmake (cmake/reckon_package.cmake).
set(RECKON_DATA_DIR "${CMAKE_CURRENT_SOURCE_DIR}/data" CACHE PATH "Data folder")

add_subdirectory(src)
add_subdirectory(apps)
# cmake --install: headers, libraries, reckonConfig.cmake, data, programs.
include(cmake/reckon_package.cmake)
reckon_install_package()
if(RECKON_BUILD_TESTS)
  add_subdirectory(tests)
endif()
if(RECKON_BUILD_BENCH)
  find_package(benchmark REQUIRED)
  add_subdirectory(bench)
endif()
