# The ground station (issue 13): the pilot's HUD (SDL2 window, OpenGL 3.3,
# Dear ImGui from Debian's libimgui-dev, PNG through stb), the stick (SDL's
# game-controller and joystick APIs), the conductor's panel (a second window)
# and the event routing, the video, and the real-time loop that drives sim's
# objects (in process) or a MAVLink vehicle over UDP.
find_package(PkgConfig REQUIRED)
# imgui's .pc requires stb (stb_rectpack/stb_truetype); stb also writes PNGs.
pkg_check_modules(RECKON_STATION_UI REQUIRED IMPORTED_TARGET imgui sdl2 stb)
find_package(OpenGL REQUIRED)
# The out-front video (Appendix C.4.1): any GStreamer source through appsink.
pkg_check_modules(RECKON_STATION_VIDEO REQUIRED IMPORTED_TARGET gstreamer-1.0 gstreamer-app-1.0 gstreamer-video-1.0)

reckon_module(station
  SOURCES hud_state.cc hud_geometry.cc hud_draw.cc gl_window.cc hud_renderer.cc image.cc
          conductor_text.cc conductor_panel.cc event_pump.cc
          stick_calibration.cc fallback_stick.cc stick_input.cc video_source.cc
          station_options.cc station_experiment.cc station_recording.cc inprocess_flight.cc
          pilot_display.cc remote_flight.cc station_run.cc stick_calibration_procedure.cc
          rating_scales.cc rating_dialog.cc pass_runner.cc session_conduct.cc
          rating_handover.cc rating_conversation.cc dialog_rater.cc card_draw.cc pass_verdict.cc
  DEPS reckon_common reckon_sim reckon_studies reckon_conduct reckon_record reckon_link reckon_compensate
       PkgConfig::RECKON_STATION_UI PkgConfig::RECKON_STATION_VIDEO OpenGL::GL nlohmann_json::nlohmann_json Threads::Threads)
add_subdirectory(test)
