#pragma once
// The charts flying-qualities engineers read these criteria on, written as
// PNG and SVG through gnuplot: the Bandwidth chart (omega_BW against tau_p
// with the category's Level boundaries) and the Neal-Smith chart (pilot
// compensation against closed-loop resonance with the Level regions), each
// configuration a trace across delay.
#include <filesystem>
#include <string>
#include <vector>

#include "hq/category.h"
#include "hq/neal_smith_levels.h"

namespace reckon::hq {

struct ChartTrace {
  std::string label;                 // e.g. "vra-105 (0-400 ms)"
  std::vector<double> x, y;          // one point per delay
  std::vector<double> delay_s;       // labels the first and last point
};

// Writes DIR/STEM.png and DIR/STEM.svg (and the gnuplot script and data
// beside them); returns the image paths. InputError when DIR cannot be
// created, NumericalError when gnuplot fails or is missing.
std::vector<std::filesystem::path> write_bandwidth_chart(const std::filesystem::path& dir, const std::string& stem,
                                                         const std::string& title, Category category,
                                                         const std::vector<ChartTrace>& traces);
std::vector<std::filesystem::path> write_neal_smith_chart(const std::filesystem::path& dir, const std::string& stem,
                                                          const std::string& title, const NealSmithBoundaries& b,
                                                          const std::vector<ChartTrace>& traces);

}  // namespace reckon::hq
