#pragma once
// Tracking tasks (issue 5 item 4): a pitch command theta_T(t) as a table
// (time, command, segment type), linearly interpolated; a step is two rows at
// the same time. Task files live in data/tasks (CSV with '#' header lines):
//
//   # name: mil1797a-1a
//   # label: SYNTHETIC stand-in, not the MIL-STD-1797A sequence
//   # synthetic: true
//   time_s,command_deg,segment
//   0,0,hold
//   5,0,step
//   5,2,hold
//   ...
//
// `label` is printed by every output that uses the task. Dropping in the real
// MIL-STD-1797A sequence is a one-file change (replace the CSV, set
// synthetic: false and its label).
//
// Built-in generated tasks: smoothed_step (first half of 1 - cos, thesis
// 3.2.2), gust_rejection (zero command), sum_of_sines, and the OCM's task
// ocm_forcing: a zero table plus random forcing (forcing.h), a new draw per
// run from the run's `task` stream.
#include <filesystem>
#include <string>
#include <vector>

namespace reckon::sim {

struct Task {
  std::string name;
  std::string label;       // shown in outputs
  bool synthetic = false;  // true for the stand-in MIL-STD-1797A sequences
  std::string source;      // file path or "built-in"
  std::vector<double> t_s;
  std::vector<double> command_rad;
  std::vector<std::string> segment;  // per row: hold | step | ramp | ...
  // Random forcing added to the table (forcing.h); 0: none.
  double forcing_bandwidth_rad_s = 0.0;  // omega_w
  double forcing_sigma_rad = 0.0;        // its standard deviation

  double duration_s() const { return t_s.empty() ? 0.0 : t_s.back(); }
  // theta_T(t): linear between rows; the last value after the end. At a step
  // (two rows at one time) the later row wins.
  double command_at(double t_s) const;
  // Times and sizes of the steps (rows that repeat the previous time).
  struct StepEvent {
    double t_s, from_rad, to_rad;
  };
  std::vector<StepEvent> steps() const;
  void validate() const;  // InputError naming the row for bad data
};

// Reads a task file. InputError naming the file, line and column.
Task load_task_file(const std::filesystem::path& path);
// data_dir()/tasks
std::filesystem::path task_dir();
// A file in task_dir() by stem (e.g. "mil1797a-1a").
Task load_named_task(const std::string& name);
std::vector<std::string> task_names();

Task smoothed_step_task(double amplitude_rad, double omega_rad_s, double start_s, double duration_s);
Task gust_rejection_task(double duration_s);
// The OCM's command: Butterworth-filtered white noise of bandwidth omega_w
// and standard deviation sigma (thesis 2.4.3).
Task ocm_forcing_task(double sigma_rad, double bandwidth_rad_s, double duration_s);
Task sum_of_sines_task(const std::vector<double>& amplitudes_rad, const std::vector<double>& omegas_rad_s,
                       double duration_s);

}  // namespace reckon::sim
