#include "station/pass_verdict.h"

#include <cmath>

#include "station/dialog_rater.h"

namespace reckon::station {

std::unique_ptr<conduct::PassRater> make_dialog_rater(const StationOptions& o, PilotDisplay* display,
                                                      const StationRecording* recording, RatingHandover& handover,
                                                      const std::atomic<bool>& stop,
                                                      const std::atomic<bool>* interrupted) {
  if (!display || !recording || !o.rating) return nullptr;
  display->rate_with(&handover);
  return std::make_unique<DialogRater>(handover, stop, interrupted);
}

conduct::FlownPass flown_pass(const StationRecording& recording, const PassSummary& ps, int attempt) {
  const RecordingPlan& plan = recording.plan();
  conduct::FlownPass p;
  p.point_label = std::to_string(plan.test_point.number);
  p.kind = plan.test_point.kind;
  p.planned_delay_s = ps.planned_delay_s;
  p.achieved_delay_s = ps.achieved_delay_s;
  p.compensation = plan.test_point.compensation;
  p.task = plan.test_point.task;
  p.pilot_number = plan.pilot.number;
  p.attempt = attempt;
  p.rmste_deg = ps.rmste_deg;
  p.rmsde_deg = ps.rmsde_deg;
  p.percent_desired = ps.percent_desired;
  p.percent_adequate = ps.percent_adequate;
  p.pio = ps.pio;
  p.diverged = ps.diverged;
  return p;
}

AfterPass rate_pass(conduct::PassRater* rater, StationRecording* recording, const PassSummary& ps, int attempt) {
  // Only a pass complete in the database is rated: not an aborted one, not
  // one voided for diverging (record_pass_end).
  const bool complete = ps.completed && !ps.diverged && std::isfinite(ps.rmste_deg) && std::isfinite(ps.rmsde_deg);
  if (!rater || !recording || !complete || ps.pass_id == 0) return AfterPass::next;
  const conduct::PassVerdict v = rater->rate(flown_pass(*recording, ps, attempt));
  switch (v.kind) {
    case conduct::PassVerdict::Kind::rated:
      recording->add_rating(ps.pass_id, v.cooper_harper, v.pio, v.comment);
      return AfterPass::next;
    case conduct::PassVerdict::Kind::void_and_refly:
      recording->void_pass(ps.pass_id, v.void_reason.empty() ? "voided by the conductor" : v.void_reason);
      return AfterPass::refly;
    case conduct::PassVerdict::Kind::end_session:
      recording->note("end_session", "the session ended after pass " + std::to_string(ps.pass_id) + ", unrated");
      return AfterPass::stop;
  }
  return AfterPass::next;
}

}  // namespace reckon::station
