#pragma once
// Frame timing statistics (issue 13 items 3 and 9): per-frame times kept in
// a buffer reserved for the pass, summarised after it.
#include <algorithm>
#include <cstddef>
#include <vector>

namespace reckon::station {

struct TimingSummary {
  std::size_t n = 0;
  double median = 0, p99 = 0, max = 0, mean = 0;
};

class TimingSeries {
 public:
  void reserve(std::size_t n) { v_.reserve(n); }
  // No allocation while within the reserved size.
  void add(double x) { v_.push_back(x); }
  std::size_t size() const { return v_.size(); }
  const std::vector<double>& values() const { return v_; }
  TimingSummary summary() const {
    TimingSummary s;
    s.n = v_.size();
    if (v_.empty()) return s;
    std::vector<double> w = v_;
    std::sort(w.begin(), w.end());
    auto at = [&](double q) { return w[std::min(w.size() - 1, static_cast<std::size_t>(q * static_cast<double>(w.size() - 1) + 0.5))]; };
    s.median = at(0.5);
    s.p99 = at(0.99);
    s.max = w.back();
    double sum = 0;
    for (double x : w) sum += x;
    s.mean = sum / static_cast<double>(w.size());
    return s;
  }

 private:
  std::vector<double> v_;
};

}  // namespace reckon::station
