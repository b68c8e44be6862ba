#pragma once
// The residual that output-error estimation minimises (output_error.h), on
// any scalar type: r_k = W (y_k measured - y_k model), W^T W = R^{-1}, so
// 1/2 sum |r|^2 = J. Ceres differentiates it automatically (ceres::Jet)
// through the candidate's exact discretisation (model_response.h); a header
// so that its test can compare that Jacobian with central differences.
#include <Eigen/Dense>
#include <array>
#include <cmath>
#include <vector>

#include "airframe/aircraft.h"
#include "identify/flight_data.h"
#include "identify/model_response.h"
#include "identify/output_error.h"

namespace reckon::identify {

using ParameterValues = std::array<double, kParameterCount>;  // in enum order

// Everything fixed about one estimation: the aircraft's mass, geometry and
// flight condition (CD0 too), the data and which outputs were measured.
struct OutputErrorExperiment {
  airframe::Aircraft aircraft;
  const FlightData* data = nullptr;
  bool theta = false, nz = false;
  int outputs() const { return 2 + (theta ? 1 : 0) + (nz ? 1 : 0); }

  template <class T>
  ShortPeriodCandidate<T> candidate(const std::array<T, kParameterCount>& v) const {
    const airframe::NondimensionalDerivatives& c = *aircraft.stability_derivatives;
    const airframe::MassProperties& m = *aircraft.mass_properties;
    const airframe::Geometry& g = *aircraft.geometry;
    const airframe::FlightCondition& f = aircraft.flight_condition;
    const airframe::DerivativeTerms<T> terms{v[0], T(c.CD0), v[1], v[2], v[5], v[3], v[4]};
    ShortPeriodCandidate<T> s;
    s.d = airframe::dimensional_terms(terms, f.dynamic_pressure_pa, g.wing_area_m2, g.chord_m, f.airspeed_m_s,
                                      m.mass_kg, m.Iyy_kg_m2);
    s.u0_m_s = f.airspeed_m_s;
    s.alpha_bias = v[6];
    s.q_bias = v[7];
    s.theta_bias = v[8];
    s.input_delay_s = v[9];
    s.nz_bias = v[10];
    return s;
  }

  // e = measured - model, outputs(alpha, q[, theta][, nz]) stacked per
  // sample into e[k * outputs() + i].
  template <class T, class Emit>
  void errors(const std::array<T, kParameterCount>& v, Emit&& emit) const {
    const FlightData& d = *data;
    const int n_out = outputs();
    simulate_candidate(candidate(v), d.elevator_rad, d.dt_s(), nz,
                       [&](std::size_t k, const T& a, const T& q, const T& th, const T& n) {
                         T e[4];
                         int i = 0;
                         e[i++] = T(d.alpha_rad[k]) - a;
                         e[i++] = T(d.q_rad_s[k]) - q;
                         if (theta) e[i++] = T(d.theta_rad[k]) - th;
                         if (nz) e[i++] = T(d.nz_g[k]) - n;
                         emit(k, n_out, e);
                       });
  }

  // The unweighted errors of double values, outputs x samples.
  Eigen::MatrixXd error_matrix(const ParameterValues& v) const {
    Eigen::MatrixXd E(outputs(), static_cast<Eigen::Index>(data->t_s.size()));
    errors<double>(v, [&](std::size_t k, int n_out, const double* e) {
      for (int i = 0; i < n_out; ++i) E(i, static_cast<Eigen::Index>(k)) = e[i];
    });
    return E;
  }
};

// The whitened errors as a Ceres dynamic cost functor: one parameter block
// of size 1 per estimated parameter (free_index: which entry of the values
// each sets), the others held at `fixed`.
struct WeightedOutputError {
  const OutputErrorExperiment* experiment = nullptr;
  ParameterValues fixed{};
  std::vector<int> free_index;
  Eigen::MatrixXd W;  // lower triangular, W^T W = R^{-1}

  int residual_count() const { return experiment->outputs() * static_cast<int>(experiment->data->t_s.size()); }

  template <class T>
  bool operator()(T const* const* p, T* r) const {
    std::array<T, kParameterCount> v;
    for (std::size_t i = 0; i < v.size(); ++i) v[i] = T(fixed[i]);
    for (std::size_t i = 0; i < free_index.size(); ++i) v[static_cast<std::size_t>(free_index[i])] = p[i][0];
    bool finite = true;
    experiment->errors<T>(v, [&](std::size_t k, int n_out, const T* e) {
      for (int i = 0; i < n_out; ++i) {
        T s = T(0.0);
        for (int j = 0; j <= i; ++j) s += T(W(i, j)) * e[j];
        finite = finite && std::isfinite(value_part(s));
        r[k * static_cast<std::size_t>(n_out) + static_cast<std::size_t>(i)] = s;
      }
    });
    return finite;
  }
};

}  // namespace reckon::identify
