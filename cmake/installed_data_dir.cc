// Compiled into every program that links reckon::common from an installed
// reckon package (reckonConfig.cmake adds it and RECKON_INSTALLED_DATA_DIR):
// names the installed data catalogue for reckon::data_dir(). Weak, so two
// targets of one program may both carry it.
extern "C" const char* reckon_installed_data_dir();
extern "C" __attribute__((weak)) const char* reckon_installed_data_dir() { return RECKON_INSTALLED_DATA_DIR; }
