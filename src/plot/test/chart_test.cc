// plot::Figure: the script carries every point, the SVG gnuplot draws from it
// has one path per series, ids are made unique per figure when inlined, and
// bad series are refused.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <map>
#include <regex>
#include <set>
#include <sstream>

#include "common/error.h"
#include "plot/chart.h"

namespace reckon::plot {
namespace {

namespace fs = std::filesystem;

Figure two_panels() {
  Figure f;
  f.title = "t";
  Panel a;
  a.xlabel = "x";
  a.ylabel = "y";
  Series s;
  s.label = "square";
  for (int i = 0; i <= 10; ++i) {
    s.x.push_back(i);
    s.y.push_back(i * i);
  }
  a.series.push_back(s);
  a.rules.push_back({50.0, "half"});
  Panel b = a;
  b.log_x = true;
  b.series[0].label = "again";
  b.series[0].x[0] = 0.5;
  f.panels = {a, b};
  return f;
}

TEST(Chart, ScriptHoldsEveryPointAndPanel) {
  const std::string gp = figure_script(two_panels(), "svg", "out.svg");
  EXPECT_NE(gp.find("$d_0_0 << EOD\n0 0\n1 1\n2 4\n"), std::string::npos) << gp;
  EXPECT_NE(gp.find("10 100\nEOD"), std::string::npos);
  EXPECT_NE(gp.find("set multiplot layout 2,1"), std::string::npos);
  EXPECT_NE(gp.find("set logscale x"), std::string::npos);
  EXPECT_NE(gp.find("50 with lines"), std::string::npos);  // the rule
}

TEST(Chart, WritesSvgAndPngAndInlinesWithUniqueIds) {
  const fs::path dir = fs::temp_directory_path() / "reckon_chart_test";
  fs::remove_all(dir);
  const FigureFiles f = write_figure(dir, "fig", two_panels());
  ASSERT_TRUE(fs::exists(f.svg) && fs::exists(f.png));
  std::ifstream png(f.png, std::ios::binary);
  char magic[4] = {};
  png.read(magic, 4);
  EXPECT_EQ(std::string(magic + 1, 3), "PNG");
  std::stringstream ss;
  ss << std::ifstream(f.svg).rdbuf();
  const std::string svg = ss.str();
  EXPECT_NE(svg.find("square"), std::string::npos);  // the key names the series
  const std::string in = inline_svg(svg, "f7_");
  EXPECT_EQ(in.rfind("<svg", 0), 0u);  // prolog and DOCTYPE gone
  EXPECT_EQ(in.find("<?xml"), std::string::npos);
  EXPECT_EQ(in.find("id='gp"), std::string::npos);  // every gnuplot id prefixed
  EXPECT_NE(in.find("id='f7_"), std::string::npos);
}

// Two series with the same points (a compensator that changes nothing): each
// keeps its own marker shape and colour, so at every point gnuplot's SVG
// draws two different glyphs, and the key shows both markers.
TEST(Chart, CoincidentSeriesKeepDistinctMarkers) {
  EXPECT_NE(series_marker(2).point_type, series_marker(3).point_type);
  EXPECT_NE(series_marker(2).size, series_marker(3).size);
  EXPECT_NE(series_colour(2), series_colour(3));
  Figure f;
  Panel p;
  for (int k = 0; k < 2; ++k) {
    Series s;
    s.label = k ? "kalman" : "predictor";
    s.x = {1, 2, 3, 4, 5};
    s.y = {0.1, 0.2, 0.15, 0.3, 0.25};
    s.style = "linespoints";
    s.color = series_colour(static_cast<std::size_t>(k));
    p.series.push_back(s);
  }
  f.panels = {p};
  const std::string gp = figure_script(f, "svg", "x.svg");
  EXPECT_NE(gp.find(marker_options(0) + " title \"predictor\""), std::string::npos) << gp;
  EXPECT_NE(gp.find(marker_options(1) + " title \"kalman\""), std::string::npos) << gp;
  const fs::path dir = fs::temp_directory_path() / "reckon_chart_markers";
  fs::remove_all(dir);
  const FigureFiles files = write_figure(dir, "coincident", f);
  std::stringstream ss;
  ss << std::ifstream(files.svg).rdbuf();
  const std::string svg = ss.str();
  // <use xlink:href='#gpPtN' transform='translate(X,Y) scale(S)' color='...'/>, one per drawn point.
  const std::regex use("<use xlink:href='#gpPt([0-9]+)' transform='translate\\(([0-9.]+),([0-9.]+)\\) scale\\(([0-9.]+)\\)'");
  std::map<std::string, std::set<std::string>> glyphs_at;  // position -> glyph id and scale
  for (auto it = std::sregex_iterator(svg.begin(), svg.end(), use); it != std::sregex_iterator(); ++it)
    glyphs_at[(*it)[2].str() + "," + (*it)[3].str()].insert((*it)[1].str() + "@" + (*it)[4].str());
  int doubled = 0, single = 0;
  for (const auto& [where, glyphs] : glyphs_at) (glyphs.size() == 2 ? doubled : single) += 1;
  EXPECT_EQ(doubled, 5) << "every data point should carry both markers";
  EXPECT_EQ(single, 2) << "the key should show each series' marker once";
}

TEST(Chart, EmptyPanelIsDrawnNotRefused) {
  Figure f;
  Panel p;
  Series s;
  s.label = "undefined";
  s.x = {0, 1};
  s.y = {std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::quiet_NaN()};
  p.series = {s};
  f.panels = {p};
  const fs::path dir = fs::temp_directory_path() / "reckon_chart_empty";
  EXPECT_NO_THROW(write_figure(dir, "empty", f));
}

TEST(Chart, MismatchedSeriesIsRefusedNamingIt) {
  Figure f = two_panels();
  f.panels[0].series[0].y.pop_back();
  try {
    figure_script(f, "svg", "x.svg");
    FAIL() << "accepted x and y of different lengths";
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), "plot.series");
    EXPECT_EQ(e.value(), "square");
  }
}

}  // namespace
}  // namespace reckon::plot
