reckon_test(link_test
  SOURCES codec_test.cc transport_test.cc emulation_test.cc receiver_test.cc clock_sync_test.cc
  DEPS reckon_link_core reckon_link_udp)
# codec_test checks TIMESYNC frames against an independent Python encoder.
if(TARGET link_test)
  find_package(Python3 REQUIRED COMPONENTS Interpreter)
  target_compile_definitions(link_test PRIVATE RECKON_PYTHON="${Python3_EXECUTABLE}"
                             RECKON_TIMESYNC_SCRIPT="${CMAKE_CURRENT_SOURCE_DIR}/timesync_frame.py")
endif()

# Independent check against node-mavlink over loopback UDP (tests/link_node):
# installs the pinned package into the build folder with npm ci when needed.
find_program(RECKON_NODE node)
find_program(RECKON_NPM npm)
if(RECKON_BUILD_TESTS AND RECKON_NODE AND RECKON_NPM)
  add_test(NAME link.node_mavlink
    COMMAND bash ${PROJECT_SOURCE_DIR}/tests/link_node/run.sh ${CMAKE_BINARY_DIR}/link_node
            $<TARGET_FILE:reckon> $<TARGET_FILE:reckon-uav>)
  set_tests_properties(link.node_mavlink PROPERTIES TIMEOUT 300)
else()
  message(WARNING "node/npm not found: the node-mavlink check (link.node_mavlink) is not registered")
endif()

# libFuzzer + ASan/UBSan on the frame parser for a bounded 30 s (tests/link_fuzz,
# built with clang as its own small project).
find_program(RECKON_CLANGXX NAMES clang++-14 clang++)
if(RECKON_BUILD_TESTS AND RECKON_CLANGXX)
  add_test(NAME link.fuzz_frame
    COMMAND bash ${PROJECT_SOURCE_DIR}/tests/link_fuzz/run.sh ${CMAKE_BINARY_DIR}/link_fuzz 30)
  set_tests_properties(link.fuzz_frame PROPERTIES TIMEOUT 300)
else()
  message(WARNING "clang++ not found: the frame-parser fuzzer (link.fuzz_frame) is not registered")
endif()
