#pragma once
// Figures 5.1-5.8 of the thesis: average CHR, PIOR, RMSTE (and RMSDE) against
// additional delay, baseline against predictor, with 90 % confidence
// intervals (odd figures) or min/max bars (even figures). Drawn by gnuplot
// into PNG and SVG.
#include <filesystem>
#include <string>
#include <vector>

namespace reckon::stats {

struct FigureFile {
  std::string figure;  // "5.1"
  std::string title;
  std::vector<std::filesystem::path> files;  // .png, .svg, plus the .dat and .gp written for them
};

// Writes the figures into out_dir (created if missing). Throws InputError if
// gnuplot cannot be run.
std::vector<FigureFile> write_thesis_figures(const std::filesystem::path& thesis_dir, const std::filesystem::path& out_dir,
                                             const std::string& gnuplot = "gnuplot");

}  // namespace reckon::stats
