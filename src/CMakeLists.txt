# One folder per module (DESIGN.md). A module is added here once it has code.
# RECKON_SKIP_MODULES (a ;-list) leaves some out, for working on one module
# while another is half-written in the same tree.
set(RECKON_SKIP_MODULES "" CACHE STRING "Optional modules not to build")
add_subdirectory(common)
add_subdirectory(lti)
foreach(m airframe hq compensate sim link record stats plot studies conduct station identify)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${m}/CMakeLists.txt AND NOT m IN_LIST RECKON_SKIP_MODULES)
    add_subdirectory(${m})
  endif()
endforeach()
