#pragma once
// The study's files: DIR/study.json, DIR/report.html (self-contained: every
// plot inline as SVG, no script, no network, opens from a file), the plots as
// SVG and PNG in DIR/plots, and DIR/experiments/LOOP.toml, the simulation of
// each loop as `reckon sweep` reads it. Drawn from the study document alone
// (studies/study_json.h).
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace reckon::studies {

struct StudyFiles {
  std::filesystem::path report, json;
  std::vector<std::filesystem::path> plots;        // SVG and PNG
  std::vector<std::filesystem::path> experiments;  // TOML
};

// InputError "--out" when DIR cannot be created or written; NumericalError
// when gnuplot fails or is missing.
StudyFiles write_study(const std::filesystem::path& dir, const nlohmann::json& doc);

// The page for `doc` with the SVG figures of `plots_dir` inline (exposed for tests).
std::string study_html(const nlohmann::json& doc, const std::filesystem::path& plots_dir);

// The study's figures into `plots_dir`; returns the files written.
std::vector<std::filesystem::path> write_study_plots(const std::filesystem::path& plots_dir, const nlohmann::json& doc);

}  // namespace reckon::studies
