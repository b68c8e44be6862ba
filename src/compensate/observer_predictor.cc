#include "compensate/observer_predictor.h"

#include <cmath>

#include "common/error.h"
#include "common/small_matvec.h"
#include "lti/connect.h"
#include "lti/transfer_function.h"

namespace reckon::compensate {

lti::Matrix luenberger_gain(const lti::Matrix& A, const lti::Matrix& c, const Eigen::VectorXcd& poles) {
  const auto n = A.rows();
  if (c.rows() != 1 || c.cols() != n) throw InputError("observer output", std::to_string(c.rows()) + " rows", "Ackermann needs one measured output");
  if (poles.size() != n) throw InputError("observer poles", std::to_string(poles.size()), "need one pole per state (" + std::to_string(n) + ")");
  const lti::Vector p = lti::poly_from_roots(poles);  // descending, p(0) = 1
  // Observability matrix O = [c; cA; ...; cA^{n-1}].
  lti::Matrix O(n, n);
  lti::Matrix row = c;
  for (Eigen::Index i = 0; i < n; ++i) {
    O.row(i) = row;
    row = row * A;
  }
  Eigen::FullPivLU<lti::Matrix> lu(O);
  if (lu.rank() < n) throw InputError("observer", "rank " + std::to_string(lu.rank()), "the model is not observable from the measured output");
  // p(A) = A^n + p1 A^{n-1} + ... + pn I
  lti::Matrix pA = lti::Matrix::Zero(n, n);
  for (Eigen::Index k = 0; k <= n; ++k) pA = pA * A + p(k) * lti::Matrix::Identity(n, n);
  lti::Vector e = lti::Vector::Zero(n);
  e(n - 1) = 1.0;
  return pA * lu.solve(e);
}

Eigen::VectorXcd default_observer_poles(const lti::Matrix& A, double speed) {
  if (!std::isfinite(speed) || speed <= 0) throw InputError("speed", format_number(speed), "must be finite and > 0");
  Eigen::VectorXcd p = A.eigenvalues();
  for (Eigen::Index i = 0; i < p.size(); ++i) {
    if (std::abs(p(i)) < 0.5)
      p(i) = -speed;
    else
      p(i) = speed * std::complex<double>(-std::abs(p(i).real()), p(i).imag());
  }
  // Distinct real poles for Ackermann's conditioning: spread repeats.
  for (Eigen::Index i = 0; i < p.size(); ++i)
    for (Eigen::Index j = 0; j < i; ++j)
      if (std::abs(p(i) - p(j)) < 1e-9 && p(i).imag() == 0) p(i) *= 1.1;
  return p;
}

namespace {
lti::Matrix measured_rows(const lti::StateSpace& model, const MeasuredStates& states) {
  if (states.empty()) throw InputError("measure", "(none)", "an observer needs at least one measured state");
  lti::Matrix C(static_cast<Eigen::Index>(states.size()), model.n_states());
  for (std::size_t i = 0; i < states.size(); ++i) C.row(static_cast<Eigen::Index>(i)) = state_row(model, to_string(states[i]), "measure");
  return C;
}

StatePredictorOptions predictor_options(const ObserverPredictorOptions& o) {
  StatePredictorOptions p;
  p.delay_s = o.delay_s;
  p.predict = o.predict;
  p.input = o.input;
  return p;
}
}  // namespace

ObserverPredictor::ObserverPredictor(const lti::StateSpace& model, const lti::Matrix& L, const ObserverPredictorOptions& o)
    : predictor_(model, predictor_options(o)), options_(o), L_(L), Cm_(measured_rows(model, o.measured)) {
  if (L.rows() != model.n_states() || L.cols() != Cm_.rows())
    throw InputError("observer gain L", std::to_string(L.rows()) + "x" + std::to_string(L.cols()),
                     "must be " + std::to_string(model.n_states()) + "x" + std::to_string(Cm_.rows()));
  lti::require_finite(L, "observer gain L");
}

lti::Matrix ObserverPredictor::observer_A() const { return model().A() - L_ * Cm_; }

double ObserverPredictor::observer_input_delay_s() const { return options_.delay_s + model().delay_s(); }

lti::DelayedSystem ObserverPredictor::pilot_view(const lti::StateSpace& plant, double additional_delay_s) const {
  const lti::Matrix Kphi = predictor_.K_phi();
  const lti::Matrix Ao = observer_A();
  // Plant measurement: the same named states of the aircraft.
  lti::Matrix M(Cm_.rows(), plant.n_states());
  for (std::size_t i = 0; i < options_.measured.size(); ++i)
    M.row(static_cast<Eigen::Index>(i)) = state_row(plant, to_string(options_.measured[i]), "measure");
  lti::StateSpace from_stick(Ao, model().B(), Kphi, lti::Matrix::Zero(1, 1));
  lti::StateSpace plant_y(plant.A(), plant.B(), M, lti::Matrix::Zero(M.rows(), 1), plant.delay_s());
  lti::StateSpace from_y(Ao, L_, Kphi, lti::Matrix::Zero(1, L_.cols()));
  lti::StateSpace via_plant = lti::series(plant_y, from_y);
  lti::StateSpace now = static_gain(predictor_.K_gamma());
  if (predictor_.integrates()) {
    from_stick = lti::series(from_stick, integrator());
    via_plant = lti::series(via_plant, integrator());
    now = lti::series(now, integrator());
  }
  return lti::DelayedSystem({{from_stick, observer_input_delay_s()}, {via_plant, additional_delay_s}, {now, 0.0}});
}

DiscreteObserverPredictor::DiscreteObserverPredictor(const ObserverPredictor& p, double dt_s)
    : K_phi_(p.predictor().K_phi()),
      K_gamma_(p.predictor().K_gamma()),
      input_(p.options().input),
      integrate_(p.predictor().integrates()),
      dt_s_(dt_s),
      tau_s_(p.options().delay_s),
      model_delay_s_(p.model().delay_s()),
      A_(p.model().A()),
      B_(p.model().B()),
      K_(p.predictor().K()) {
  const auto n = p.model().n_states();
  // Model ZOH (Ad, Bd) so that a correct estimate stays correct, and the
  // frame gain Ld = int_0^dt e^{(A - L Cm) s} ds L, the zero-order-hold image
  // of the continuous gain: error dynamics Ad - Ld Cm ~ e^{(A - L Cm) dt}.
  const lti::DiscreteStateSpace dm = lti::c2d_zoh(lti::StateSpace(p.model().A(), p.model().B(), lti::Matrix::Identity(n, n),
                                                                  lti::Matrix::Zero(n, 1)), dt_s);
  const lti::DiscreteStateSpace dl = lti::c2d_zoh(
      lti::StateSpace(p.observer_A(), p.L(), lti::Matrix::Identity(n, n), lti::Matrix::Zero(n, p.L().cols())), dt_s);
  Ld_ = dl.Bd;
  Cm_ = p.Cm();
  Aopen_ = dm.Ad;
  Ad_ = dm.Ad - Ld_ * Cm_;
  Bu_ = dm.Bd;
  By_ = Ld_;
  xhat_ = lti::Vector::Zero(n);
  next_ = lti::Vector::Zero(n);
  N_ = static_cast<int>(std::llround(p.observer_input_delay_s() / dt_s));
  ring_.assign(static_cast<std::size_t>(N_) + 1, 0.0);
  const Eigen::FullPivLU<lti::Matrix> lu(lti::Matrix::Identity(n, n) - Ad_);
  if (lu.isInvertible()) rest_ = lu.inverse();
}

double DiscreteObserverPredictor::step(const lti::Vector& y, double stick, bool fresh) {
  const double u = input_.apply(stick);
  // The ring holds the last ring_.size() sticks; the one N frames ago
  // drives the observer (N = 0: this frame's).
  const std::size_t cap = ring_.size();
  ring_[head_] = u;
  const double u_delayed = ring_[(head_ + cap - static_cast<std::size_t>(N_)) % cap];
  head_ = (head_ + 1) % cap;
  // The prediction uses the estimate of the current (delayed) frame.
  const double z = K_phi_.row(0).dot(xhat_) + K_gamma_ * u;
  // next = (Ad or Aopen) xhat + Bu u_delayed [+ By y], by the small kernels
  // (Eigen's dynamic GEMV was most of this step's cost at n = 3..10).
  const int n = static_cast<int>(xhat_.size());
  double* next = next_.data();
  small_matvec((fresh ? Ad_ : Aopen_).data(), n, xhat_.data(), next);
  const double* bu = Bu_.data();
  for (int i = 0; i < n; ++i) next[i] += bu[i] * u_delayed;
  if (fresh) {
    for (Eigen::Index j = 0; j < By_.cols(); ++j) {
      const double yj = y(j);
      const double* col = By_.data() + j * n;
      for (int i = 0; i < n; ++i) next[i] += col[i] * yj;
    }
  }
  xhat_.swap(next_);
  if (!integrate_) return z;
  theta_ += dt_s_ * z;
  return theta_;
}

void DiscreteObserverPredictor::reset(double theta0) {
  xhat_.setZero();
  std::fill(ring_.begin(), ring_.end(), 0.0);
  head_ = 0;
  theta_ = theta0;
}

void DiscreteObserverPredictor::reset(const lti::Vector& y, double stick, double theta0) {
  reset(theta0);
  if (rest_.size() == 0) return;  // no fixed point: start at zero
  const double u = input_.apply(stick);
  std::fill(ring_.begin(), ring_.end(), u);
  // next = Bd u + Ld y, then xhat = (I - Ad_)^{-1} next, by the small kernels.
  const int n = static_cast<int>(xhat_.size());
  double* next = next_.data();
  const double* bu = Bu_.data();
  for (int i = 0; i < n; ++i) next[i] = bu[i] * u;
  for (Eigen::Index j = 0; j < By_.cols(); ++j) {
    const double yj = y(j);
    const double* col = By_.data() + j * n;
    for (int i = 0; i < n; ++i) next[i] += col[i] * yj;
  }
  small_matvec(rest_.data(), n, next, xhat_.data());
}

void DiscreteObserverPredictor::allow_horizon_changes(double max_horizon_s) {
  gains_ = HorizonGains(A_, B_, K_, max_horizon_s);
  const auto n_max = static_cast<std::size_t>(std::llround((max_horizon_s + model_delay_s_) / dt_s_));
  if (ring_.size() < n_max + 1) {
    // Keep the history in order, oldest first, in the larger ring.
    std::vector<double> grown(n_max + 1, 0.0);
    const std::size_t cap = ring_.size();
    for (std::size_t i = 0; i < cap; ++i) grown[grown.size() - cap + i] = ring_[(head_ + i) % cap];
    ring_.swap(grown);
    head_ = 0;
  }
}

void DiscreteObserverPredictor::set_horizon_s(double tau_s) {
  if (gains_.empty()) throw InputError("horizon_s", format_number(tau_s), "call allow_horizon_changes() first (it builds the gains table)");
  K_gamma_ = gains_.evaluate(tau_s, K_phi_);
  tau_s_ = tau_s;
  N_ = static_cast<int>(std::llround((tau_s + model_delay_s_) / dt_s_));
}

}  // namespace reckon::compensate
