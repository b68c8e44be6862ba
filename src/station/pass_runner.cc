#include "station/pass_runner.h"

#include <cmath>
#include <exception>
#include <thread>

namespace reckon::station {

std::unique_ptr<StickInput> make_person_stick(const StationOptions& o, std::vector<std::string>& warnings) {
  if (!o.pilot.empty()) return nullptr;
  StickOptions so;
  if (!o.stick_calibration.empty()) so.calibration_path = o.stick_calibration;
  auto stick = std::make_unique<StickInput>(so);
  if (!stick->device_connected()) warnings.push_back("stick: " + stick->status());
  return stick;
}

std::unique_ptr<PilotDisplay> make_pilot_display(const StationOptions& o, const sim::Experiment& e,
                                                 const StickInput* stick, StationRecording* recording) {
  if (o.headless) return nullptr;
  const int display_hz = e.config.rates.display_hz;
  PilotDisplayOptions d;
  d.window.width_px = o.width_px;
  d.window.height_px = o.height_px;
  d.window.visible = true;
  d.window.title = "reckon station";
  d.video = o.video;
  d.frame_s = 1.0 / display_hz;
  // The video goes through the same N frames as the data (Appendix C.4.1).
  d.delay_frames = static_cast<int>(std::lround(e.config.delays.additional_effective_s(display_hz) * display_hz));
  d.conductor_panel = o.conductor_panel;
  d.panel.display = o.conductor_display;
  d.configuration = conductor_configuration(o, e);
  if (stick) {
    d.stick_source = std::string(to_string(stick->source()));
    d.stick_device = stick->device_name();
    d.stick_status = stick->status();
  } else {
    d.stick_source = "pilot model (" + o.pilot + ")";
  }
  return std::make_unique<PilotDisplay>(d, recording);
}

PassSummary in_process_pass_summary(const InProcessPassResult& r, double planned_delay_s, double downlink_s) {
  constexpr double kDeg = 180.0 / M_PI;
  const sim::RunMetrics& m = r.run.metrics;
  PassSummary ps;
  ps.rmste_deg = m.rmste_rad * kDeg;
  ps.rmsde_deg = m.rmsde_rad * kDeg;
  ps.percent_desired = m.pct_desired;
  ps.percent_adequate = m.pct_adequate;
  ps.pio = m.pio;
  ps.diverged = m.diverged;
  ps.frames = r.frames;
  ps.missed_frames = r.late_frames;
  ps.planned_delay_s = planned_delay_s;
  ps.achieved_delay_s = r.achieved_delay_s;
  ps.measured_latency_s = downlink_s;
  ps.link_lost_s = r.link_lost_s;
  return ps;
}

void record_pass_end(StationRecording& recording, const PassSummary& ps) {
  if (!ps.completed) recording.note("aborted", "the pass was stopped before its end");
  record::PassMetrics m;
  m.achieved_delay_s = ps.achieved_delay_s;
  m.rmste_deg = ps.rmste_deg;
  m.rmsde_deg = ps.rmsde_deg;
  m.percent_desired = ps.percent_desired;
  m.percent_adequate = ps.percent_adequate;
  recording.finish_pass(m);
}

void run_passes(const StationOptions& o, PilotDisplay* display, FramePipe& pipe, StationControls& controls,
                const std::function<void()>& fly, const LastFrame& last, StationSummary& sum) {
  if (display) {
    sum.gl_renderer = display->gl_renderer();
    std::exception_ptr failure;
    std::thread loop([&] {
      try {
        fly();
      } catch (...) {
        failure = std::current_exception();
        controls.stop = true;
      }
      pipe.close();
    });
    try {
      display->run(pipe, controls);
    } catch (...) {
      controls.stop = true;
      loop.join();
      throw;
    }
    loop.join();
    if (failure) std::rethrow_exception(failure);
    for (std::size_t k = 0; k < sum.passes.size(); ++k) sum.passes[k].missed_frames += display->missed(static_cast<int>(k) + 1);
    sum.render_us = display->render_us().summary();
    sum.stick_to_display_ms = display->stick_to_display_ms().summary();
    if (!o.screenshot.empty()) display->screenshot(o.screenshot);
    if (!o.panel_screenshot.empty()) display->panel_screenshot(o.panel_screenshot);
  } else {
    fly();
    if (!o.screenshot.empty() && last.any) {
      PilotDisplayOptions d;
      d.window.width_px = o.width_px;
      d.window.height_px = o.height_px;
      d.window.visible = false;
      d.conductor_panel = false;
      PilotDisplay offscreen(d, nullptr);
      TimingSeries one;
      one.add(offscreen.draw(last.frame) * 1e6);
      sum.render_us = one.summary();
      offscreen.screenshot(o.screenshot);
      sum.gl_renderer = offscreen.gl_renderer();
    }
  }
  if (!o.screenshot.empty() && (display || last.any)) sum.screenshot = o.screenshot;
}

}  // namespace reckon::station
