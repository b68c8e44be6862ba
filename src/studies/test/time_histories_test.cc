// One run's CSV: the header names every column with its unit, and the
// values are the history's in degrees and ft/s.
#include "studies/time_histories.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <numbers>
#include <sstream>
#include <string>

#include "common/error.h"

namespace reckon::studies {
namespace {

TEST(TimeHistoryCsv, ColumnsInDegreesAndFeetPerSecond) {
  sim::TimeHistory h;
  const double r = std::numbers::pi / 180;  // 1 deg
  h.t = {0.0, 0.5};
  h.theta_T = {0.0, 10 * r};
  h.theta_D = {0.0, 2 * r};
  h.theta_shown = {0.0, 3 * r};
  h.stick = {0.0, 0.25};
  h.elevator = {0.0, -4 * r};
  h.gust = {0.0, 0.3048 * 5};  // 5 ft/s
  h.theta = {0.0, 9 * r};
  h.alpha = {0.0, 1.5 * r};
  h.q = {0.0, -7 * r};
  h.nz = {0.0, 0.8};  // g, as the history holds it
  sim::Task task;
  task.label = "unit";
  const auto path = std::filesystem::temp_directory_path() / "reckon_studies_history.csv";
  write_time_history_csv(path.string(), h, task);
  std::ifstream in(path);
  std::string comment, header, first, second;
  std::getline(in, comment);
  std::getline(in, header);
  std::getline(in, first);
  std::getline(in, second);
  EXPECT_EQ(comment, "# task: unit");
  EXPECT_EQ(header, "t_s,theta_T_deg,theta_D_deg,theta_pred_deg,stick,elevator_deg,gust_ft_s,theta_deg,alpha_deg,q_deg_s,nz_g");
  double v[11];
  char comma;
  std::istringstream row(second);
  for (int k = 0; k < 11; ++k) {
    row >> v[k];
    if (k < 10) row >> comma;
  }
  const double want[11] = {0.5, 10, 2, 3, 0.25, -4, 5, 9, 1.5, -7, 0.8};
  for (int k = 0; k < 11; ++k) EXPECT_NEAR(v[k], want[k], 1e-8) << "column " << k;
  std::filesystem::remove(path);
  EXPECT_THROW(write_time_history_csv("/no/such/folder/x.csv", h, task), InputError);
}

}  // namespace
}  // namespace reckon::studies
