add_subdirectory(reckon)
add_subdirectory(reckon-uav)
