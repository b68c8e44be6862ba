#include "station/session_conduct.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <iostream>
#include <map>
#include <optional>

#include "common/error.h"
#include "compensate/sensitivity.h"
#include "conduct/buildup.h"
#include "conduct/model_rating.h"
#include "conduct/progress.h"
#include "conduct/schedule.h"
#include "conduct/session_file.h"
#include "record/session_reader.h"
#include "record/session_recorder.h"
#include "station/inprocess_flight.h"
#include "station/pass_runner.h"
#include "station/pass_verdict.h"
#include "station/pilot_display.h"
#include "station/rating_handover.h"
#include "station/station_experiment.h"
#include "sim/identification_input.h"
#include "station/station_recording.h"
#include "studies/model_source.h"

namespace reckon::station {
namespace {

constexpr int kMaxAttempts = 5;  // of one pass: beyond, the session stops and says which

void refuse_point_flags(const StationOptions& o) {
  const auto refuse = [](bool set, const char* flag) {
    if (set) throw InputError(flag, "(given)", "--session sets it per test point: drop it");
  };
  refuse(!o.experiment_file.empty(), "--experiment");
  refuse(!o.uav.empty(), "--uav");
  refuse(!o.compensator.empty(), "--compensator");
  refuse(o.delay_s != 0, "--delay");
  refuse(o.test_point != 0, "--test-point");
  refuse(o.passes != 1, "--passes");
  refuse(!o.input.empty(), "--input");
  if (o.db.empty()) throw InputError("--db", "(none)", "--session records into a session database: give --db FILE");
}

nlohmann::json session_settings(const StationOptions& o, const conduct::SessionSpec& s) {
  return {{"session_file", std::filesystem::absolute(o.session).string()},
          {"session_text", s.text},
          {"aircraft", o.session_aircraft.empty() ? (s.aircraft_file.empty() ? s.aircraft : s.aircraft_file) : o.session_aircraft},
          {"station", settings_json(o)}};
}

// A new database gets the session, its pilots and every planned point; a
// database of this session is resumed (passes left open become incomplete,
// complete passes left unrated are voided: a rating is given just after its
// pass, or not at all).
std::unique_ptr<record::SessionRecorder> open_session(const StationOptions& o, const conduct::SessionSpec& spec,
                                                      const std::vector<conduct::PilotSchedule>& scheds,
                                                      std::vector<std::string>& warnings) {
  auto rec = std::make_unique<record::SessionRecorder>(o.db);
  const nlohmann::json settings = session_settings(o, spec);
  if (rec->holds_session()) {
    const record::ResumeReport r = rec->resume();
    const nlohmann::json was = nlohmann::json::parse(r.session.settings_json);
    if (!was.contains("session_text") || was["session_text"] != spec.text)
      throw InputError("--session", o.session,
                       "differs from the session this database was recorded with (" + r.session.label +
                           "): a resumed session must be flown from the same file; use a new --db");
    if (was.value("aircraft", "") != settings["aircraft"])
      throw InputError("--aircraft", settings["aircraft"].get<std::string>(),
                       "differs from the aircraft this session was recorded with (" + was.value("aircraft", "") + ")");
    if (!r.marked_incomplete.empty())
      warnings.push_back("resumed: " + std::to_string(r.marked_incomplete.size()) +
                         " interrupted pass(es) marked incomplete, to be flown again");
  } else {
    record::Session s;
    s.seed = spec.seed & ((1ULL << 63) - 1);
    s.station_version = "reckon-station";
    s.settings_json = settings.dump();
    s.label = spec.label.empty() ? o.session : spec.label;
    rec->begin_session(s);
    for (const auto& p : spec.pilots) rec->add_pilot(p.pilot);
  }
  const record::SessionReader reader(o.db);
  std::map<std::string, bool> known;
  for (const auto& tp : reader.test_points()) known[tp.effective_label()] = true;
  for (const auto& sched : scheds)
    for (const auto& item : sched.items)
      if (item.kind == conduct::ScheduleItem::Kind::point && !known.count(item.point.point.effective_label()))
        rec->add_test_point(item.point.point);
  std::map<record::PassId, bool> rated;
  for (const auto& r : reader.ratings()) rated[r.pass] = true;
  std::map<std::string, bool> unrated_point;  // identification points are never rated
  for (const auto& tp : reader.test_points())
    if (tp.kind == record::PointKind::identification) unrated_point[tp.effective_label()] = true;
  for (const auto& p : reader.passes())
    if (p.status == record::PassStatus::complete && !rated.count(p.id) && !unrated_point.count(p.test_point_label)) {
      rec->void_pass(p.id, "not rated: the station stopped before the rating was given");
      warnings.push_back("resumed: pass " + std::to_string(p.id) + " of point " + p.test_point_label +
                         " had no rating and is flown again");
    }
  return rec;
}

std::vector<conduct::RecordedPass> recorded_passes(const std::string& db) {
  const record::SessionReader reader(db);
  std::map<record::PassId, record::Rating> ratings;
  for (const auto& r : reader.ratings()) ratings.emplace(r.pass, r);
  std::vector<conduct::RecordedPass> out;
  for (const auto& p : reader.passes()) {
    conduct::RecordedPass r{p.test_point_label, p.pilot_number, p.status, std::nullopt, std::nullopt};
    if (auto it = ratings.find(p.id); it != ratings.end()) {
      r.pio = it->second.pio;
      r.cooper_harper = it->second.cooper_harper;
    }
    out.push_back(std::move(r));
  }
  return out;
}

// The experiment of one pass: the station's own experiment text for the
// point (so `reckon simulate` of summary.experiment_toml flies it too,
// except a perturbed predictor model, which lives in memory).
StationExperiment pass_experiment(const StationOptions& o, const conduct::SessionSpec& spec,
                                  const conduct::SessionPilot& pilot, const conduct::NextPass& next, std::uint64_t seed) {
  StationOptions po = o;
  const record::TestPoint& tp = next.point.point;
  po.session.clear();
  if (!o.session_aircraft.empty()) {
    po.aircraft = o.session_aircraft;
    po.model_file.clear();
  } else if (!spec.aircraft_file.empty()) {
    po.model_file = spec.aircraft_file;
  } else {
    po.aircraft = spec.aircraft;
    po.model_file.clear();
  }
  po.delay_s = tp.added_delay_s;
  po.compensator = tp.compensation == "none" ? "" : tp.compensation;
  po.task = std::string(record::to_string(tp.task));
  if (next.point.input) {
    po.input = sim::input_spec(*next.point.input);  // no pilot in the loop
    po.pilot.clear();
  } else if (o.headless) {
    po.pilot = o.pilot.empty() ? pilot.model : o.pilot;
    po.crossover_rad_s = pilot.crossover_rad_s;
  }
  po.seed = seed;
  po.passes = 1;
  po.sigma_w_ft_s = spec.sigma_w_ft_s;
  po.duration_s = spec.duration_s;
  po.display_hz = spec.display_hz;
  StationExperiment se = station_experiment(po);
  if (!next.point.perturbation.empty()) {
    const sim::LoopConfig& c = se.experiment.config;
    const auto pm = compensate::moment_derivative_perturbation(
        c.aircraft, std::vector<std::pair<std::string, double>>(next.point.perturbation.begin(), next.point.perturbation.end()));
    se.experiment.config.compensator = sim::make_compensator_hook(
        po.compensator, c.aircraft, {}, compensate::LoadedPredictorModel{pm.model, pm.aircraft}, "perturbed:" + tp.perturbation_json);
  }
  return se;
}

nlohmann::json build_up_report(const conduct::SessionSpec& spec, const std::vector<conduct::PilotSchedule>& scheds,
                               const std::vector<conduct::RecordedPass>& passes) {
  const auto bus = conduct::build_ups(spec, scheds, passes);
  nlohmann::json out = nlohmann::json::array();
  std::optional<double> first_tau;
  for (const auto& o : spec.objectives) {
    if (!o.buildup) continue;
    nlohmann::json pilots = nlohmann::json::array();
    std::vector<std::optional<double>> taus;
    bool all_finished = true;
    for (const auto& b : bus) {
      if (b.objective != o.number) continue;
      all_finished = all_finished && b.state.finished;
      if (b.state.finished) taus.push_back(b.state.tau_d_max_ms);
      pilots.push_back({{"rp", b.pilot},
                        {"pior_by_step", b.pior_by_step},
                        {"delay_ms_by_step", b.delay_ms_by_step},
                        {"finished", b.state.finished},
                        {"tau_d_max_ms", b.state.tau_d_max_ms ? nlohmann::json(*b.state.tau_d_max_ms) : nlohmann::json(nullptr)}});
    }
    const conduct::SessionTauDMax rule = conduct::session_tau_d_max(taus, o.buildup->pilots_needed);
    nlohmann::json j = {{"objective", o.number},
                        {"compensator", o.compensator},
                        {"pilots", pilots},
                        {"complete", all_finished},
                        {"pilots_reached", rule.pilots_reached},
                        {"pilots_needed", rule.pilots_needed},
                        {"tau_d_max_ms", rule.tau_d_max_ms ? nlohmann::json(*rule.tau_d_max_ms) : nlohmann::json(nullptr)}};
    if (rule.tau_d_max_ms) {
      if (!first_tau) first_tau = rule.tau_d_max_ms;
      else j["ratio_to_first"] = *rule.tau_d_max_ms / *first_tau;
    }
    out.push_back(std::move(j));
  }
  return out;
}

}  // namespace

StationSummary run_session(const StationOptions& o) {
  refuse_point_flags(o);
  if (!o.headless && !o.video.empty())
    throw InputError("--video", o.video, "is not yet delayed per test point in a --session (the points' delays differ); drop it");
  const conduct::SessionSpec spec = conduct::read_session_file(o.session);
  if (o.session_pilot != 0) {
    bool found = false;
    for (const auto& p : spec.pilots) found = found || p.pilot.number == o.session_pilot;
    if (!found) throw InputError("--rp", std::to_string(o.session_pilot), "is not a [[pilot]] of the session");
  }
  const auto scheds = conduct::plan_session(spec);
  const bool window = !o.headless;

  StationSummary sum;
  sum.source = "session " + (spec.label.empty() ? o.session : spec.label);
  sum.db = o.db;
  sum.display_hz = spec.display_hz;
  sum.realtime = window || o.realtime;
  StationRecording rec(open_session(o, spec, scheds, sum.warnings));

  studies::ModelSource src;
  if (!o.session_aircraft.empty()) src.aircraft = o.session_aircraft;
  else if (!spec.aircraft_file.empty()) src.model_file = spec.aircraft_file;
  else src.aircraft = spec.aircraft;
  conduct::ModelRater model_rater(studies::load_model(src));

  // With a window: a person at the stick, the HUD and the conductor's panel
  // on this thread, the passes on the loop thread, the pilot's rating dialog.
  std::unique_ptr<StickInput> stick;
  std::unique_ptr<PilotDisplay> display;
  if (window) {
    stick = make_person_stick(o, sum.warnings);
    StationOptions first = o;
    first.session.clear();
    display = make_pilot_display(first, station_experiment(first).experiment, stick.get(), &rec);
  }
  FramePipe pipe;
  LastFrame last(window ? &pipe : nullptr);
  StationControls controls;
  RatingHandover handover;
  // --no-rating with a window: the model rates the person's passes.
  const auto dialog = window ? make_dialog_rater(o, display.get(), &rec, handover, controls.stop, &interrupted()) : nullptr;
  conduct::PassRater* rater = dialog ? dialog.get() : &model_rater;

  int flown = 0;
  auto fly_session = [&] {
    bool session_ended = false;
    for (const conduct::PilotSchedule& sched : scheds) {
      if (o.session_pilot != 0 && sched.pilot != o.session_pilot) continue;
      const conduct::SessionPilot& pilot =
          *std::find_if(spec.pilots.begin(), spec.pilots.end(), [&](const auto& p) { return p.pilot.number == sched.pilot; });
      while (!session_ended && !interrupted() && !controls.stop) {
        const auto passes = recorded_passes(o.db);
        const auto next = conduct::next_pass(spec, sched, passes);
        if (!next) break;
        const record::TestPoint& tp = next->point.point;
        const std::string label = tp.effective_label();
        if (next->attempt > kMaxAttempts)
          throw NumericalError("pass " + std::to_string(next->pass_index) + " of point " + label + " (RP" +
                               std::to_string(sched.pilot) + ") failed " + std::to_string(kMaxAttempts) +
                               " times (voided or interrupted each time); the session stops there");
        if (next->buildup_step > 0) {
          const record::SessionReader reader(o.db);
          bool known = false;
          for (const auto& p : reader.test_points()) known = known || p.effective_label() == label;
          if (!known) rec.recorder().add_test_point(tp);
        }
        const std::uint64_t seed = conduct::pass_seed(spec.seed, sched.pilot, label, next->pass_index);
        const StationExperiment se = pass_experiment(o, spec, pilot, *next, seed);
        if (display) {
          ConductorConfiguration c = conductor_configuration(o, se.experiment);
          c.compensator = tp.compensation == "none" ? "" : tp.compensation;
          c.task = std::string(record::to_string(tp.task));
          c.test_point = label + " (" + std::string(record::to_string(tp.kind)) + "), RP" + std::to_string(sched.pilot) +
                         ", item " + std::to_string(next->item + 1) + " of " + std::to_string(sched.items.size()) +
                         (next->attempt > 1 ? ", attempt " + std::to_string(next->attempt) : "");
          display->set_configuration(c);
        }
        sim::Simulation sim(se.experiment.config);
        InProcessPassOptions po;
        po.realtime = sum.realtime;
        po.pass = flown + 1;
        po.stick = stick.get();
        po.sink = &last;
        po.recording = &rec;
        po.record_frames_here = !window;
        po.show_predicted_bar = tp.compensation != "none";
        po.stop = &controls.stop;
        po.abort = &controls.abort_pass;
        po.paused = &controls.paused;
        po.trim_request = &controls.trim_request;
        rec.begin_pass(label, sched.pilot);
        InProcessFlight flight(sim, po);
        const InProcessPassResult r = flight.fly(seed);
        if (window) pipe.drain(5.0);  // the pass's last frames are drawn and recorded before it ends
        const sim::RunMetrics& m = r.run.metrics;
        PassSummary ps = in_process_pass_summary(r, tp.added_delay_s, se.experiment.config.delays.downlink_s);
        ps.pass_id = rec.pass();
        ps.completed = !(controls.stop || interrupted() || controls.abort_pass);
        ++flown;
        sum.passes.push_back(ps);
        controls.abort_pass = false;
        if (!ps.completed) {
          rec.void_pass("aborted before its end: flown again");
          continue;
        }
        if (!std::isfinite(ps.rmste_deg) || !std::isfinite(ps.rmsde_deg)) {
          rec.void_pass("diverged without finite metrics (RMSTE " + format_number(ps.rmste_deg) + " deg)");
          continue;
        }
        const record::PassId id = rec.pass();
        if (next->point.input) rec.note("identification_input", sim::input_spec(*next->point.input));
        rec.end_pass({ps.achieved_delay_s, ps.rmste_deg, ps.rmsde_deg, ps.percent_desired, ps.percent_adequate});
        if (next->point.input) {  // flown open loop: nobody to rate it; it counts once complete
          std::cerr << "RP" << sched.pilot << " " << label << " (identification, " << sim::input_spec(*next->point.input)
                    << "): recorded\n";
          continue;
        }
        conduct::FlownPass fp;
        fp.point_label = label;
        fp.kind = tp.kind;
        fp.planned_delay_s = tp.added_delay_s;
        fp.achieved_delay_s = ps.achieved_delay_s;
        fp.compensation = tp.compensation;
        fp.task = tp.task;
        fp.pilot_number = sched.pilot;
        fp.attempt = next->attempt;
        fp.rmste_deg = ps.rmste_deg;
        fp.rmsde_deg = ps.rmsde_deg;
        fp.percent_desired = ps.percent_desired;
        fp.percent_adequate = ps.percent_adequate;
        fp.pio = ps.pio;
        fp.diverged = ps.diverged;
        fp.oscillation = m.oscillation;
        model_rater.set_perturbation(next->point.perturbation);
        const conduct::PassVerdict v = rater->rate(fp);
        switch (v.kind) {
          case conduct::PassVerdict::Kind::rated: {
            record::Rating rating;
            rating.pass = id;
            rating.cooper_harper = v.cooper_harper;
            rating.pio = v.pio;
            rating.comment = v.comment;
            rec.recorder().add_rating(rating);
            break;
          }
          case conduct::PassVerdict::Kind::void_and_refly:
            rec.recorder().void_pass(id, v.void_reason.empty() ? "voided by the conductor" : v.void_reason);
            break;
          case conduct::PassVerdict::Kind::end_session:
            // Left complete and unrated: a resume voids it and flies it again.
            session_ended = true;
            break;
        }
        std::cerr << "RP" << sched.pilot << " " << label << " (" << record::to_string(tp.kind) << ", "
                  << format_number(tp.added_delay_s * 1e3) << " ms, " << tp.compensation << ", task "
                  << record::to_string(tp.task) << "): RMSTE " << format_number(ps.rmste_deg) << " deg"
                  << (v.kind == conduct::PassVerdict::Kind::rated
                          ? ", CHR " + std::to_string(v.cooper_harper) + ", PIOR " + std::to_string(v.pio)
                          : std::string(v.kind == conduct::PassVerdict::Kind::void_and_refly ? ", voided" : ", unrated"))
                  << "\n";
      }
    }
  };
  run_passes(o, display.get(), pipe, controls, fly_session, last, sum);

  const auto passes = recorded_passes(o.db);
  int left = 0;
  for (const auto& sched : scheds)
    if ((o.session_pilot == 0 || sched.pilot == o.session_pilot) && conduct::next_pass(spec, sched, passes)) ++left;
  sum.session_report = {{"session", o.session},
                        {"label", spec.label},
                        {"seed", spec.seed},
                        {"passes_flown_now", flown},
                        {"pilots_with_points_left", left},
                        {"complete", left == 0},
                        {"build_up", build_up_report(spec, scheds, passes)}};
  return sum;
}

}  // namespace reckon::station
