# Tests of the command-line contracts and oracle comparisons live here;
# unit tests sit beside their module in src/<module>/test.

# GNU Octave's control package as an independent oracle (run live, not
# checked-in numbers): see tests/octave/oracle.m.
find_program(OCTAVE_EXECUTABLE octave-cli octave)
if(OCTAVE_EXECUTABLE)
  add_test(NAME octave_oracle
    COMMAND ${OCTAVE_EXECUTABLE} --no-gui -q ${CMAKE_CURRENT_SOURCE_DIR}/octave/oracle.m
            $<TARGET_FILE:reckon> ${CMAKE_CURRENT_BINARY_DIR}/octave_work)
  set_tests_properties(octave_oracle PROPERTIES TIMEOUT 600)
  # reckon hq bandwidth against Octave's exact-delay frequency response.
  add_test(NAME hq_octave_oracle
    COMMAND ${OCTAVE_EXECUTABLE} --no-gui -q ${CMAKE_CURRENT_SOURCE_DIR}/octave/hq_oracle.m
            $<TARGET_FILE:reckon> ${CMAKE_CURRENT_BINARY_DIR}/hq_octave_work)
  set_tests_properties(hq_octave_oracle PROPERTIES TIMEOUT 900)
  # Neal-Smith's closed-loop damping against the exact closed-loop pole
  # found in Octave (Pade-14 roots refined by Newton on 1 + L(s)).
  add_test(NAME neal_smith_damping_oracle
    COMMAND ${OCTAVE_EXECUTABLE} --no-gui -q ${CMAKE_CURRENT_SOURCE_DIR}/octave/neal_smith_damping_oracle.m
            $<TARGET_FILE:reckon>)
  set_tests_properties(neal_smith_damping_oracle PROPERTIES TIMEOUT 300)
  # reckon identify loes against fminsearch on Octave's own frequency response.
  add_test(NAME loes_octave_oracle
    COMMAND ${OCTAVE_EXECUTABLE} --no-gui -q ${CMAKE_CURRENT_SOURCE_DIR}/octave/loes_oracle.m $<TARGET_FILE:reckon>)
  set_tests_properties(loes_octave_oracle PROPERTIES TIMEOUT 600)
else()
  message(WARNING "octave not found: the Octave oracle test is not registered (scripts/setup.sh installs it)")
endif()

find_package(Python3 REQUIRED COMPONENTS Interpreter)
add_test(NAME cli_contracts COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/cli/cli_contracts.py $<TARGET_FILE:reckon> ${RECKON_DATA_DIR})
set_tests_properties(cli_contracts PROPERTIES TIMEOUT 300)
# Issue 16: the held-out classes of bad input (one example each, in bounded
# time, exit 2 or 3, one short error line, no nan/inf), and a property-based
# fuzz of every leaf command's options for a bounded 45 s, with a fixed seed in
# CI so a run is repeatable (run it by hand without --seed to explore).
add_test(NAME cli_hostile_inputs COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/hostile/hostile_inputs.py $<TARGET_FILE:reckon>
         WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
set_tests_properties(cli_hostile_inputs PROPERTIES TIMEOUT 600)
add_test(NAME cli_fuzz COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/hostile/cli_fuzz.py $<TARGET_FILE:reckon> --seconds 45 --seed 20261217
         WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
set_tests_properties(cli_fuzz PROPERTIES TIMEOUT 300)
add_test(NAME link_flood COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/hostile/link_flood.py $<TARGET_FILE:reckon> $<TARGET_FILE:reckon-uav>)
set_tests_properties(link_flood PROPERTIES TIMEOUT 120)
# simulate / sweep [merge] / reproduce sim (issue 5).
add_test(NAME sim_contracts COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/cli/sim_contracts.py $<TARGET_FILE:reckon> ${RECKON_DATA_DIR})
set_tests_properties(sim_contracts PROPERTIES TIMEOUT 300)
# An experiment's [input] (doublet / 3-2-1-1) -> simulate --csv -> identify derivatives (issue 18 item 2).
add_test(NAME identification_input_contracts COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/cli/identification_input_contracts.py $<TARGET_FILE:reckon> ${PROJECT_SOURCE_DIR}/examples)
set_tests_properties(identification_input_contracts PROPERTIES TIMEOUT 120)
# reckon identify loes|derivatives|fly (issue 18).
add_test(NAME identify_contracts COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/cli/identify_contracts.py $<TARGET_FILE:reckon> ${RECKON_DATA_DIR})
set_tests_properties(identify_contracts PROPERTIES TIMEOUT 300)

# The hq -> sim pilot bridge (OCM covariance, Neal-Smith pilot).
add_subdirectory(sim_pilots)

# reckon design ... and the hq --compensator specs (issue 4).
add_test(NAME cli_design_contracts COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/cli/design_contracts.py $<TARGET_FILE:reckon> ${RECKON_DATA_DIR})
set_tests_properties(cli_design_contracts PROPERTIES TIMEOUT 900)

# hq criteria of compensated loops (thesis Figures 3.46-3.55): links hq and
# compensate, which may not include each other, so it lives here.
reckon_test(compensated_hq_test
  SOURCES compensated_hq_test.cc
  DEPS reckon_hq reckon_compensate reckon_airframe)
# reckon reproduce link (issue 7 item 8): keys, values, bad inputs.
add_test(NAME cli_link_contracts COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/cli/link_contracts.py $<TARGET_FILE:reckon>)
set_tests_properties(cli_link_contracts PROPERTIES TIMEOUT 600)
# The OCM pilot on compensated loops (pilot views of every compensator).
reckon_test(compensated_ocm_test
  SOURCES compensated_ocm_test.cc
  DEPS reckon_hq reckon_compensate reckon_airframe)

# The allocation guard (tests/support) and the no-allocation tests it
# serves: every compensator's discrete step here, Simulation::run in
# src/sim/test/alloc_test.cc (linked from here so sim's CMakeLists stays
# its module's own).
add_subdirectory(support)
reckon_test(compensator_step_alloc_test
  SOURCES alloc/compensator_step_alloc_test.cc
  DEPS reckon_compensate reckon_airframe reckon_alloc_guard)
if(TARGET sim_alloc_test)
  target_link_libraries(sim_alloc_test PRIVATE reckon_alloc_guard)
endif()

# The installed package (issue 12 item 8): cmake --install into a fresh
# prefix, a consumer project with find_package(reckon), its Bandwidth of
# the utility UAV against `reckon hq bandwidth --json`.
add_test(NAME install_consumer
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/install/check_install.py
          ${CMAKE_COMMAND} ${PROJECT_BINARY_DIR} ${CMAKE_CURRENT_BINARY_DIR}/install_work
          ${CMAKE_CURRENT_SOURCE_DIR}/install/consumer $<TARGET_FILE:reckon> ${PROJECT_SOURCE_DIR}
          ${CMAKE_CXX_COMPILER})
set_tests_properties(install_consumer PROPERTIES TIMEOUT 900)
# reckon record list|export|check and reckon stats --db (issues 13 and 14) on
# a session written by SessionRecorder and one left by a SIGKILL.
add_test(NAME cli_record_contracts
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/cli/record_contracts.py $<TARGET_FILE:reckon>
          $<TARGET_FILE:record_session_fixture> $<TARGET_FILE:record_crash_child>)
set_tests_properties(cli_record_contracts PROPERTIES TIMEOUT 300)

# reckon-station end to end (issue 13): headless against reckon simulate, the
# session database (resume, kill -9), reckon-uav over UDP with TIMESYNC and
# relays, a silent link, garbage on the port, bad input.
if(TARGET reckon-station)
  add_test(NAME station_contracts
    COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/station/station_contracts.py
            $<TARGET_FILE:reckon-station> $<TARGET_FILE:reckon> $<TARGET_FILE:reckon-uav>)
  # The windowed tests share one X display and find their windows by name
  # (xdotool), so they must not run at the same time (RESOURCE_LOCK).
  set_tests_properties(station_contracts PROPERTIES TIMEOUT 600 ENVIRONMENT "RECKON_DATA_DIR=${RECKON_DATA_DIR}"
                       RESOURCE_LOCK x_display_windows)
  # Issue 14: session files flown headless, kill -9 and resume, export, stats.
  add_test(NAME session_contracts
    COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/station/session_contracts.py
            $<TARGET_FILE:reckon-station> $<TARGET_FILE:reckon> ${PROJECT_SOURCE_DIR}/examples/sessions)
  set_tests_properties(session_contracts PROPERTIES TIMEOUT 900 ENVIRONMENT "RECKON_DATA_DIR=${RECKON_DATA_DIR}")
  # Issue 18 item 1: identify derivatives --db on a pass a headless station wrote.
  add_test(NAME identify_from_session
    COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/station/identify_from_session.py
            $<TARGET_FILE:reckon-station> $<TARGET_FILE:reckon> ${RECKON_DATA_DIR})
  set_tests_properties(identify_from_session PROPERTIES TIMEOUT 300 ENVIRONMENT "RECKON_DATA_DIR=${RECKON_DATA_DIR}")
  # Issue 18 item 2: a session's identification points flown headless, against reckon simulate.
  add_test(NAME identification_point_contracts
    COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/station/identification_point_contracts.py
            $<TARGET_FILE:reckon-station> $<TARGET_FILE:reckon> ${PROJECT_SOURCE_DIR}/examples)
  set_tests_properties(identification_point_contracts PROPERTIES TIMEOUT 300 ENVIRONMENT "RECKON_DATA_DIR=${RECKON_DATA_DIR}")
  # The rating dialog (issue 14 item 3) in real windows, answered with real
  # X key events (xdotool); skipped (77) without a display or xdotool.
  add_test(NAME station_rating_contracts
    COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/station/rating_contracts.py
            $<TARGET_FILE:reckon-station>)
  set_tests_properties(station_rating_contracts PROPERTIES TIMEOUT 300 SKIP_RETURN_CODE 77
                       ENVIRONMENT "RECKON_DATA_DIR=${RECKON_DATA_DIR}" RESOURCE_LOCK x_display_windows)
endif()

# examples/slurm on a one-node Slurm cluster the test starts and stops
# itself (issue 17 item 3): the merged shards of a job array equal the
# unsharded sweep byte for byte. Skipped (77) when not root or without
# slurm-wlm and munge, unless RECKON_REQUIRE_SLURM=1 (.ci/run sets it).
add_test(NAME slurm_array
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/slurm/slurm_array.py
          $<TARGET_FILE:reckon> ${PROJECT_SOURCE_DIR})
set_tests_properties(slurm_array PROPERTIES TIMEOUT 200 SKIP_RETURN_CODE 77)
# reckon study (issue 17): the report and its numbers against the individual
# commands, shards, bad input; the report in headless Chromium (skipped, 77,
# without it).
add_test(NAME study_contracts COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/study/study_contracts.py
         $<TARGET_FILE:reckon> ${CMAKE_CURRENT_BINARY_DIR}/study_work)
set_tests_properties(study_contracts PROPERTIES TIMEOUT 900)
add_test(NAME study_browser COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/study/study_browser.py
         $<TARGET_FILE:reckon> ${CMAKE_CURRENT_BINARY_DIR}/study_browser_work)
set_tests_properties(study_browser PROPERTIES TIMEOUT 600 SKIP_RETURN_CODE 77)
add_test(NAME plot_contracts COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/study/plot_contracts.py
         $<TARGET_FILE:reckon> ${CMAKE_CURRENT_BINARY_DIR}/plot_work ${CMAKE_SOURCE_DIR}/src/sim/examples)
set_tests_properties(plot_contracts PROPERTIES TIMEOUT 300)
# reckon reproduce all (issue 17 item 4): both files, the HTML self-contained,
# every row's numbers equal to reproduce hq|sim|stats --json, verdicts by the
# rule, the summary counts, bad --out; and the report in headless Chromium
# (the study browser harness: skipped, 77, without chromium).
add_test(NAME reproduce_all_contracts COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/study/reproduce_contracts.py
         $<TARGET_FILE:reckon> ${CMAKE_CURRENT_BINARY_DIR}/reproduce_all_work)
set_tests_properties(reproduce_all_contracts PROPERTIES TIMEOUT 300)
add_test(NAME reproduce_all_browser COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/study/reproduce_browser.py
         $<TARGET_FILE:reckon> ${CMAKE_CURRENT_BINARY_DIR}/reproduce_browser_work)
set_tests_properties(reproduce_all_browser PROPERTIES TIMEOUT 300 SKIP_RETURN_CODE 77)
