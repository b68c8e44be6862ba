# Benchmarks (Google Benchmark); results are recorded in docs/performance.md.
# Speed is measured here, never asserted in a unit test.
add_executable(bench_lti bench_lti.cc)
target_link_libraries(bench_lti PRIVATE reckon_lti benchmark::benchmark)
reckon_warnings(bench_lti)

add_executable(bench_link bench_link.cc)
target_link_libraries(bench_link PRIVATE reckon_link benchmark::benchmark)
reckon_warnings(bench_link)
if(TARGET reckon_sim)
  add_executable(bench_sim bench_sim.cc)
  target_link_libraries(bench_sim PRIVATE reckon_sim reckon_compensate benchmark::benchmark)
  reckon_warnings(bench_sim)
endif()
if(TARGET reckon_record)
  add_executable(bench_record bench_record.cc)
  target_link_libraries(bench_record PRIVATE reckon_record benchmark::benchmark)
  reckon_warnings(bench_record)
endif()
