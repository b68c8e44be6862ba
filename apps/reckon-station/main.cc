// reckon-station: the predictive-display ground station (issue 13). Parses
// the flags into station::StationOptions, flies (station/station_run.h) and
// prints the summary.
#include <CLI/CLI.hpp>

#include <cmath>
#include <iostream>

#include "common/error.h"
#include "common/error_line.h"
#include "common/number.h"
#include "common/option_checks.h"
#include "lti/blas_threads.h"
#include "record/record_error.h"
#include "station/hud_renderer.h"
#include "station/station_run.h"
#include "station/stick_calibration_procedure.h"
#include "station/video_source.h"

namespace {

using namespace reckon;

struct Args {
  station::StationOptions o;
  std::string port = "14550", telemetry_hz = "130", delay = "0", sigma_w = "0", duration = "0", seed = "1",
              passes = "1", rate = "30", stick_hz = "120", pilot_number = "1", pilot_hours = "0", test_point = "0",
              width = "1024", height = "768", conductor_display = "0", rp = "0";
  bool json = false, calibrate = false, aircraft_given = false;
};

// --calibrate-stick: the three stops, each confirmed with Enter on the console.
int calibrate(const Args& a) {
  station::StickOptions so;
  if (!a.o.stick_calibration.empty()) so.calibration_path = a.o.stick_calibration;
  station::StickInput stick(so);
  std::cout << "stick: " << stick.status() << "\n";
  const station::StickCalibration c = station::calibrate_stick(stick, [](const std::string& prompt) {
    std::cout << prompt << ", then press Enter" << std::flush;
    std::string line;
    if (!std::getline(std::cin, line)) throw InputError("stdin", "(closed)", "the calibration needs Enter at each stop");
  });
  std::cout << "calibrated " << stick.device_name() << " (" << stick.device_guid() << "): centre " << c.centre_counts
            << ", aft " << c.aft_counts << ", forward " << c.forward_counts << " counts, dead zone " << c.dead_zone
            << "; saved in " << so.calibration_path << "\n";
  return 0;
}

int whole(const std::string& flag, const std::string& text) {
  const double v = parse_number(flag, text);
  if (v != std::floor(v) || std::fabs(v) > 1e9) throw InputError(flag, text, "must be a whole number");
  return static_cast<int>(v);
}

void print_text(const station::StationSummary& s) {
  if (s.session_report.is_null())
    std::cout << "reckon-station: " << s.source << ", task " << s.task << ", compensator " << s.compensator
              << ", added delay " << s.planned_delay_s << " s, " << s.display_hz << " Hz display"
              << (s.realtime ? ", real time" : "") << "\n";
  else
    std::cout << "reckon-station: " << s.source << ", " << s.display_hz << " Hz display" << (s.realtime ? ", real time" : "")
              << " (each pass's point is on stderr as it is flown)\n";
  for (std::size_t k = 0; k < s.passes.size(); ++k) {
    const auto& p = s.passes[k];
    std::cout << "  pass " << k + 1 << (p.completed ? "" : " (aborted)") << ": RMSTE " << p.rmste_deg << " deg, RMSDE "
              << p.rmsde_deg << " deg, desired " << p.percent_desired << " %, adequate " << p.percent_adequate
              << " %, frames " << p.frames << " (missed " << p.missed_frames << "), achieved delay " << p.achieved_delay_s
              << " s, link lost " << p.link_lost_s << " s\n";
  }
  if (s.estimator_us.n) std::cout << "  estimator+predictor: median " << s.estimator_us.median << " us, max " << s.estimator_us.max << " us\n";
  if (s.render_us.n) std::cout << "  render: median " << s.render_us.median << " us, max " << s.render_us.max << " us\n";
  if (s.stick_to_display_ms.n)
    std::cout << "  stick to display: median " << s.stick_to_display_ms.median << " ms, max " << s.stick_to_display_ms.max << " ms\n";
  if (!s.session_report.is_null()) {
    const auto& r = s.session_report;
    std::cout << "  session: " << r["passes_flown_now"].get<int>() << " passes flown now; "
              << (r["complete"].get<bool>() ? "complete" : "not complete (run again to go on)") << "\n";
    for (const auto& b : r["build_up"]) {
      std::cout << "  build-up, objective " << b["objective"].get<int>() << " (" << b["compensator"].get<std::string>()
                << "): ";
      for (const auto& p : b["pilots"])
        std::cout << "RP" << p["rp"].get<int>() << " "
                  << (p["tau_d_max_ms"].is_null() ? std::string(p["finished"].get<bool>() ? "not reached" : "unfinished")
                                                  : format_number(p["tau_d_max_ms"].get<double>()) + " ms")
                  << "  ";
      std::cout << "-> tau_d,max "
                << (b["tau_d_max_ms"].is_null() ? std::string("not found")
                                                : format_number(b["tau_d_max_ms"].get<double>()) + " ms")
                << " (" << b["pilots_reached"].get<int>() << " pilots reached PIOR >= the limit, "
                << b["pilots_needed"].get<int>() << " needed)";
      if (b.contains("ratio_to_first")) std::cout << ", " << format_number(b["ratio_to_first"].get<double>()) << " x the first";
      std::cout << "\n";
    }
  }
  if (!s.db.empty()) std::cout << "  recorded in " << s.db << "\n";
  if (!s.screenshot.empty()) std::cout << "  screenshot " << s.screenshot << "\n";
  for (const auto& w : s.warnings) std::cout << "  warning: " << w << "\n";
}

int run(Args& a) {
  if (a.calibrate) return calibrate(a);
  station::StationOptions& o = a.o;
  o.port = whole("--port", a.port);
  o.telemetry_hz = parse_number("--telemetry-hz", a.telemetry_hz);
  o.delay_s = parse_number("--delay", a.delay);
  o.sigma_w_ft_s = parse_number("--sigma-w", a.sigma_w);
  o.duration_s = parse_number("--duration", a.duration);
  const double seed = parse_number("--seed", a.seed);
  if (seed < 0 || seed != std::floor(seed) || seed > 9e15) throw InputError("--seed", a.seed, "must be a whole number >= 0");
  o.seed = static_cast<std::uint64_t>(seed);
  o.passes = whole("--passes", a.passes);
  o.display_hz = whole("--rate", a.rate);
  o.stick_hz = whole("--stick-hz", a.stick_hz);
  o.pilot_number = whole("--pilot-number", a.pilot_number);
  o.pilot_experience_hours = parse_number("--pilot-hours", a.pilot_hours);
  o.test_point = whole("--test-point", a.test_point);
  o.width_px = whole("--width", a.width);
  o.height_px = whole("--height", a.height);
  o.conductor_display = whole("--conductor-display", a.conductor_display);
  o.session_pilot = whole("--rp", a.rp);
  if (!o.session.empty() && a.aircraft_given) o.session_aircraft = o.aircraft;
  station::install_interrupt_handlers();
  const station::StationSummary s = station::run_station(o);
  if (a.json) std::cout << station::summary_json(s).dump(1) << std::endl;
  else print_text(s);
  for (const auto& w : s.warnings) std::cerr << "reckon-station: warning: " << w << "\n";
  if (!o.uav.empty() && s.telemetry_received == 0) {
    std::cerr << "reckon-station: error: --uav = " << o.uav << ": the vehicle never sent telemetry to port " << o.port << "\n";
    return 4;
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  reckon::lti::use_single_threaded_blas();
  CLI::App app{"reckon-station: the predictive-display ground station (HUD, stick, delayed link, recording)"};
  Args a;
  station::StationOptions& o = a.o;
  auto* aircraft_opt = app.add_option("--aircraft", o.aircraft, "catalogue aircraft flown in process, and the predictor's model with --uav (utility-uav)");
  app.add_option("--model", o.model_file, "an aircraft TOML flown in process");
  app.add_option("--experiment", o.experiment_file, "a `reckon simulate` experiment TOML flown in process (its task, delay, pilot, compensator)");
  app.add_option("--uav", o.uav, "HOST:PORT of a MAVLink vehicle (reckon-uav): MANUAL_CONTROL goes there");
  app.add_option("--port", a.port, "UDP port telemetry is received on with --uav (14550)");
  app.add_option("--telemetry-hz", a.telemetry_hz, "the vehicle's telemetry rate, the estimator's step (130)");
  app.add_option("--pilot", o.pilot, "a pilot model flies: neal-smith | crossover | ocm (default: a person at the stick)");
  app.add_option("--input", o.input,
                 "fly an identification input open loop, no pilot: doublet|3211:amplitude_deg=A[,pulse_s=W][,start_s=S]");
  app.add_option("--task", o.task, "1A | 1B | 2A | 2B: the MIL-STD-1797A discrete tracking task (1A)");
  app.add_option("--delay", a.delay, "added delay, s, as whole display frames on top of the baseline (0)");
  app.add_option("--compensator", o.compensator, "compensator spec (e.g. kalman, predictor:washout=2); default none");
  app.add_option("--sigma-w", a.sigma_w, "eq. 5.1 turbulence sigma_w, ft/s (0: none)");
  app.add_option("--duration", a.duration, "pass length, s (default: the task's)");
  app.add_option("--seed", a.seed, "random seed (1); pass k flies `reckon simulate`'s run k-1");
  app.add_option("--passes", a.passes, "passes to fly (1)");
  app.add_option("--rate", a.rate, "display rate, Hz (30)");
  app.add_option("--stick-hz", a.stick_hz, "stick rate, Hz (120)");
  app.add_flag("--headless", o.headless, "no window: a --pilot model flies, faster than real time unless --realtime");
  app.add_flag("--realtime", o.realtime, "headless in real time (always with --uav)");
  app.add_option("--db", o.db, "session database (SQLite); an existing one is resumed and appended to");
  app.add_option("--pilot-number", a.pilot_number, "research pilot number 1-9 (1)");
  app.add_option("--pilot-hours", a.pilot_hours, "the pilot's experience, hours (0)");
  app.add_option("--test-point", a.test_point, "test point number WXYZ (default 11Y1, Y the pilot)");
  app.add_option("--screenshot", o.screenshot, "write the last frame drawn as a PNG (headless too)");
  app.add_option("--video", o.video, "out-front video: a GStreamer URI or pipeline (default: the synthetic scene)");
  app.add_option("--width", a.width, "window width, px (1024)");
  app.add_option("--height", a.height, "window height, px (768)");
  app.add_flag("--no-conductor", [&o](std::int64_t) { o.conductor_panel = false; }, "no conductor's panel (it opens beside the pilot's window by default; F1 hides and shows it)");
  app.add_option("--conductor-display", a.conductor_display, "the monitor the conductor's panel opens on (0)");
  app.add_option("--panel-screenshot", o.panel_screenshot, "write the conductor's panel's last frame as a PNG");
  app.add_flag("--no-rating", [&o](std::int64_t) { o.rating = false; }, "no rating dialog after each pass (it opens with a window and --db)");
  app.add_option("--stick-calibration", o.stick_calibration, "stick calibration file (default ~/.config/reckon/sticks.json)");
  app.add_flag("--calibrate-stick", a.calibrate, "calibrate the joystick (centre, full aft, full forward) and save it");
  app.add_option("--session", o.session, "fly a session file's whole test conduct (examples/sessions) into --db; resumes where the database stopped");
  app.add_option("--rp", a.rp, "with --session: fly only this research pilot's points (default: every pilot)");
  app.add_flag("--json", a.json, "print one JSON document");
  namespace L = reckon::limits;
  check_every_option(app, {{"--delay", L::delay_s},
                           {"--rate", {1, 1000, false, "Hz", "a display rate"}},
                           {"--telemetry-hz", L::rate_hz},
                           {"--stick-hz", L::rate_hz},
                           {"--sigma-w", L::gust_ft_s},
                           {"--duration", L::duration_s},
                           {"--passes", {1, 10000, false, "", "passes in one run"}},
                           {"--width", {64, 16384, false, "px", "a window size"}},
                           {"--height", {64, 16384, false, "px", "a window size"}},
                           {"--pilot-hours", {0, 1e5, false, "h", "a pilot's experience"}}});
  try {
    app.parse(argc, argv);
    a.aircraft_given = aircraft_opt->count() > 0;
    return run(a);
  } catch (const CLI::ParseError& e) {
    if (e.get_exit_code() == 0) return app.exit(e);
    return report_usage_error("reckon-station", e.what());
  } catch (const station::DisplayUnavailable& e) {
    return report_usage_error("reckon-station", std::string("no display for the pilot's window (") + e.what() +
                                                    "); use --headless with a --pilot model");
  } catch (const station::VideoUnavailable& e) {
    return report_usage_error("reckon-station", "--video = " + o.video + ": " + e.what());
  } catch (...) {
    return report_error("reckon-station", std::current_exception());
  }
}
