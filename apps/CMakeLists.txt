add_subdirectory(reckon)
add_subdirectory(reckon-uav)
add_subdirectory(reckon-station)
