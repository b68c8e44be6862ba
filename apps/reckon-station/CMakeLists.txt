# reckon-station: the pilot's display and the real-time loop (issue 13).
add_executable(reckon-station main.cc)
target_link_libraries(reckon-station PRIVATE reckon_station CLI11::CLI11 nlohmann_json::nlohmann_json)
reckon_warnings(reckon-station)
