reckon_module(common SOURCES error.cc data_dir.cc number.cc DEPS)
target_compile_definitions(reckon_common PRIVATE RECKON_DATA_DIR="${RECKON_DATA_DIR}")
add_subdirectory(test)
