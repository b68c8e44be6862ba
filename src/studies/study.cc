#include "studies/study.h"

#include <algorithm>
#include <atomic>
#include <exception>
#include <cmath>
#include <filesystem>
#include <sstream>
#include <thread>

#include "common/error.h"
#include "hq/root_finding.h"
#include "sim/experiment.h"
#include "sim/random.h"
#include "studies/hq_loop.h"
#include "studies/sim_pilots.h"

namespace reckon::studies {

namespace {

constexpr double kFrameS = 1.0 / 30.0;  // the display frame the flight test delayed by

// The loop's name in plain words for the report.
std::string loop_title(const std::string& label) {
  if (label == "uncompensated") return "uncompensated";
  if (label == "leadlag") return "with the lead/lag compensator";
  if (label == "velocity") return "with the velocity predictor";
  if (label == "predictor") return "with the state predictor";
  if (label == "observer") return "with the observer predictor";
  if (label == "kalman") return "with the Kalman predictor";
  return "with " + label;
}

std::string toml_string(const std::string& s) {
  std::string out = "\"";
  for (char c : s) {
    if (c == '"' || c == '\\') out += '\\';
    out += c;
  }
  return out + "\"";
}

bool whole_frames(const std::vector<double>& delays) {
  return std::all_of(delays.begin(), delays.end(),
                     [](double d) { return std::abs(d / kFrameS - std::round(d / kFrameS)) < 1e-6; });
}

// The study's simulated task: the flight test's pitch tracking (the synthetic
// stand-in for MIL-STD-1797A task 1A), a crossover pilot (McRuer eq. 2.12),
// eq. 5.1 turbulence plus a 4 ft/s gust and the telemetry noise of
// src/sim/examples/baseline-1a.toml. Delays come from sweep's grid.
std::string experiment_toml(const StudyOptions& o, const std::string& model_name, const std::string& label,
                            const std::string& spec, const std::string& delay_mode) {
  std::ostringstream t;
  t << "# Written by reckon study: the simulation of the loop '" << label << "'.\n"
    << "# reckon sweep THIS_FILE --delays ... --runs N gives the study's numbers.\n"
    << "name = " << toml_string("study " + model_name + ", " + label) << "\n";
  if (!o.source.model_file.empty())
    t << "aircraft_file = " << toml_string(std::filesystem::absolute(o.source.model_file).string()) << "\n";
  else
    t << "aircraft = " << toml_string(o.source.aircraft) << "\n";
  t << "seed = " << o.seed << "\nruns = " << o.runs << "\n\n"
    << "[delays]\nadditional_ms = 0\nmode = " << toml_string(delay_mode) << "\n\n"
    << "[pilot]\nmodel = \"crossover\"\nomega_c_rad_s = 1.5\ndelay_s = 0.25\nneuromuscular_s = 0.1\n\n"
    << "[task]\nname = \"mil1797a-1a\"\n\n"
    << "[turbulence]\nmodel = \"von_karman_5_1\"\nsigma_w_ft_s = 1.0\nscale_length_ft = 500\n\n"
    << "[gust]\npeak_ft_s = 4\nstart_s = 20\nomega_rad_s = 3.5\n\n"
    << "[sensor_noise]\nalpha_deg = 0.18\nq_deg_s = 0.22\ntheta_deg = 0.18\n";
  if (!spec.empty()) t << "\n[compensator]\nspec = " << toml_string(spec) << "\n";
  return t.str();
}

std::optional<int> bandwidth_level_of(const hq::BandwidthResult& r) {
  return r.level ? r.level : r.level_at_zero_tau_p;
}

void validate(const StudyOptions& o) {
  if (o.delays_s.empty()) throw InputError("--delays", "(empty)", "give at least one delay");
  for (std::size_t i = 0; i < o.delays_s.size(); ++i) {
    const double d = o.delays_s[i];
    if (!std::isfinite(d) || d < 0) throw InputError("--delays", format_number(d), "delays must be finite and >= 0 s");
    if (i > 0 && !(d > o.delays_s[i - 1]))
      throw InputError("--delays", format_number(d), "delays must increase");
  }
  if (o.runs < 1) throw InputError("--runs", std::to_string(o.runs), "needs at least 1 run per point");
  if (o.shard_count < 1 || o.shard_index < 0 || o.shard_index >= o.shard_count)
    throw InputError("--shard", std::to_string(o.shard_index) + "/" + std::to_string(o.shard_count),
                     "expected I/N with 0 <= I < N");
  if (o.threads < 0) throw InputError("--threads", std::to_string(o.threads), "must be >= 0");
  if (!(o.crossing_tolerance_s > 0 && o.crossing_tolerance_s <= 1e-3))
    throw InputError("crossing_tolerance_s", format_number(o.crossing_tolerance_s), "must be in (0, 1 ms]");
}

// Runs independent tasks on `threads` workers; the first exception (in task
// order) is rethrown once all have stopped.
void run_tasks(const std::vector<std::function<void()>>& tasks, int threads) {
  std::vector<std::exception_ptr> errors(tasks.size());
  std::atomic<std::size_t> next{0};
  auto worker = [&] {
    for (std::size_t k; (k = next++) < tasks.size();) {
      try {
        tasks[k]();
      } catch (...) {
        errors[k] = std::current_exception();
      }
    }
  };
  std::vector<std::thread> pool;
  const std::size_t n = std::min<std::size_t>(static_cast<std::size_t>(std::max(1, threads)), tasks.size());
  for (std::size_t t = 1; t < n; ++t) pool.emplace_back(worker);
  worker();
  for (auto& t : pool) t.join();
  for (const auto& e : errors)
    if (e) std::rethrow_exception(e);
}

}  // namespace

std::vector<double> flight_test_delays_s() {
  std::vector<double> d;
  for (int k = 0; k <= 6; ++k) d.push_back(k * kFrameS);
  return d;
}

std::vector<std::string> default_study_compensators() { return {"leadlag", "predictor", "kalman"}; }

std::string study_compensator_spec(const std::string& s) {
  if (s.find(':') != std::string::npos) return s;
  // The thesis's designs (Chapter 3): Crane lead/lag tuned at the Category A
  // bandwidth; predictors built from the aircraft's own model; every one
  // compensating the added delay (delay=auto).
  if (s == "leadlag") return "leadlag:method=crane,wc=3.5";
  if (s == "velocity" || s == "predictor" || s == "observer") return s;
  if (s == "kalman") return "kalman:measure=theta";
  throw InputError("--compensators", s, "expected leadlag, velocity, predictor, observer, kalman or a full spec (KIND:KEY=VALUE)");
}

int hqr_level(double hqr) { return hqr <= 3.5 ? 1 : (hqr <= 6.5 ? 2 : 3); }

LevelCrossing find_level_crossing(const std::string& criterion, int level, const std::vector<double>& grid,
                                  const std::vector<std::optional<int>>& levels,
                                  const std::function<std::optional<int>(double)>& level_at,
                                  const std::function<double(double)>& quantity, double tol) {
  RECKON_DEMAND(grid.size() == levels.size() && !grid.empty(), "one level per grid delay");
  LevelCrossing c;
  c.criterion = criterion;
  c.level = level;
  std::size_t i = 0;
  while (i < grid.size() && levels[i] && *levels[i] < level) ++i;
  if (i < grid.size() && !levels[i]) {
    c.status = "undefined";
    c.grid_lo_s = grid[i > 0 ? i - 1 : 0];
    c.grid_hi_s = grid[i];
    return c;
  }
  if (i == 0) {
    c.status = "at_zero";
    c.grid_lo_s = c.grid_hi_s = c.bracket_lo_s = c.bracket_hi_s = grid[0];
    return c;
  }
  if (i == grid.size()) {
    c.status = "beyond_grid";
    c.grid_lo_s = c.grid_hi_s = c.bracket_lo_s = c.bracket_hi_s = grid.back();
    return c;
  }
  c.grid_lo_s = grid[i - 1];
  c.grid_hi_s = grid[i];
  double lo = c.grid_lo_s, hi = c.grid_hi_s;
  if (quantity) {
    // Continuous: Brent on the criterion's own number against the boundary.
    c.method = "brent";
    const double x = hq::brent_root(
        [&](double d) {
          ++c.evaluations;
          return quantity(d);
        },
        lo, hi, tol / 2);
    c.delay_s = x;
    c.bracket_lo_s = std::max(lo, x - tol / 2);
    c.bracket_hi_s = std::min(hi, x + tol / 2);
    c.status = "found";
    return c;
  }
  // The Level itself: bisection keeps the boundary between a delay graded
  // better than `level` and one graded `level` or worse.
  c.method = "bisection";
  while (hi - lo > tol) {
    const double mid = 0.5 * (lo + hi);
    ++c.evaluations;
    const std::optional<int> l = level_at(mid);
    if (!l) {
      c.status = "undefined";
      c.bracket_lo_s = lo;
      c.bracket_hi_s = hi;
      return c;
    }
    (*l >= level ? hi : lo) = mid;
  }
  c.status = "found";
  c.bracket_lo_s = lo;
  c.bracket_hi_s = hi;
  c.delay_s = 0.5 * (lo + hi);
  return c;
}

StudyResult run_study(StudyOptions o) {
  if (o.delays_s.empty()) o.delays_s = flight_test_delays_s();
  validate(o);
  if (o.compensators.empty()) o.compensators = default_study_compensators();
  auto report = [&o](const std::string& phase, long long done, long long total) {
    if (o.progress) o.progress(phase, done, total);
  };

  StudyResult st;
  const LoadedModel m = load_model(o.source);
  st.model_name = m.name;
  st.model_delay_s = m.sys.delay_s();
  st.input_sign = m.input_sign;
  st.has_aircraft = m.aircraft.has_value();
  st.bandwidth_options.category = o.category;
  st.neal_smith_options.category = o.category;
  st.delay_mode = whole_frames(o.delays_s) ? "frames" : "interpolated";
  st.history_delay_s = o.delays_s.back();

  // The loops, uncompensated first; specs parsed (and refused) before any work.
  std::vector<HqLoop> hq_loops;
  {
    LoopStudy none;
    none.label = "uncompensated";
    none.title = loop_title(none.label);
    st.loops.push_back(none);
    hq_loops.push_back(make_loop(m, ""));
  }
  for (const std::string& name : o.compensators) {
    if (name == "none" || name == "uncompensated") continue;
    LoopStudy l;
    l.label = name;
    l.title = loop_title(name);
    l.spec = study_compensator_spec(name);
    hq_loops.push_back(make_loop(m, l.spec));
    l.canonical = hq_loops.back().compensator;
    for (const auto& other : st.loops)
      if (other.label == l.label) throw InputError("--compensators", name, "is listed twice");
    st.loops.push_back(l);
  }
  st.options = o;

  // Criteria on the grid and the Level crossings, one task per loop, with
  // the robustness study (the longest) beside them: independent analyses
  // spread over the threads.
  const std::size_t nl = st.loops.size(), nd = o.delays_s.size();
  const long long criteria_total = static_cast<long long>(nl * (nd + 6));
  std::atomic<long long> criteria_done{0};
  report("criteria", 0, criteria_total);
  auto step = [&] { report("criteria", ++criteria_done, criteria_total); };
  auto analyse_loop = [&](std::size_t li) {
    LoopStudy& L = st.loops[li];
    const HqLoop& loop = hq_loops[li];
    for (double d : o.delays_s) {
      const lti::DelayedSystem sys = loop.at(d);
      L.bandwidth.push_back(hq::bandwidth(sys, st.bandwidth_options));
      L.neal_smith.push_back(hq::neal_smith(sys, st.neal_smith_options));
      try {
        L.ocm.push_back(hq::ocm(sys, st.ocm_options));
        L.ocm_errors.emplace_back();
      } catch (const std::exception& e) {  // NumericalError (no convergence) or an unstable view
        L.ocm.emplace_back();
        L.ocm_errors.emplace_back(e.what());
      }
      step();
    }
    std::vector<std::optional<int>> bw, ns, oc;
    for (std::size_t i = 0; i < nd; ++i) {
      bw.push_back(bandwidth_level_of(L.bandwidth[i]));
      ns.push_back(L.neal_smith[i].level);
      oc.push_back(L.ocm[i] ? std::optional<int>(hqr_level(L.ocm[i]->hqr)) : std::nullopt);
    }
    const hq::BandwidthOptions bo = st.bandwidth_options;
    const hq::NealSmithOptions no = st.neal_smith_options;
    const hq::OcmOptions oo = st.ocm_options;
    auto bw_at = [&](double d) { return bandwidth_level_of(hq::bandwidth(loop.at(d), bo)); };
    auto ns_at = [&](double d) { return hq::neal_smith(loop.at(d), no).level; };
    for (int level : {2, 3}) {
      L.crossings.push_back(find_level_crossing("bandwidth", level, o.delays_s, bw, bw_at, {}, o.crossing_tolerance_s));
      step();
      L.crossings.push_back(find_level_crossing("neal_smith", level, o.delays_s, ns, ns_at, {}, o.crossing_tolerance_s));
      step();
      const double boundary = level == 2 ? 3.5 : 6.5;
      auto hqr_margin = [&](double d) { return hq::ocm(loop.at(d), oo).hqr - boundary; };
      auto ocm_at = [&](double d) -> std::optional<int> {
        try {
          return hqr_level(hq::ocm(loop.at(d), oo).hqr);
        } catch (const std::exception&) {
          return std::nullopt;
        }
      };
      try {
        L.crossings.push_back(find_level_crossing("ocm", level, o.delays_s, oc, ocm_at, hqr_margin, o.crossing_tolerance_s));
      } catch (const NumericalError&) {  // the OCM failed inside the bracket: bisect the Levels it gives
        L.crossings.push_back(find_level_crossing("ocm", level, o.delays_s, oc, ocm_at, {}, o.crossing_tolerance_s));
      }
      step();
    }
  };
  // Robustness of the state predictor at the largest delay (Section 3.3.3).
  st.robustness_options.delay_s = st.history_delay_s;
  st.robustness_options.bandwidth = st.bandwidth_options;
  st.robustness_options.neal_smith = st.neal_smith_options;
  std::vector<std::function<void()>> tasks;
  if (!st.has_aircraft) st.robustness_skipped = "the perturbations need the aircraft's stability derivatives";
  else if (!(st.history_delay_s > 0))
    st.robustness_skipped = "the largest added delay is 0: there is no delay for the predictor to compensate";
  else
    tasks.emplace_back([&] { st.robustness = run_sensitivity(m, st.robustness_options); });
  for (std::size_t li = 0; li < nl; ++li) tasks.emplace_back([&analyse_loop, li] { analyse_loop(li); });
  const int threads = o.threads > 0 ? o.threads : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  run_tasks(tasks, threads);

  // What the pilot sees in frequency at the largest delay (the Bode and Nichols plots).
  std::vector<double> w;
  for (int k = 0; k <= 240; ++k) w.push_back(0.1 * std::pow(10.0, 3.0 * k / 240.0));
  for (std::size_t li = 0; li < nl; ++li) st.loops[li].bode = hq_loops[li].at(st.history_delay_s).bode(w);

  if (!st.has_aircraft) {
    st.simulation_skipped =
        "the model is a state-space JSON without stability derivatives: the simulation needs an aircraft "
        "(its alpha/q/theta states, elevator and turbulence inputs)";
    return st;
  }

  // Monte Carlo: every loop's points in one call, spread over the threads.
  std::vector<sim::Experiment> experiments;
  std::vector<sim::PointSpec> specs;
  std::vector<std::pair<std::size_t, std::size_t>> owner;  // (loop, delay) of each spec
  for (std::size_t li = 0; li < nl; ++li) {
    LoopStudy& L = st.loops[li];
    L.experiment_toml = experiment_toml(o, m.name, L.label, L.spec, st.delay_mode);
    experiments.push_back(sim::parse_experiment(L.experiment_toml, std::filesystem::current_path(),
                                                "study experiment " + L.label, sim_pilot_resolver()));
    for (std::size_t di = 0; di < nd; ++di) {
      const std::size_t g = li * nd + di;
      if (static_cast<int>(g % static_cast<std::size_t>(o.shard_count)) != o.shard_index) continue;
      specs.push_back({di, sim::config_at_delay(experiments.back(), o.delays_s[di])});
      owner.emplace_back(li, di);
    }
  }
  st.display_hz = experiments.front().config.rates.display_hz;
  const auto results = sim::run_points(specs, o.runs, o.seed, threads, [&](long long d, long long t) { report("runs", d, t); });
  for (std::size_t k = 0; k < results.size(); ++k) {
    const auto [li, di] = owner[k];
    st.loops[li].monte_carlo.push_back({li * nd + di, di, results[k], specs[k].config});
  }

  // One pass of each loop at the largest delay (run 0 of that sweep point).
  for (std::size_t li = 0; li < nl; ++li) {
    sim::Simulation sim(sim::config_at_delay(experiments[li], st.history_delay_s));
    sim.run(sim::derive_seed(o.seed, nd - 1, 0), &st.loops[li].history);
  }

  return st;
}

}  // namespace reckon::studies
