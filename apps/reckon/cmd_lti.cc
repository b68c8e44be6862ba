// reckon lti c2d|kalman|step: the linear-systems core on a model file.
#include <cmath>
#include <cstdio>
#include <memory>

#include "cli_common.h"
#include "commands.h"
#include "common/error.h"
#include "lti/discretise.h"
#include "lti/model_json.h"
#include "lti/riccati.h"
#include "lti/time_response.h"
#include "model_input.h"

namespace reckon::cli {

using nlohmann::json;

void register_lti_commands(CLI::App& app) {
  auto* lti_cmd = app.add_subcommand("lti", "linear-systems tools on a model");
  lti_cmd->require_subcommand(1);

  // reckon lti c2d
  {
    auto* cmd = lti_cmd->add_subcommand("c2d", "zero-order-hold discretisation");
    auto opts = std::make_shared<ModelOptions>();
    opts->as_written = true;  // a linear-systems tool: the model as written
    auto rate = std::make_shared<double>(0.0);
    auto json_out = std::make_shared<bool>(false);
    opts->add_to(cmd);
    cmd->add_option("--rate", *rate, "sample rate, Hz")->required();
    cmd->add_flag("--json", *json_out, "print one JSON document");
    cmd->callback([=] {
      if (!std::isfinite(*rate) || *rate <= 0) throw InputError("--rate", format_number(*rate), "sample rate must be finite and > 0 Hz");
      const LoadedModel m = load_model(*opts);
      const lti::DiscreteStateSpace d = lti::c2d_zoh(m.sys, 1.0 / *rate);
      json doc = {{"name", m.name},
                  {"rate_hz", *rate},
                  {"dt_s", d.dt_s},
                  {"Ad", lti::matrix_to_json(d.Ad)},
                  {"Bd", lti::matrix_to_json(d.Bd)},
                  {"Cd", lti::matrix_to_json(d.Cd)},
                  {"Dd", lti::matrix_to_json(d.Dd)},
                  {"delay_s", m.sys.delay_s()},
                  {"delay_samples", m.sys.delay_s() * *rate}};
      require_finite(doc);
      if (*json_out) {
        print_json(doc);
        return;
      }
      std::printf("%s at %.6g Hz (zero-order hold)\n", m.name.c_str(), *rate);
      print_matrix("Ad", d.Ad);
      print_matrix("Bd", d.Bd);
      print_matrix("Cd", d.Cd);
      print_matrix("Dd", d.Dd);
    });
  }

  // reckon lti kalman
  {
    auto* cmd = lti_cmd->add_subcommand(
        "kalman", "continuous steady-state Kalman filter, process noise through B (eq. 5.8-5.9)");
    auto opts = std::make_shared<ModelOptions>();
    opts->as_written = true;  // a linear-systems tool: the model as written
    auto measure = std::make_shared<std::string>("all");
    auto q = std::make_shared<double>(0.0);
    auto r_text = std::make_shared<std::string>();
    auto json_out = std::make_shared<bool>(false);
    opts->add_to(cmd);
    cmd->add_option("--measure", *measure, "all (every state) or theta (the state named theta, else the last state)")->default_val("all");
    cmd->add_option("--q", *q, "process noise intensity E{ww'} (times I for several inputs)")->required();
    cmd->add_option("--r", *r_text, "measurement noise intensities R1[,R2,...], one per measurement")->required();
    cmd->add_flag("--json", *json_out, "print one JSON document");
    cmd->callback([=] {
      if (!std::isfinite(*q) || *q < 0) throw InputError("--q", format_number(*q), "must be finite and >= 0");
      const LoadedModel m = load_model(*opts);
      const auto n = m.sys.n_states();
      lti::Matrix C;
      if (*measure == "all") {
        C = lti::Matrix::Identity(n, n);
      } else if (*measure == "theta") {
        // The state named theta (aircraft models put actuator states after
        // it); a plain state-space file's last state otherwise.
        Eigen::Index theta = n - 1;
        for (Eigen::Index i = 0; i < n; ++i)
          if (m.sys.states[static_cast<std::size_t>(i)].name == "theta") theta = i;
        C = lti::Matrix::Zero(1, n);
        C(0, theta) = 1.0;
      } else {
        throw InputError("--measure", *measure, "must be 'all' or 'theta'");
      }
      const std::vector<double> r = parse_number_list("--r", *r_text);
      if (static_cast<Eigen::Index>(r.size()) != C.rows())
        throw InputError("--r", *r_text,
                         "need " + std::to_string(C.rows()) + " values, one per measurement (--measure " + *measure + ")");
      lti::Matrix R = lti::Matrix::Zero(C.rows(), C.rows());
      for (std::size_t i = 0; i < r.size(); ++i) {
        if (r[i] <= 0) throw InputError("--r[" + std::to_string(i) + "]", format_number(r[i]), "must be > 0");
        R(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(i)) = r[i];
      }
      const lti::Matrix Qn = *q * lti::Matrix::Identity(m.sys.n_inputs(), m.sys.n_inputs());
      const lti::KalmanResult k = lti::kalman_continuous(m.sys.A(), m.sys.B(), C, Qn, R);
      json doc = {{"name", m.name}, {"measure", *measure}, {"L", lti::matrix_to_json(k.L)}, {"P", lti::matrix_to_json(k.P)}};
      if (*json_out) {
        print_json(doc);
        return;
      }
      std::printf("%s: Kalman gain, measuring %s\n", m.name.c_str(), measure->c_str());
      print_matrix("L", k.L);
      print_matrix("P", k.P);
    });
  }

  // reckon lti step
  {
    auto* cmd = lti_cmd->add_subcommand("step", "unit step response and effective delay (thesis Figure 2.7)");
    auto opts = std::make_shared<ModelOptions>();
    opts->as_written = true;  // a linear-systems tool: the model as written
    auto delay = std::make_shared<double>(0.0);
    auto t_text = std::make_shared<std::string>();
    auto json_out = std::make_shared<bool>(false);
    opts->add_to(cmd);
    cmd->add_option("--delay", *delay, "additional delay on top of the model's own, s")->default_val(0.0);
    cmd->add_option("--t", *t_text, "times T1,T2,... s (non-decreasing, >= 0)")->required();
    cmd->add_flag("--json", *json_out, "print one JSON document");
    cmd->callback([=] {
      if (!std::isfinite(*delay) || *delay < 0) throw InputError("--delay", format_number(*delay), "delay must be finite and >= 0 s");
      const LoadedModel m = load_model(*opts);
      const std::vector<double> t = parse_number_list("--t", *t_text);
      for (double tk : t) check_range("--t", tk, {0, limits::duration_s.hi, false, "s", "a time within one pass"});
      const lti::Matrix y = lti::step_response(m.sys, t, *delay);
      json doc = {{"name", m.name}, {"t_s", t}, {"delay_s", *delay}, {"total_delay_s", m.sys.delay_s() + *delay}};
      if (y.rows() == 1) {
        doc["y"] = std::vector<double>(y.row(0).begin(), y.row(0).end());
      } else {
        doc["y"] = lti::matrix_to_json(y);
      }
      try {
        doc["effective_delay_s"] = lti::effective_delay_s(m.sys, *delay);
      } catch (const std::exception& e) {
        doc["effective_delay_s"] = nullptr;
        doc["effective_delay_note"] = e.what();
      }
      require_finite(doc);
      if (*json_out) {
        print_json(doc);
        return;
      }
      std::printf("%s: unit step, total delay %.4g s\n%12s %14s\n", m.name.c_str(), m.sys.delay_s() + *delay, "t_s", "y");
      for (std::size_t k = 0; k < t.size(); ++k) std::printf("%12.6g %14.8g\n", t[k], y(0, static_cast<Eigen::Index>(k)));
      if (doc["effective_delay_s"].is_null())
        std::printf("effective delay: undefined (%s)\n", doc["effective_delay_note"].get<std::string>().c_str());
      else
        std::printf("effective delay: %.6g s\n", doc["effective_delay_s"].get<double>());
    });
  }
}

}  // namespace reckon::cli
