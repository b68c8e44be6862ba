#include "sim/plant.h"

#include <algorithm>
#include <cmath>

#include "airframe/blocks.h"
#include "airframe/gust.h"
#include "airframe/short_period_terms.h"
#include "common/error.h"
#include "lti/connect.h"

namespace reckon::sim {

namespace {
// prefilters -> pitch_model(), states alpha, q, theta first.
lti::StateSpace with_prefilters(const airframe::Aircraft& ac) {
  const lti::StateSpace pm = ac.pitch_model();
  const airframe::ControlMode* mode = ac.active_mode();
  if (!mode || mode->prefilters.empty()) return pm;
  const lti::Signal command{"delta_e_cmd", "rad"};
  lti::StateSpace chain = lti::gain(lti::Matrix::Identity(1, 1));
  for (const airframe::Block& b : mode->prefilters) chain = lti::series(chain, airframe::realise(b, command));
  const lti::StateSpace sys = lti::series(chain, pm);
  std::vector<int> order;
  for (const char* name : {"alpha", "q", "theta"})
    for (int i = 0; i < sys.n_states(); ++i)
      if (sys.states[static_cast<std::size_t>(i)].name == name) order.push_back(i);
  for (int i = 0; i < sys.n_states(); ++i)
    if (std::find(order.begin(), order.end(), i) == order.end()) order.push_back(i);
  return airframe::permute_states(sys, order);
}
}  // namespace

void PlantOptions::validate() const {
  auto check = [](double v, const char* f) {
    if (!(v >= 0) || !std::isfinite(v)) throw InputError(f, format_number(v), "must be finite and >= 0");
  };
  check(noise_alpha_rad, "sensor_noise.alpha");
  check(noise_q_rad_s, "sensor_noise.q");
  check(noise_theta_rad, "sensor_noise.theta");
}

Plant::Plant(const airframe::Aircraft& ac, const PlantOptions& options, double tick_s,
             const std::vector<int>& dt_ticks)
    : options_(options) {
  options.validate();
  const lti::StateSpace pm = with_prefilters(ac);
  if (pm.n_states() < 3 || pm.states[0].name != "alpha" || pm.states[1].name != "q" || pm.states[2].name != "theta")
    throw InputError("aircraft", ac.name, "pitch model does not start with states alpha, q, theta");
  if (pm.n_states() > kMaxStates) throw InputError("aircraft", ac.name, "pitch model has too many states");
  n_ = pm.n_states();
  V_ = ac.flight_condition.airspeed_m_s;
  if (!(V_ > 0)) throw InputError("flight_condition.airspeed", format_number(V_), "must be > 0");
  lti::Matrix B(n_, 2);
  B.col(0) = pm.B().col(0);
  B.col(1) = airframe::gust_alpha_input(ac, pm, "aircraft");  // B_g per rad of gust angle of attack w_g/V (eq. 5.2)
  model_ = lti::StateSpace(pm.A(), B, pm.C(), lti::Matrix::Zero(pm.n_outputs(), 2));
  model_.inputs = {{"delta_e", "rad"}, {"alpha_gust", "rad"}};
  model_.outputs = pm.outputs;
  model_.states = pm.states;
  model_.name = ac.name + " plant with gust input";
  deadband_ = options.deadband ? ac.elevator_deadband_rad : 0.0;
  limit_ = options.limits ? ac.elevator_limit_rad : 0.0;
  int max_ticks = 0;
  for (int t : dt_ticks) {
    if (t <= 0) throw InputError("plant interval ticks", std::to_string(t), "must be > 0");
    max_ticks = std::max(max_ticks, t);
  }
  index_.assign(static_cast<std::size_t>(max_ticks) + 1, -1);
  for (int t : dt_ticks) {
    if (index_[static_cast<std::size_t>(t)] >= 0) continue;
    const lti::DiscreteStateSpace d = lti::c2d_zoh(model_, tick_s * t);
    index_[static_cast<std::size_t>(t)] = static_cast<int>(steps_.size());
    steps_.push_back({MatX(d.Ad), MatXin(d.Bd)});
  }
  x_ = VecX::Zero(n_);
}

void Plant::reset() {
  x_.setZero();
  elevator_ = 0;
  gust_alpha_ = 0;
}

double Plant::limited_elevator(double u) const {
  if (limit_ > 0) u = std::clamp(u, -limit_, limit_);
  return dead_zone(u, deadband_);
}

void Plant::set_elevator_command(double u) { elevator_ = limited_elevator(u); }

double Plant::normal_load_factor_g(double elevator_rad, double gust_alpha_rad) const {
  const lti::Matrix& A = model_.A();
  const lti::Matrix& B = model_.B();
  double alpha_dot = B(0, 0) * elevator_rad + B(0, 1) * gust_alpha_rad;
  for (int j = 0; j < n_; ++j) alpha_dot += A(0, j) * x_(j);
  return airframe::normal_load_factor_g(V_, x_(1), alpha_dot);
}

int Plant::prepared_index(int ticks) const {
  const int i = (ticks >= 0 && ticks < static_cast<int>(index_.size())) ? index_[static_cast<std::size_t>(ticks)] : -1;
  if (i < 0) throw InputError("plant interval ticks", std::to_string(ticks), "was not prepared");
  return i;
}

void Plant::measure(Rng& rng, double out[3]) const {
  out[0] = x_(0) + (options_.noise_alpha_rad > 0 ? options_.noise_alpha_rad * rng.normal() : 0.0);
  out[1] = x_(1) + (options_.noise_q_rad_s > 0 ? options_.noise_q_rad_s * rng.normal() : 0.0);
  out[2] = x_(2) + (options_.noise_theta_rad > 0 ? options_.noise_theta_rad * rng.normal() : 0.0);
}

}  // namespace reckon::sim
