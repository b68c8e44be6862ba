# reckon-uav: a simulated aircraft speaking MAVLink v2 over UDP.
add_library(reckon_uav_plant STATIC uav_plant.cc)
target_include_directories(reckon_uav_plant PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(reckon_uav_plant PUBLIC reckon_airframe reckon_lti)
reckon_warnings(reckon_uav_plant)

add_executable(reckon-uav main.cc)
target_link_libraries(reckon-uav PRIVATE reckon_uav_plant reckon_link reckon_sim CLI11::CLI11 nlohmann_json::nlohmann_json)
reckon_warnings(reckon-uav)

reckon_test(uav_plant_test SOURCES uav_plant_test.cc DEPS reckon_uav_plant)
# The binary itself over loopback UDP: TIMESYNC answers and the latency of
# ATTITUDE through the offset ClockSync estimates (issue 13 item 2).
reckon_test(uav_timesync_test SOURCES uav_timesync_test.cc DEPS reckon_link nlohmann_json::nlohmann_json)
if(TARGET uav_timesync_test)
  target_compile_definitions(uav_timesync_test PRIVATE RECKON_UAV_BINARY="$<TARGET_FILE:reckon-uav>")
  add_dependencies(uav_timesync_test reckon-uav)
endif()
# --input over loopback UDP: the pitch reckon-uav sends is sim's Plant flying
# the same doublet (issue 18 item 2).
reckon_test(uav_input_test SOURCES uav_input_test.cc DEPS reckon_link reckon_sim nlohmann_json::nlohmann_json)
if(TARGET uav_input_test)
  target_compile_definitions(uav_input_test PRIVATE RECKON_UAV_BINARY="$<TARGET_FILE:reckon-uav>")
  add_dependencies(uav_input_test reckon-uav)
endif()
