#include "conduct/schedule.h"

#include <algorithm>
#include <cmath>
#include <optional>
#include <variant>
#include <nlohmann/json.hpp>

#include "common/error.h"
#include "compensate/spec_grammar.h"
#include "sim/random.h"

namespace reckon::conduct {
namespace {

// Stream purposes of the planner (derive_seed's b).
enum : std::uint64_t { kMatrixOrder = 1, kResets = 2, kTasks = 3, kBuildUpTasks = 4 };

int draw_index(sim::Rng& rng, int n) {
  const int i = static_cast<int>(rng.uniform() * n);
  return i < n ? i : n - 1;
}

// Fisher-Yates, by hand for portability (see the header).
template <class T>
void shuffle(std::vector<T>& v, sim::Rng& rng) {
  for (int i = static_cast<int>(v.size()) - 1; i > 0; --i) std::swap(v[i], v[draw_index(rng, i + 1)]);
}

record::Task pick_task(const TaskChoice& c, sim::Rng& rng) {
  if (!c.random) return c.task;
  constexpr record::Task all[] = {record::Task::t1A, record::Task::t1B, record::Task::t2A, record::Task::t2B};
  return all[draw_index(rng, 4)];
}

std::string extra_label(int objective, int pilot, const std::string& what) {
  return "W" + std::to_string(objective) + "-RP" + std::to_string(pilot) + "-" + what;
}

PlannedPoint extra_point(const ObjectiveSpec& o, int pilot, record::PointKind kind, double delay_ms,
                         const std::string& label, record::Task task) {
  PlannedPoint p;
  p.objective = o.number;
  p.passes = 1;
  p.point.number = 0;
  p.point.label = label;
  p.point.pilot_number = pilot;
  p.point.added_delay_s = delay_ms * 1e-3;
  p.point.compensation = o.compensator;
  p.point.task = task;
  p.point.kind = kind;
  return p;
}

}  // namespace

std::string with_compensated_delay(const std::string& spec_text, double delay_s, const std::string& field) {
  compensate::CompensatorSpec spec = compensate::parse_spec(spec_text);
  bool has_delay = false;
  std::visit(
      [&](auto& s) {
        if constexpr (requires { s.delay_s; }) {
          s.delay_s = delay_s;
          has_delay = true;
        }
      },
      spec);
  if (!has_delay)
    throw InputError(field, format_number(delay_s * 1e3),
                     "needs a compensator that compensates a delay (compensator = " + spec_text + ")");
  return compensate::to_text(spec);
}

std::string perturbation_json(const std::map<std::string, double>& p) {
  nlohmann::json j = nlohmann::json::object();
  for (const auto& [k, v] : p) j[k] = v;
  return j.dump();
}

std::vector<PilotSchedule> plan_session(const SessionSpec& s) {
  std::vector<PilotSchedule> out;
  for (const SessionPilot& sp : s.pilots) {
    const int rp = sp.pilot.number;
    PilotSchedule sched;
    sched.pilot = rp;
    for (const ObjectiveSpec& o : s.objectives) {
      const auto w = static_cast<std::uint64_t>(o.number);
      sim::Rng tasks(sim::derive_seed(s.seed, static_cast<std::uint64_t>(rp), kTasks, w));
      sim::Rng resets(sim::derive_seed(s.seed, static_cast<std::uint64_t>(rp), kResets, w));
      int reset_count = 0;
      auto push_point = [&](PlannedPoint p) {
        ScheduleItem it;
        it.kind = ScheduleItem::Kind::point;
        it.objective = o.number;
        it.compensator = p.point.compensation;
        it.point = std::move(p);
        sched.items.push_back(std::move(it));
      };
      auto push_reset = [&]() {
        push_point(extra_point(o, rp, record::PointKind::reset, *o.warmup_ms,
                               extra_label(o.number, rp, "reset" + std::to_string(++reset_count)),
                               pick_task(o.task, tasks)));
      };
      // Identification inputs: no draw from the streams (a session without
      // them plans as before); the objective's task only sets the bars shown.
      int id_count = 0;
      for (const IdentificationSpec& is : o.identification) {
        if (!is.pilots.empty() && std::find(is.pilots.begin(), is.pilots.end(), rp) == is.pilots.end()) continue;
        PlannedPoint p = extra_point(o, rp, record::PointKind::identification, is.added_delay_ms,
                                     extra_label(o.number, rp, "id" + std::to_string(++id_count)),
                                     o.task.random ? record::Task::t1A : o.task.task);
        p.point.compensation = "none";
        p.input = is.input;
        push_point(std::move(p));
      }
      double previous_ms = -1;  // the delay the pilot last adapted to (resets aside); < 0: unknown
      if (o.warmup_ms) {
        push_point(extra_point(o, rp, record::PointKind::warmup, *o.warmup_ms, extra_label(o.number, rp, "warmup"),
                               pick_task(o.task, tasks)));
        previous_ms = *o.warmup_ms;
      }
      if (o.worst_case_ms) {
        push_point(extra_point(o, rp, record::PointKind::worst_case, *o.worst_case_ms,
                               extra_label(o.number, rp, "worst"), pick_task(o.task, tasks)));
        previous_ms = *o.worst_case_ms;
      }
      if (o.buildup) {
        ScheduleItem it;
        it.kind = ScheduleItem::Kind::buildup;
        it.buildup = *o.buildup;
        it.objective = o.number;
        it.compensator = o.compensator;
        it.task = o.task;
        sched.items.push_back(it);
        previous_ms = -1;  // where the build-up ends is not known when planning
      }
      for (std::size_t mi = 0; mi < o.matrices.size(); ++mi) {
        const MatrixSpec& m = o.matrices[mi];
        std::vector<const MatrixPointSpec*> mine;
        for (const auto& p : m.points)
          if (p.pilots.empty() || std::find(p.pilots.begin(), p.pilots.end(), rp) != p.pilots.end()) mine.push_back(&p);
        sim::Rng order(sim::derive_seed(s.seed, static_cast<std::uint64_t>(rp), kMatrixOrder, w * 16 + mi));
        shuffle(mine, order);
        for (std::size_t z = 0; z < mine.size(); ++z) {
          const MatrixPointSpec& ps = *mine[z];
          const bool jump = o.reset_step_ms && previous_ms >= 0 && std::abs(ps.added_delay_ms - previous_ms) > *o.reset_step_ms;
          // One draw per gap whether or not it is used, so that the random
          // resets do not depend on where the rule injected one.
          const bool at_random = o.random_reset_probability > 0 && resets.uniform() < o.random_reset_probability;
          if (jump || (at_random && previous_ms >= 0)) push_reset();
          PlannedPoint p;
          p.objective = o.number;
          p.passes = o.passes;
          p.point.number = o.number * 1000 + m.mop * 100 + rp * 10 + static_cast<int>(z + 1);
          p.point.label = std::to_string(p.point.number);
          p.point.pilot_number = rp;
          p.point.added_delay_s = ps.added_delay_ms * 1e-3;
          p.point.compensation = ps.compensator.value_or(o.compensator);
          if (ps.compensated_delay_ms) {
            p.point.compensated_delay_s = *ps.compensated_delay_ms * 1e-3;
            p.point.compensation = with_compensated_delay(p.point.compensation, *p.point.compensated_delay_s,
                                                          "objective " + std::to_string(o.number) + " compensated_delay_ms");
          }
          p.point.task = pick_task(ps.task.value_or(o.task), tasks);
          p.point.kind = record::PointKind::matrix;
          p.perturbation = ps.perturbation;
          p.point.perturbation_json = perturbation_json(ps.perturbation);
          push_point(std::move(p));
          previous_ms = ps.added_delay_ms;
        }
      }
    }
    for (std::size_t i = 0; i < sched.items.size(); ++i) {
      sched.items[i].order = static_cast<int>(i + 1);
      sched.items[i].point.point.planned_order = static_cast<int>(i + 1);
    }
    out.push_back(std::move(sched));
  }
  return out;
}

PlannedPoint build_up_step(const SessionSpec& s, const ScheduleItem& item, int pilot, int step) {
  RECKON_DEMAND(item.kind == ScheduleItem::Kind::buildup && step >= 1, "build_up_step: a build-up item, step >= 1");
  const BuildUpSpec& b = item.buildup;
  sim::Rng tasks(sim::derive_seed(s.seed, static_cast<std::uint64_t>(pilot), kBuildUpTasks,
                                  static_cast<std::uint64_t>(item.objective) * 1000 + static_cast<std::uint64_t>(step)));
  PlannedPoint p;
  p.objective = item.objective;
  p.passes = 1;
  if (step <= 9) {
    p.point.number = item.objective * 1000 + b.mop * 100 + pilot * 10 + step;
    p.point.label = std::to_string(p.point.number);
  } else {
    p.point.label = extra_label(item.objective, pilot, "buildup" + std::to_string(step));
  }
  p.point.pilot_number = pilot;
  p.point.added_delay_s = (b.start_ms + (step - 1) * b.step_ms) * 1e-3;
  p.point.compensation = item.compensator;
  p.point.task = pick_task(item.task, tasks);
  p.point.kind = record::PointKind::buildup;
  p.point.planned_order = item.order;
  return p;
}

}  // namespace reckon::conduct
