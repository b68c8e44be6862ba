reckon_module(common SOURCES error.cc error_line.cc input_file.cc json_file.cc limits.cc output_file.cc data_dir.cc number.cc
  toml_table.cc progress.cc DEPS tomlplusplus::tomlplusplus nlohmann_json::nlohmann_json)
target_compile_definitions(reckon_common PRIVATE RECKON_DATA_DIR="${RECKON_DATA_DIR}")
add_subdirectory(test)
