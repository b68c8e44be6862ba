# SLICOT is a Fortran library without a CMake package (Debian's
# libslicot-dev). Defines SLICOT::SLICOT, which brings LAPACK, BLAS and the
# gfortran runtime its symbols need. Used by the build and installed beside
# reckonConfig.cmake for consumers.
find_library(SLICOT_LIBRARY slicot)
if(NOT TARGET LAPACK::LAPACK)
  find_package(LAPACK QUIET)
endif()
include(FindPackageHandleStandardArgs)
find_package_handle_standard_args(SLICOT REQUIRED_VARS SLICOT_LIBRARY)
if(SLICOT_FOUND AND NOT TARGET LAPACK::LAPACK)
  set(SLICOT_FOUND FALSE)
  if(SLICOT_FIND_REQUIRED)
    message(FATAL_ERROR "SLICOT needs LAPACK, which was not found")
  endif()
endif()
if(SLICOT_FOUND AND NOT TARGET SLICOT::SLICOT)
  add_library(SLICOT::SLICOT UNKNOWN IMPORTED)
  set_target_properties(SLICOT::SLICOT PROPERTIES
    IMPORTED_LOCATION "${SLICOT_LIBRARY}"
    INTERFACE_LINK_LIBRARIES "LAPACK::LAPACK;gfortran")
endif()
mark_as_advanced(SLICOT_LIBRARY)
