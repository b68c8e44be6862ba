#include "station/conductor_text.h"

#include <cmath>

#include "station/printf_text.h"

namespace reckon::station {
namespace {

constexpr const char* kUnknown = "--";

bool finite(double v) { return std::isfinite(v); }

std::string ms(double s, const char* format = "%.1f ms") { return finite(s) ? print(format, 1e3 * s) : kUnknown; }
std::string ms(const std::optional<double>& s, const char* format = "%.1f ms") { return s ? ms(*s, format) : kUnknown; }

// Microseconds to three significant figures or whole numbers: 1.23, 45.6, 8123.
std::string us(double v) {
  if (!finite(v)) return kUnknown;
  const double a = std::fabs(v);
  return print(a < 10.0 ? "%.2f" : a < 100.0 ? "%.1f" : "%.0f", v);
}

std::string timing(const FrameTimeSummary& t) {
  return "last " + us(t.last_us) + "  median " + us(t.median_us) + "  max " + us(t.max_us) + " us";
}

std::string text_or(const std::string& s, const char* otherwise) { return s.empty() ? otherwise : s; }

PanelSection configuration(const ConductorConfiguration& c) {
  PanelSection s{"Configuration", {}};
  if (!c.test_point.empty()) s.rows.push_back({"test point", c.test_point});
  s.rows.push_back({"aircraft", text_or(c.aircraft, kUnknown)});
  s.rows.push_back({"source", c.uav_endpoint.empty() ? "in-process" : "uav " + c.uav_endpoint});
  s.rows.push_back({"compensator", text_or(c.compensator, "none")});
  s.rows.push_back({"task", text_or(c.task, kUnknown)});
  // The buffered delay in display frames too: the thesis set it as N frames of 33.3 ms.
  const double frames = c.planned_added_delay_s * c.display_rate_hz;
  s.rows.push_back({"added delay", finite(frames) ? ms(c.planned_added_delay_s) + print(" = %.1f frames", frames)
                                                  : ms(c.planned_added_delay_s)});
  s.rows.push_back({"display rate", finite(c.display_rate_hz) ? print("%g Hz", c.display_rate_hz) : kUnknown});
  return s;
}

PanelSection pass(const ConductorPass& p) {
  PanelSection s{"Pass", {}};
  std::string number = p.pass_number > 0 ? std::to_string(p.pass_number) : kUnknown;
  if (!p.test_point.empty()) number += "  " + p.test_point;
  s.rows.push_back({"pass", number});
  switch (p.phase) {
    case PassPhase::ready: s.rows.push_back({"state", "READY", Emphasis::caution}); break;
    case PassPhase::running: s.rows.push_back({"state", "RUNNING"}); break;
    case PassPhase::paused: s.rows.push_back({"state", "PAUSED", Emphasis::caution}); break;
    case PassPhase::finished: s.rows.push_back({"state", "FINISHED"}); break;
  }
  s.rows.push_back({"time", (finite(p.t_s) ? print("%.1f", p.t_s) : kUnknown) + " / " +
                                (finite(p.duration_s) ? print("%.1f s", p.duration_s) : kUnknown)});
  return s;
}

PanelSection link_section(const ConductorLink& l) {
  PanelSection s{"Link", {}};
  if (!l.state) {
    s.rows.push_back({"state", "in-process (no link)"});
  } else {
    switch (*l.state) {
      case link::LinkState::waiting: s.rows.push_back({"state", "WAITING", Emphasis::caution}); break;
      case link::LinkState::alive: s.rows.push_back({"state", "alive"}); break;
      case link::LinkState::lost: s.rows.push_back({"state", "LINK LOST", Emphasis::alarm}); break;
    }
  }
  s.rows.push_back({"latency", ms(l.latency_s)});
  s.rows.push_back({"clock offset", ms(l.clock_offset_s, "%+.1f ms")});
  s.rows.push_back({"round trip", ms(l.round_trip_s)});
  s.rows.push_back({"horizon", ms(l.horizon_s)});
  s.rows.push_back({"time lost", (finite(l.time_lost_s) ? print("%.2f s", l.time_lost_s) : kUnknown) +
                                     print(" in %d loss%s", l.losses, l.losses == 1 ? "" : "es"),
                    l.losses > 0 ? Emphasis::caution : Emphasis::normal});
  s.rows.push_back({"packets", print("%llu received, %llu garbage dropped", static_cast<unsigned long long>(l.packets_received),
                                     static_cast<unsigned long long>(l.garbage_dropped)),
                    l.garbage_dropped > 0 ? Emphasis::caution : Emphasis::normal});
  return s;
}

PanelSection timing_section(const ConductorTiming& t) {
  PanelSection s{"Frame timing", {}};
  s.rows.push_back({"frames", print("%lld", static_cast<long long>(t.frames))});
  s.rows.push_back({"missed frames", print("%lld", static_cast<long long>(t.missed_frames)),
                    t.missed_frames > 0 ? Emphasis::alarm : Emphasis::normal});
  s.rows.push_back({"estimator+predictor", timing(t.estimator_predictor)});
  s.rows.push_back({"render", timing(t.render)});
  return s;
}

PanelSection stick(const ConductorStick& k) {
  PanelSection s{"Stick", {}};
  s.rows.push_back({"source", k.device_name.empty() ? text_or(k.source, kUnknown) : text_or(k.source, kUnknown) + ": " + k.device_name});
  s.rows.push_back({"status", text_or(k.status, kUnknown)});
  s.rows.push_back({"x_s", finite(k.x_s) ? print("%+.3f", k.x_s) : kUnknown});
  s.rows.push_back({"trim", finite(k.trim) ? print("%+.3f", k.trim) : kUnknown});
  return s;
}

PanelSection recorder(const ConductorRecorder& r) {
  PanelSection s{"Recorder", {}};
  s.rows.push_back({"database", text_or(r.path, "not recording"), r.path.empty() ? Emphasis::caution : Emphasis::normal});
  s.rows.push_back({"samples", print("%lld committed, %lld queued, %lld dropped", static_cast<long long>(r.committed_samples),
                                     static_cast<long long>(r.queued_samples), static_cast<long long>(r.dropped_samples)),
                    r.dropped_samples > 0 ? Emphasis::alarm : Emphasis::normal});
  s.rows.push_back({"writing", r.writing ? "yes" : "NO", r.writing || r.path.empty() ? Emphasis::normal : Emphasis::alarm});
  s.rows.push_back({"last error", text_or(r.last_error, "none"), r.last_error.empty() ? Emphasis::normal : Emphasis::alarm});
  return s;
}

PanelSection score(const ConductorScore& c) {
  PanelSection s{"Score", {}};
  s.rows.push_back({"RMSTE", c.rmste_deg && finite(*c.rmste_deg) ? print("%.3f deg", *c.rmste_deg) : kUnknown});
  s.rows.push_back({"desired", finite(c.desired_percent) ? print("%.1f %%", c.desired_percent) : kUnknown});
  s.rows.push_back({"adequate", finite(c.adequate_percent) ? print("%.1f %%", c.adequate_percent) : kUnknown});
  return s;
}

}  // namespace

PanelText format_conductor_view(const ConductorView& view) {
  PanelText text;
  text.warnings = view.warnings;
  text.sections = {configuration(view.configuration), pass(view.pass), link_section(view.link),
                   timing_section(view.timing), stick(view.stick), recorder(view.recorder), score(view.score)};
  if (view.rating) {
    PanelSection r{"Rating", {}};
    r.rows.push_back({"state", view.rating->state, view.rating->awaiting_conductor ? Emphasis::caution : Emphasis::normal});
    for (const auto& [label, value] : view.rating->rows) r.rows.push_back({label, value});
    text.rating.push_back(std::move(r));
  }
  return text;
}

std::vector<std::string> panel_lines(const PanelText& text) {
  std::vector<std::string> lines;
  for (const auto& w : text.warnings) lines.push_back("warning: " + w);
  for (const auto& s : text.rating)
    for (const auto& r : s.rows) lines.push_back(s.title + " / " + r.label + ": " + r.value);
  for (const auto& s : text.sections)
    for (const auto& r : s.rows) lines.push_back(s.title + " / " + r.label + ": " + r.value);
  return lines;
}

}  // namespace reckon::station
