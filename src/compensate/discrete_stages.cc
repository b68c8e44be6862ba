#include "compensate/discrete_stages.h"

#include <vector>

#include "common/error.h"
#include "compensate/display_law.h"
#include "compensate/station_state.h"

namespace reckon::compensate {

namespace {

DisplayOutput output(const StationFrame& f, double theta_pred, double horizon_s) {
  DisplayOutput o;
  o.theta_D_rad = f.theta_delayed_rad;
  o.theta_pred_rad = theta_pred;
  o.theta_shown_rad = theta_pred;
  o.horizon_s = horizon_s;
  o.stale = !f.fresh;
  o.link_lost = f.link_lost;
  return o;
}

// The StationFrame field of each model state, resolved once.
std::vector<FrameField> station_fields(const std::vector<std::string>& names) {
  std::vector<FrameField> fields;
  for (const auto& n : names) {
    if (n != "alpha" && n != "q" && n != "theta")
      throw InputError("compensator model state", n, "the station receives only alpha, q and theta; use observer or kalman");
    fields.push_back(frame_field(parse_station_state("compensator model state", n)));
  }
  return fields;
}

std::vector<FrameField> station_fields(const MeasuredStates& states) {
  std::vector<FrameField> fields;
  for (StationState s : states) fields.push_back(frame_field(s));
  return fields;
}

void read_fields(const StationFrame& f, const std::vector<FrameField>& fields, lti::Vector& into) {
  for (std::size_t i = 0; i < fields.size(); ++i) into(static_cast<Eigen::Index>(i)) = f.*fields[i];
}

class PassThrough final : public DiscreteCompensator {
 public:
  DisplayOutput step(const StationFrame& f) override { return output(f, f.theta_delayed_rad, 0.0); }
  void reset(const StationFrame&) override {}
};

class LeadLagStage final : public DiscreteCompensator {
 public:
  LeadLagStage(const LeadLag& d, double dt) : f_(d, dt) {}
  DisplayOutput step(const StationFrame& f) override { return output(f, f_.step(f.theta_delayed_rad), 0.0); }
  void reset(const StationFrame& f) override { f_.reset(f.theta_delayed_rad); }

 private:
  DiscreteLeadLag f_;
};

class VelocityStage final : public DiscreteCompensator {
 public:
  explicit VelocityStage(const VelocityPredictor& p) : f_(p), horizon_s_(p.options().delay_s) {}
  DisplayOutput step(const StationFrame& f) override {
    return output(f, f_.step(f.theta_delayed_rad, f.q_delayed_rad_s), horizon_s_);
  }
  void reset(const StationFrame& f) override { f_.reset(f.q_delayed_rad_s); }

 private:
  DiscreteVelocityPredictor f_;
  double horizon_s_;
};

class StateStage final : public DiscreteCompensator {
 public:
  StateStage(const StatePredictor& p, double dt) : f_(p, dt), x_(lti::Vector::Zero(p.model().n_states())) {
    std::vector<std::string> names;
    for (const auto& s : p.model().states) names.push_back(s.name);
    fields_ = station_fields(names);
  }
  DisplayOutput step(const StationFrame& f) override {
    // A stale frame: predict from the last good state (x_ keeps it).
    if (f.fresh) read_fields(f, fields_, x_);
    return output(f, f_.step(x_, f.stick), f_.horizon_s());
  }
  void reset(const StationFrame& f) override {
    // Memoryless but for the pitch integrated when predicting q.
    f_.reset(f.theta_delayed_rad);
    read_fields(f, fields_, x_);
  }
  bool horizon_adjustable() const override { return true; }
  void allow_horizon_changes(double max_horizon_s) override { f_.allow_horizon_changes(max_horizon_s); }
  void set_horizon_s(double tau_s) override { f_.set_horizon_s(tau_s); }

 private:
  DiscreteStatePredictor f_;
  std::vector<FrameField> fields_;
  lti::Vector x_;
};

class ObserverStage final : public DiscreteCompensator {
 public:
  ObserverStage(const ObserverPredictor& p, double dt)
      : f_(p, dt), fields_(station_fields(p.options().measured)), y_(lti::Vector::Zero(static_cast<Eigen::Index>(fields_.size()))) {}
  DisplayOutput step(const StationFrame& f) override {
    if (f.fresh) read_fields(f, fields_, y_);
    return output(f, f_.step(y_, f.stick, f.fresh), f_.horizon_s());
  }
  void reset(const StationFrame& f) override {
    read_fields(f, fields_, y_);
    f_.reset(y_, f.stick, f.theta_delayed_rad);
  }
  bool horizon_adjustable() const override { return true; }
  void allow_horizon_changes(double max_horizon_s) override { f_.allow_horizon_changes(max_horizon_s); }
  void set_horizon_s(double tau_s) override { f_.set_horizon_s(tau_s); }

 private:
  DiscreteObserverPredictor f_;
  std::vector<FrameField> fields_;
  lti::Vector y_;
};

class WashoutStage final : public DiscreteCompensator {
 public:
  // The display law with the boresight at 0 gives the washed-out difference
  // theta_bar - theta_B; the pilot is shown theta_D plus that (eq. 4.14).
  WashoutStage(std::unique_ptr<DiscreteCompensator> inner, const Washout& w, double dt)
      : inner_(std::move(inner)), law_(0.0, w, dt) {}
  DisplayOutput step(const StationFrame& f) override {
    DisplayOutput o = inner_ ? inner_->step(f) : output(f, f.theta_delayed_rad, 0.0);
    o.theta_shown_rad = f.theta_delayed_rad + law_.step(o.theta_pred_rad, f.theta_delayed_rad);  // eq. 4.15-4.17
    return o;
  }
  void reset(const StationFrame& f) override {
    double pred = f.theta_delayed_rad;
    if (inner_) {
      // The inner stage's steady prediction for the frame settles the washout.
      inner_->reset(f);
      pred = inner_->step(f).theta_pred_rad;
      inner_->reset(f);
    }
    law_.reset(pred, f.theta_delayed_rad);
  }
  bool horizon_adjustable() const override { return inner_ && inner_->horizon_adjustable(); }
  void allow_horizon_changes(double max_horizon_s) override {
    if (!inner_) DiscreteCompensator::allow_horizon_changes(max_horizon_s);
    inner_->allow_horizon_changes(max_horizon_s);
  }
  void set_horizon_s(double tau_s) override {
    if (!inner_) DiscreteCompensator::set_horizon_s(tau_s);
    inner_->set_horizon_s(tau_s);
  }

 private:
  std::unique_ptr<DiscreteCompensator> inner_;
  DisplayLaw law_;
};

class SeriesBlockStage final : public DiscreteCompensator {
 public:
  SeriesBlockStage(const SeriesBlock& b, double dt) : f_(b, dt) {}
  DisplayOutput step(const StationFrame& f) override { return output(f, f_.step(f.theta_delayed_rad), 0.0); }
  void reset(const StationFrame& f) override { f_.reset(f.theta_delayed_rad); }

 private:
  DiscreteSeriesBlock f_;
};

}  // namespace

std::unique_ptr<DiscreteCompensator> make_pass_through_stage() { return std::make_unique<PassThrough>(); }
std::unique_ptr<DiscreteCompensator> make_lead_lag_stage(const LeadLag& d, double dt_s) { return std::make_unique<LeadLagStage>(d, dt_s); }
std::unique_ptr<DiscreteCompensator> make_velocity_stage(const VelocityPredictor& d) { return std::make_unique<VelocityStage>(d); }
std::unique_ptr<DiscreteCompensator> make_state_stage(const StatePredictor& d, double dt_s) { return std::make_unique<StateStage>(d, dt_s); }
std::unique_ptr<DiscreteCompensator> make_observer_stage(const ObserverPredictor& d, double dt_s) {
  return std::make_unique<ObserverStage>(d, dt_s);
}
std::unique_ptr<DiscreteCompensator> make_washout_stage(std::unique_ptr<DiscreteCompensator> inner, const Washout& w, double dt_s) {
  return std::make_unique<WashoutStage>(std::move(inner), w, dt_s);
}
std::unique_ptr<DiscreteCompensator> make_series_block_stage(const SeriesBlock& b, double dt_s) {
  return std::make_unique<SeriesBlockStage>(b, dt_s);
}

}  // namespace reckon::compensate
