# libFuzzer target for the input readers every command uses (JSON with its
# depth and size limits, TOML tables, CSV) and for the error line a reader's
# message becomes, built with clang and ASan/UBSan as a separate small
# project (the main build is g++). run.sh configures, builds and runs it for a
# bounded time; CTest calls run.sh.
cmake_minimum_required(VERSION 3.25)
project(reckon_input_fuzz LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
find_package(nlohmann_json 3.10 REQUIRED)
find_package(tomlplusplus REQUIRED)
set(SRC ${CMAKE_CURRENT_SOURCE_DIR}/../../src)
add_executable(fuzz_inputs fuzz_inputs.cc ${SRC}/common/error.cc ${SRC}/common/error_line.cc ${SRC}/common/json_file.cc
               ${SRC}/common/input_file.cc ${SRC}/common/number.cc ${SRC}/common/toml_table.cc ${SRC}/stats/csv.cc
               ${SRC}/link/crc.cc ${SRC}/link/messages.cc ${SRC}/link/frame.cc ${SRC}/studies/link_json.cc)
target_include_directories(fuzz_inputs PRIVATE ${SRC})
target_link_libraries(fuzz_inputs PRIVATE nlohmann_json::nlohmann_json tomlplusplus::tomlplusplus)
target_compile_options(fuzz_inputs PRIVATE -g -O1 -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=undefined)
target_link_options(fuzz_inputs PRIVATE -fsanitize=fuzzer,address,undefined)
