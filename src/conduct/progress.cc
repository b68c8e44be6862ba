#include "conduct/progress.h"

#include "common/error.h"
#include "sim/random.h"

namespace reckon::conduct {
namespace {

struct PointCount {
  int done = 0;      // complete and rated
  int failed = 0;    // voided or incomplete (or complete but unrated)
  std::optional<int> last_pio;
};

// unrated_counts: an identification point's pass counts once complete (no
// pilot flies it, nobody rates it).
PointCount count(const std::vector<RecordedPass>& passes, int pilot, const std::string& label, bool unrated_counts = false) {
  PointCount c;
  for (const RecordedPass& p : passes) {
    if (p.pilot != pilot || p.point_label != label) continue;
    if (p.status == record::PassStatus::complete && (p.pio || unrated_counts)) {
      ++c.done;
      c.last_pio = p.pio;
    } else {
      ++c.failed;
    }
  }
  return c;
}

// The build-up's ratings so far: step k counts once it is complete and rated.
std::vector<int> step_ratings(const SessionSpec& s, const ScheduleItem& item, int pilot,
                              const std::vector<RecordedPass>& passes, std::vector<double>* delays) {
  std::vector<int> out;
  for (int step = 1;; ++step) {
    const PlannedPoint p = build_up_step(s, item, pilot, step);
    const PointCount c = count(passes, pilot, p.point.effective_label());
    if (c.done == 0) return out;
    out.push_back(*c.last_pio);
    if (delays) delays->push_back(build_up_delay_ms(item.buildup, step));  // the tau_d,max's own arithmetic
  }
}

}  // namespace

std::uint64_t pass_seed(std::uint64_t session_seed, int pilot, const std::string& label, int pass_index) {
  std::uint64_t h = 1469598103934665603ULL;  // FNV-1a of the label: stable across runs and machines
  for (unsigned char ch : label) h = (h ^ ch) * 1099511628211ULL;
  // < 2^63: a TOML integer (the pass's experiment file carries it) is signed.
  return sim::derive_seed(session_seed, static_cast<std::uint64_t>(pilot), h, static_cast<std::uint64_t>(pass_index)) &
         ((1ULL << 63) - 1);
}

std::optional<NextPass> next_pass(const SessionSpec& s, const PilotSchedule& sched,
                                  const std::vector<RecordedPass>& passes) {
  for (std::size_t i = 0; i < sched.items.size(); ++i) {
    const ScheduleItem& item = sched.items[i];
    if (item.kind == ScheduleItem::Kind::point) {
      const PointCount c = count(passes, sched.pilot, item.point.point.effective_label(),
                                 item.point.point.kind == record::PointKind::identification);
      if (c.done < item.point.passes)
        return NextPass{item.point, static_cast<int>(i), c.done + 1, c.failed + 1, 0};
      continue;
    }
    const BuildUpState st = build_up_state(item.buildup, step_ratings(s, item, sched.pilot, passes, nullptr));
    if (st.finished) continue;
    const PlannedPoint p = build_up_step(s, item, sched.pilot, st.next_step);
    const PointCount c = count(passes, sched.pilot, p.point.effective_label());
    return NextPass{p, static_cast<int>(i), 1, c.failed + 1, st.next_step};
  }
  return std::nullopt;
}

std::vector<PilotBuildUp> build_ups(const SessionSpec& s, const std::vector<PilotSchedule>& scheds,
                                    const std::vector<RecordedPass>& passes) {
  std::vector<PilotBuildUp> out;
  for (const PilotSchedule& sched : scheds)
    for (const ScheduleItem& item : sched.items) {
      if (item.kind != ScheduleItem::Kind::buildup) continue;
      PilotBuildUp b;
      b.pilot = sched.pilot;
      b.objective = item.objective;
      b.pior_by_step = step_ratings(s, item, sched.pilot, passes, &b.delay_ms_by_step);
      b.state = build_up_state(item.buildup, b.pior_by_step);
      out.push_back(std::move(b));
    }
  return out;
}

}  // namespace reckon::conduct
