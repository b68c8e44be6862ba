# The installed package: reckonConfig.cmake, reckonConfigVersion.cmake and
# reckonTargets.cmake (every reckon_module() as reckon::NAME), the data
# catalogue, and the command-line programs. Included by the top
# CMakeLists.txt after every module has been added.
include(CMakePackageConfigHelpers)

set(RECKON_INSTALL_CMAKEDIR ${CMAKE_INSTALL_LIBDIR}/cmake/reckon)
set(RECKON_INSTALL_DATADIR ${CMAKE_INSTALL_DATADIR}/reckon/data)

# How a consumer finds each package a module links (by the namespace of its
# imported targets). A module linking a namespace not in this table is
# reported here at configure time: add its line.
set(_reckon_find_Eigen3 "find_dependency(Eigen3 3.4 NO_MODULE)")
set(_reckon_find_nlohmann_json "find_dependency(nlohmann_json 3.10)")
set(_reckon_find_tomlplusplus "find_dependency(tomlplusplus)")
set(_reckon_find_fmt "find_dependency(fmt)")
set(_reckon_find_NLopt "find_dependency(NLopt)")
set(_reckon_find_Boost "find_dependency(Boost 1.74)")
set(_reckon_find_SQLite "find_dependency(SQLite3)")
set(_reckon_find_Threads "find_dependency(Threads)")
set(_reckon_find_SLICOT "find_dependency(SLICOT)")
set(_reckon_find_LAPACK "find_dependency(LAPACK)")
set(_reckon_find_SDL2 "find_dependency(SDL2)")
set(_reckon_find_OpenGL "find_dependency(OpenGL)")
set(_reckon_find_CLI11 "find_dependency(CLI11)")
set(_reckon_find_Ceres "find_dependency(Ceres)")
# pkg-config imported targets (the station's SDL2/ImGui/stb
# and GStreamer): the consumer recreates them under the same names.
set(_reckon_find_PkgConfig "find_dependency(PkgConfig)
pkg_check_modules(RECKON_STATION_UI REQUIRED IMPORTED_TARGET imgui sdl2 stb)
pkg_check_modules(RECKON_STATION_VIDEO REQUIRED IMPORTED_TARGET gstreamer-1.0 gstreamer-app-1.0 gstreamer-video-1.0)")

function(reckon_install_package)
  get_property(modules GLOBAL PROPERTY RECKON_MODULES)
  # The namespaces (Eigen3::, Boost::, ...) of everything the modules link,
  # including PRIVATE links, which a static library still needs at link time.
  set(namespaces "")
  set(boost_components "")
  foreach(t IN LISTS modules ITEMS reckon_slicot)
    get_target_property(links ${t} LINK_LIBRARIES)
    get_target_property(ilinks ${t} INTERFACE_LINK_LIBRARIES)
    string(REGEX MATCHALL "[A-Za-z0-9_]+::[A-Za-z0-9_]+" names "${links};${ilinks}")
    foreach(n IN LISTS names)
      string(REGEX REPLACE "::.*" "" ns ${n})
      string(REGEX REPLACE ".*::" "" component ${n})
      if(ns STREQUAL "reckon")
        continue()
      endif()
      list(APPEND namespaces ${ns})
      if(ns STREQUAL "Boost" AND NOT component STREQUAL "headers" AND NOT component STREQUAL "boost")
        list(APPEND boost_components ${component})
      endif()
    endforeach()
  endforeach()
  list(REMOVE_DUPLICATES namespaces)
  list(SORT namespaces)
  set(RECKON_FIND_DEPENDENCIES "")
  foreach(ns IN LISTS namespaces)
    if(NOT DEFINED _reckon_find_${ns})
      message(WARNING "reckon package: a module links ${ns}:: targets, but cmake/reckon_package.cmake does not say how a consumer finds them; the installed reckonConfig.cmake will not find them")
      continue()
    endif()
    set(line "${_reckon_find_${ns}}")
    if(ns STREQUAL "Boost" AND boost_components)
      list(REMOVE_DUPLICATES boost_components)
      string(REPLACE ";" " " comps "${boost_components}")
      set(line "find_dependency(Boost 1.74 COMPONENTS ${comps})")
    endif()
    string(APPEND RECKON_FIND_DEPENDENCIES "${line}\n")
  endforeach()

  install(TARGETS reckon_slicot EXPORT reckonTargets)
  install(EXPORT reckonTargets NAMESPACE reckon:: DESTINATION ${RECKON_INSTALL_CMAKEDIR})
  configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/reckonConfig.cmake.in
    ${PROJECT_BINARY_DIR}/reckonConfig.cmake
    INSTALL_DESTINATION ${RECKON_INSTALL_CMAKEDIR}
    PATH_VARS RECKON_INSTALL_INCLUDEDIR RECKON_INSTALL_DATADIR RECKON_INSTALL_CMAKEDIR)
  # 0.x: a minor version may change the interface.
  write_basic_package_version_file(${PROJECT_BINARY_DIR}/reckonConfigVersion.cmake
    COMPATIBILITY SameMinorVersion)
  install(FILES ${PROJECT_BINARY_DIR}/reckonConfig.cmake ${PROJECT_BINARY_DIR}/reckonConfigVersion.cmake
    ${PROJECT_SOURCE_DIR}/cmake/FindSLICOT.cmake ${PROJECT_SOURCE_DIR}/cmake/installed_data_dir.cc
    DESTINATION ${RECKON_INSTALL_CMAKEDIR})
  install(DIRECTORY ${PROJECT_SOURCE_DIR}/data/ DESTINATION ${RECKON_INSTALL_DATADIR})
  foreach(app reckon reckon-uav reckon-station)
    if(TARGET ${app})
      install(TARGETS ${app} RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
    endif()
  endforeach()
endfunction()
