#include "studies/html_page.h"

#include <cstdio>
#include <fstream>
#include <sstream>

#include "plot/chart.h"

namespace reckon::studies::html {

std::string escape(const std::string& s) {
  std::string o;
  for (char c : s) {
    switch (c) {
      case '&': o += "&amp;"; break;
      case '<': o += "&lt;"; break;
      case '>': o += "&gt;"; break;
      case '"': o += "&quot;"; break;
      default: o += c;
    }
  }
  return o;
}

std::string number(const nlohmann::json& v, const char* format) {
  if (!v.is_number()) return "&ndash;";
  char b[64];
  std::snprintf(b, sizeof b, format, v.get<double>());
  return b;
}

std::string page_head(const std::string& title, const std::string& extra_css) {
  return "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n<title>" + escape(title) +
         "</title>\n<style>\n"
         "body{font-family:sans-serif;max-width:1000px;margin:2em auto;padding:0 1em;color:#222;line-height:1.4}\n"
         "table{border-collapse:collapse;margin:0.5em 0 1em}td,th{border:1px solid #bbb;padding:2px 6px;text-align:right}\n"
         "th{background:#eee}td.l,th.l{text-align:left}.summary{background:#f4f8ff;border:1px solid #9bd;padding:0.5em 1em}\n"
         "figure{margin:1em 0}figure svg{max-width:100%;height:auto}figcaption{font-size:90%;color:#444}\n"
         ".note{font-size:90%;color:#444}code{background:#f3f3f3;overflow-wrap:anywhere}\n" +
         extra_css + "</style>\n</head>\n<body>\n";
}

std::string Figures::operator()(const std::string& stem, const std::string& caption) {
  std::ifstream in(dir_ / (stem + ".svg"));
  if (!in) return std::string("<p><i>(figure ") + escape(stem) + " missing)</i></p>\n";
  std::stringstream ss;
  ss << in.rdbuf();
  ++n_;
  return "<figure>" + plot::inline_svg(ss.str(), "f" + std::to_string(n_) + "_") + "<figcaption>Figure " +
         std::to_string(n_) + ". " + escape(caption) + " (also plots/" + escape(stem) + ".png)</figcaption></figure>\n";
}

}  // namespace reckon::studies::html
