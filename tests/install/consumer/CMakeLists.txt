# A program outside the tree that uses the installed reckon package, as a
# user's project would (tests/install/check_install.py builds it).
cmake_minimum_required(VERSION 3.25)
project(reckon_consumer LANGUAGES C CXX)
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

find_package(reckon 0.1 REQUIRED)

add_executable(bandwidth_of_uav main.cc)
target_link_libraries(bandwidth_of_uav PRIVATE reckon::hq nlohmann_json::nlohmann_json)

# Every installed header, in one translation unit: each must find what it
# includes in the install tree (and its dependencies' packages).
file(GLOB_RECURSE headers RELATIVE ${reckon_INCLUDE_DIR} ${reckon_INCLUDE_DIR}/*.h)
list(SORT headers)
set(text "// Generated: every installed reckon header.\n")
foreach(h IN LISTS headers)
  string(APPEND text "#include \"${h}\"\n")
endforeach()
string(APPEND text "int main() { return 0; }\n")
file(CONFIGURE OUTPUT ${CMAKE_BINARY_DIR}/all_headers.cc CONTENT "${text}")
add_executable(all_headers ${CMAKE_BINARY_DIR}/all_headers.cc)
get_property(modules DIRECTORY PROPERTY IMPORTED_TARGETS)
list(FILTER modules INCLUDE REGEX "^reckon::")
target_link_libraries(all_headers PRIVATE ${modules})
message(STATUS "reckon targets: ${modules}")
