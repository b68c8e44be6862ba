add_subdirectory(reckon)
