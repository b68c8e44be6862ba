# hud_render_test draws under an X display (.ci/run starts Xvfb); without
# one it skips, unless RECKON_REQUIRE_DISPLAY=1 (CI) makes that a failure.
reckon_test(station_test
  SOURCES hud_geometry_test.cc hud_render_test.cc stick_test.cc
          frame_delay_buffer_test.cc video_source_test.cc video_render_test.cc rating_scales_test.cc
          conductor_text_test.cc conductor_panel_test.cc station_recording_test.cc inprocess_flight_test.cc
          rating_handover_test.cc
  DEPS reckon_station)
# Where the render tests leave their PNGs (docs/station.md shows them).
target_compile_definitions(station_test PRIVATE RECKON_STATION_SCREENSHOT_DIR="${CMAKE_CURRENT_BINARY_DIR}")
