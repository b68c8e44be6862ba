reckon_module(common SOURCES error.cc data_dir.cc number.cc toml_table.cc progress.cc DEPS tomlplusplus::tomlplusplus)
target_compile_definitions(reckon_common PRIVATE RECKON_DATA_DIR="${RECKON_DATA_DIR}")
add_subdirectory(test)
