# libFuzzer target for the MAVLink frame parser, built with clang and
# AddressSanitizer as a separate small project (the main build is g++).
# run.sh configures, builds and runs it for a bounded time; CTest calls run.sh.
cmake_minimum_required(VERSION 3.25)
project(reckon_link_fuzz LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(SRC ${CMAKE_CURRENT_SOURCE_DIR}/../../src)
add_executable(fuzz_frame fuzz_frame.cc ${SRC}/link/crc.cc ${SRC}/link/messages.cc ${SRC}/link/frame.cc
               ${SRC}/common/error.cc)
target_include_directories(fuzz_frame PRIVATE ${SRC})
target_compile_options(fuzz_frame PRIVATE -g -O1 -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=undefined)
target_link_options(fuzz_frame PRIVATE -fsanitize=fuzzer,address,undefined)
