#pragma once
// A figure of line charts (one or more panels stacked), drawn by gnuplot to
// PNG and SVG. The plot module knows nothing of aircraft: callers hand it
// named series of numbers (Bode, Nichols, time histories, ratings against
// delay); the data travel inside the script as gnuplot data blocks, so a
// figure is one script and no side files.
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace reckon::plot {

struct Series {
  std::string label;
  std::vector<double> x, y;  // same length; NaN leaves a gap
  std::vector<double> y_error;  // empty, or one half-width per point: drawn as error bars
  std::string style = "lines";  // gnuplot "with" text: lines, linespoints, points, steps
  std::string dash;             // "" solid, or a gnuplot dt number ("2")
  std::string color;            // "" gnuplot's cycle, else an rgb name/hex
  double width = 2.0;
};

// How the i-th series of a chart is told apart (cycling), so that series
// whose points coincide (two compensators that agree at a delay) still show:
// its own marker shape and size - a small filled dot first, then open shapes
// whose sizes differ enough that one rings or crosses the other - and its
// own colour from a palette of dark, distinct hues (black, red, blue,
// green, purple, orange, brown).
struct Marker {
  int point_type = 7;  // gnuplot pt: 7 dot, 4 square, 8 triangle, 12 diamond, 6 circle, 10 inverted triangle
  double size = 1.0;   // gnuplot ps
};
Marker series_marker(std::size_t index);
std::string series_colour(std::size_t index);  // "#rrggbb"
// " pt N ps S" for a gnuplot plot item.
std::string marker_options(std::size_t index);

// A straight line across a panel, e.g. a Level boundary at HQR 3.5.
struct Rule {
  double y = 0.0;
  std::string label;
};

struct Panel {
  std::string xlabel, ylabel;
  bool log_x = false;
  std::optional<double> x_min, x_max, y_min, y_max;
  std::vector<Series> series;
  std::vector<Rule> rules;
};

struct Figure {
  std::string title;
  int width_px = 900, height_px = 600;
  std::vector<Panel> panels;  // stacked top to bottom
};

struct FigureFiles {
  std::filesystem::path png, svg;
};

// The gnuplot script for `fig` on `terminal` ("svg" or "png") writing `output`.
std::string figure_script(const Figure& fig, const std::string& terminal, const std::filesystem::path& output);

// Writes DIR/STEM.svg and DIR/STEM.png. InputError "plot.dir" when the
// folder cannot be created or a series' x and y differ in length
// ("plot.series"); NumericalError when gnuplot fails or is missing.
FigureFiles write_figure(const std::filesystem::path& dir, const std::string& stem, const Figure& fig);

// Gnuplot's SVG as an element to put inside an HTML page: the XML prolog
// and DOCTYPE removed and every id (and reference to it) prefixed with
// `id_prefix`, so several figures on one page do not share ids.
std::string inline_svg(const std::string& svg_text, const std::string& id_prefix);

}  // namespace reckon::plot
