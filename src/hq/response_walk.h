#pragma once
// Walking a delayed system's frequency response upward with the phase
// continued (unwrapped) from low frequency, and refining crossings by root
// finding instead of reading them off the grid. Everything here needs only
// DelayedSystem::response(w) plus one bode() anchor at the lowest frequency,
// so compensated loops (sums of delayed paths) are handled like plain plants.
#include <complex>
#include <functional>
#include <optional>
#include <vector>

#include "lti/delayed_system.h"

namespace reckon::hq {
// The largest total delay of any path.
double max_path_delay_s(const lti::DelayedSystem& sys);
// The least: the delay every path shares.
double min_path_delay_s(const lti::DelayedSystem& sys);
// InputError ("model") for a response that is identically zero (every path's
// Markov parameters and feedthrough zero): no criterion can be read from it,
// and a walk on it would find no gain or phase to bound its steps.
void require_nonzero_response(const lti::DelayedSystem& sys);
}

namespace reckon::hq {

struct ResponseSample {
  double w_rad_s = 0.0;
  std::complex<double> g;  // G(jw)
  double mag_db = 0.0;
  double phase_deg = 0.0;  // unwrapped, continued from the lowest frequency
};

class ResponseWalk {
 public:
  using Response = std::function<std::complex<double>(double w_rad_s)>;
  // Starts at w_start_rad_s with the phase of sys.bode() there (continued
  // from w -> 0+ by lti). Throws InputError for w_start <= 0.
  ResponseWalk(const lti::DelayedSystem& sys, double w_start_rad_s);
  // Any response: `anchor_phase_deg` is the unwrapped phase at w_start and
  // max_delay_s the largest pure delay in it (bounds the step).
  ResponseWalk(Response g, double w_start_rad_s, double anchor_phase_deg, double max_delay_s);

  // The samples so far, increasing in frequency.
  const std::vector<ResponseSample>& samples() const { return samples_; }
  const ResponseSample& last() const { return samples_.back(); }
  std::size_t steps() const { return steps_; }
  // Appends samples until last().w_rad_s >= w_rad_s. Steps are adaptive:
  // no more than 2 deg of phase or 0.5 dB of gain between neighbours, so the
  // continued phase cannot skip a turn.
  void extend_to(double w_rad_s);
  // Appends one adaptive step. NumericalError when the response is not
  // finite, or when the walk has taken its cap of steps (kMaxSteps unless set) (a delay so large,
  // or a response so nearly zero, that the guards allow no progress).
  void step();
  static constexpr std::size_t kMaxSteps = 500000;
  // A walk that keeps only its ends (forget_between) may take more steps in
  // the same memory: the Nyquist count of a delayed loop up to 1e5 rad/s.
  void set_max_steps(std::size_t n) { max_steps_ = n; }
  // Drops every sample but the first and the last (a walk that only needs
  // its ends keeps its memory bounded).
  void forget_between();

  // The response at w continued from the neighbouring sample `from` (which
  // must be within one grid step of w): phase_deg = from.phase_deg +
  // arg(G(w)/G(from.w)).
  ResponseSample at(const ResponseSample& from, double w_rad_s) const;
  // Sample at any w inside the walked range (continued from the nearest
  // sample below it).
  ResponseSample at(double w_rad_s) const;

 private:
  ResponseSample make(double w, const ResponseSample& from) const;
  Response g_;
  double max_delay_s_ = 0.0;
  double ratio_ = 1.005;
  std::vector<ResponseSample> samples_;
  std::size_t steps_ = 0;
  std::size_t max_steps_ = kMaxSteps;
};

// A downward or upward crossing f(sample) = 0 between two neighbouring samples.
// f is evaluated on the continued response; the root is refined in log
// frequency with Brent's method to a relative tolerance of 1e-13.
double refine_crossing(const ResponseWalk& walk, const ResponseSample& a, const ResponseSample& b,
                       const std::function<double(const ResponseSample&)>& f);

}  // namespace reckon::hq
