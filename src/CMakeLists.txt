# One folder per module (DESIGN.md). A module is added here once it has code.
add_subdirectory(common)
add_subdirectory(lti)
add_subdirectory(airframe)
foreach(m hq compensate sim link record stats plot station)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${m}/CMakeLists.txt)
    add_subdirectory(${m})
  endif()
endforeach()
