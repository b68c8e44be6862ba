#include "sim/pilot.h"

#include <algorithm>
#include <cmath>
#include <complex>

#include "common/error.h"
#include "common/limits.h"
#include "lti/discretise.h"
#include "lti/frequency_response.h"

namespace reckon::sim {

std::string to_string(PilotKind k) {
  switch (k) {
    case PilotKind::neal_smith: return "neal_smith";
    case PilotKind::crossover: return "crossover";
    case PilotKind::ocm: return "ocm";
  }
  return "?";
}

void PilotSpec::validate() const {
  auto nonneg = [](double v, const char* f) {
    if (!(v >= 0) || !std::isfinite(v)) throw InputError(f, format_number(v), "must be finite and >= 0");
  };
  nonneg(delay_s, "pilot.delay_s");
  nonneg(lead_s, "pilot.lead_s");
  nonneg(lag_s, "pilot.lag_s");
  nonneg(fast_pole_rad_s, "pilot.fast_pole_rad_s");
  nonneg(neuromuscular_s, "pilot.neuromuscular_s");
  if (!(stick_limit > 0)) throw InputError("pilot.stick_limit", format_number(stick_limit), "must be > 0");
  if (kind == PilotKind::neal_smith) {
    if (!std::isfinite(gain) || gain <= 0) throw InputError("pilot.gain", format_number(gain), "must be finite and > 0");
    if (lead_s > 0 && lag_s == 0 && fast_pole_rad_s == 0)
      throw InputError("pilot.fast_pole_rad_s", "0", "a pure-lead pilot needs the fast pole to be proper");
  } else if (kind == PilotKind::crossover) {
    if (!(omega_c_rad_s > 0) || !std::isfinite(omega_c_rad_s))
      throw InputError("pilot.omega_c_rad_s", format_number(omega_c_rad_s), "must be > 0");
    check_range("pilot.omega_c_rad_s", omega_c_rad_s, limits::frequency_rad_s);
  } else {
    if (!ocm) throw InputError("pilot.model", "ocm", "no OCM solution was provided (the application resolves it from hq)");
    validate_ocm_pilot(*ocm);
    if (!(command_rms_rad > 0) || !std::isfinite(command_rms_rad))
      throw InputError("pilot.command_rms_deg", format_number(command_rms_rad * 180 / 3.141592653589793), "must be finite and > 0");
    if (!(rate_window_s > 0) || !std::isfinite(rate_window_s))
      throw InputError("pilot.rate_window_s", format_number(rate_window_s), "must be finite and > 0");
  }
}

namespace {
lti::Vector first_order(double T) {
  lti::Vector v(2);
  v << T, 1.0;
  return v;
}
lti::Vector constant(double c) {
  lti::Vector v(1);
  v << c;
  return v;
}
}  // namespace

lti::TransferFunction pilot_transfer_function(const PilotSpec& spec, const lti::StateSpace* Yc) {
  spec.validate();
  if (spec.kind == PilotKind::ocm)
    throw InputError("pilot.model", "ocm", "the OCM pilot has no rational transfer function (see hq's analysis)");
  lti::TransferFunction tf;
  tf.num = constant(1.0);
  tf.den = constant(1.0);
  if (spec.lead_s > 0) tf.num = lti::poly_multiply(tf.num, first_order(spec.lead_s));
  if (spec.lag_s > 0) tf.den = lti::poly_multiply(tf.den, first_order(spec.lag_s));
  if (spec.kind == PilotKind::neal_smith) {
    if (spec.fast_pole_rad_s > 0) tf.den = lti::poly_multiply(tf.den, first_order(1.0 / spec.fast_pole_rad_s));
    if (spec.integrator) {
      tf.num = lti::poly_multiply(tf.num, first_order(5.0));
      lti::Vector s(2);
      s << 1.0, 0.0;
      tf.den = lti::poly_multiply(tf.den, s);
    }
    tf.num *= spec.gain;
  } else {
    if (spec.neuromuscular_s > 0) tf.den = lti::poly_multiply(tf.den, first_order(spec.neuromuscular_s));
    double k = spec.gain;
    if (Yc) {
      const std::complex<double> s(0.0, spec.omega_c_rad_s);
      const double m = std::abs(tf.eval(s) * lti::freq_response(*Yc, spec.omega_c_rad_s));
      if (!(m > 0) || !std::isfinite(m))
        throw InputError("pilot.omega_c_rad_s", format_number(spec.omega_c_rad_s), "controlled element has no gain there");
      k = 1.0 / m;
    }
    tf.num *= k;
  }
  tf.delay_s = spec.delay_s;
  return tf;
}

PilotSpec resolve_pilot(const PilotSpec& spec, const lti::StateSpace& Yc) {
  PilotSpec out = spec;
  if (spec.kind == PilotKind::crossover) {
    const lti::TransferFunction tf = pilot_transfer_function(spec, &Yc);
    const lti::TransferFunction unit = pilot_transfer_function([&] {
      PilotSpec u = spec;
      u.gain = 1.0;
      return u;
    }(), nullptr);
    out.gain = tf.num(0) / unit.num(0);
  }
  return out;
}

Pilot::Pilot(const PilotSpec& spec, double dt_s) : spec_(spec), dt_(dt_s) {
  if (!(dt_s > 0)) throw InputError("stick rate", format_number(1.0 / dt_s), "must be > 0");
  if (spec.kind == PilotKind::ocm) {
    spec.validate();
    ocm_ = OcmPilotDynamics(spec.ocm, dt_s, spec.rate_window_s, spec.command_rms_rad, spec.remnant);
    linear_.name = "pilot ocm (no rational linear face)";
    return;
  }
  lti::TransferFunction tf = pilot_transfer_function(spec, nullptr);
  lti::StateSpace ss = lti::to_state_space(tf);
  ss.set_delay_s(0.0);
  n_ = ss.n_states();
  if (n_ > kMaxStates) throw InputError("pilot", to_string(spec.kind), "too many states");
  if (n_ > 0) {
    const lti::DiscreteStateSpace d = lti::c2d_zoh(ss, dt_s);
    Ad_ = d.Ad;
    Bd_ = d.Bd.col(0);
    Cd_ = d.Cd.row(0).transpose();
  }
  Dd_ = ss.D()(0, 0);
  linear_ = ss;
  linear_.set_delay_s(spec.delay_s);
  linear_.name = "pilot " + to_string(spec.kind);
  x_ = VecX::Zero(n_);
  tmp_ = VecX::Zero(n_);
  delay_ = DelayLine(dt_s, spec.delay_s + dt_s, 0.0, 0.0, DelayInterpolation::linear);
}

void Pilot::reset(std::uint64_t remnant_seed) {
  if (spec_.kind == PilotKind::ocm) ocm_.reset(remnant_seed);
  x_.setZero();
  k_ = 0;
  delay_.reset(0.0);
  saturated_ = false;
}

double Pilot::step(double e) {
  double y = 0;
  if (spec_.kind == PilotKind::ocm) {
    y = ocm_.step(e);
  } else {
    delay_.push(e);
    const double ed = delay_.value_at(static_cast<double>(k_) * dt_ - spec_.delay_s);
    ++k_;
    y = Dd_ * ed;
    if (n_ > 0) {
      with_state_count(n_, [&](auto size) {
        constexpr int N = decltype(size)::value;
        double* x = x_.data();
        double* t = tmp_.data();
        const double* c = Cd_.data();
        const double* b = Bd_.data();
        for_each_state<N>(n_, [&](int k) { y += c[k] * x[k]; });
        small_matvec_sized<N>(Ad_.data(), n_, x, t);
        for_each_state<N>(n_, [&](int k) { x[k] = t[k] + b[k] * ed; });
      });
    }
  }
  if (y > spec_.stick_limit || y < -spec_.stick_limit) {
    saturated_ = true;
    y = std::clamp(y, -spec_.stick_limit, spec_.stick_limit);
  }
  return y;
}

}  // namespace reckon::sim
