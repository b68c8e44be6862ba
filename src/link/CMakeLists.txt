# MAVLink v2 codec, UDP transport, time stamps and latency, link emulation.
# Only the standard library and POSIX sockets: the fuzzer (tests/link_fuzz)
# builds the codec sources alone with clang.
reckon_module(link
  SOURCES crc.cc messages.cc typed_messages.cc frame.cc clock.cc udp.cc latency.cc
          link_monitor.cc delay_profile.cc link_emulator.cc relay.cc
  DEPS reckon_common)
add_subdirectory(test)
