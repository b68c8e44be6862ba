# link, in two libraries (DESIGN.md):
#   reckon_link_core  no sockets: MAVLink v2 codec, time stamps, latency
#                     estimation, link monitor, telemetry receiver, horizon
#                     tracker, delay profiles, link emulation. sim uses it.
#   reckon_link_udp   POSIX UDP sockets and the relay.
# Only the standard library: the fuzzer (tests/link_fuzz) builds the codec
# sources alone with clang.
reckon_module(link_core
  SOURCES crc.cc messages.cc typed_messages.cc frame.cc clock.cc clock_sync.cc latency.cc link_monitor.cc horizon_tracker.cc
          delay_profile.cc link_emulator.cc
  DEPS reckon_common)
reckon_module(link_udp SOURCES udp.cc relay.cc DEPS reckon_link_core)
# The whole module, for programs that use both halves.
add_library(reckon_link INTERFACE)
target_link_libraries(reckon_link INTERFACE reckon_link_core reckon_link_udp)
add_library(reckon::link ALIAS reckon_link)
set_target_properties(reckon_link PROPERTIES EXPORT_NAME link)
install(TARGETS reckon_link EXPORT reckonTargets)
add_subdirectory(test)
