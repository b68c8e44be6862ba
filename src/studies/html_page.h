#pragma once
// The pieces of reckon's self-contained HTML reports (`reckon study`,
// `reckon reproduce all`): escaping, numbers from a JSON document, the page
// head with its one style sheet, and figures inlined from gnuplot's SVG (no
// script, no network; the page opens from a file).
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>

namespace reckon::studies::html {

std::string escape(const std::string& s);

// printf of a JSON number; "&ndash;" when it is null or not a number.
std::string number(const nlohmann::json& v, const char* format);

// <!DOCTYPE html> through <body>, with the reports' style sheet.
std::string page_head(const std::string& title, const std::string& extra_css = "");

// Numbered figures inlined from PLOTS_DIR/STEM.svg, each with its ids
// prefixed so that figures on one page do not collide.
class Figures {
 public:
  explicit Figures(std::filesystem::path plots_dir) : dir_(std::move(plots_dir)) {}
  // <figure> with the SVG and "Figure N. caption (also plots/STEM.png)";
  // a note in italics when the SVG is missing.
  std::string operator()(const std::string& stem, const std::string& caption);
  int count() const { return n_; }

 private:
  std::filesystem::path dir_;
  int n_ = 0;
};

}  // namespace reckon::studies::html
