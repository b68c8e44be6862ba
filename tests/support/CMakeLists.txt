# Test support: the allocation guard (alloc_guard.h). An object library, so
# its malloc/operator new replacements are always linked into the test
# executable (an archive member would be pulled only when referenced).
add_library(reckon_alloc_guard OBJECT alloc_guard.cc)
target_include_directories(reckon_alloc_guard PUBLIC ${PROJECT_SOURCE_DIR}/tests)
reckon_warnings(reckon_alloc_guard)

reckon_test(alloc_guard_test
  SOURCES alloc_guard_test.cc
  DEPS reckon_alloc_guard Eigen3::Eigen Threads::Threads)
