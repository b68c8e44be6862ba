#pragma once
// The delay build-up (Objective 1, MOP 1; Sections 4.5.2.3 and 5.1.2): the
// added delay rises by step_ms per pass until the pilot gives a PIO rating
// of pior_limit (5) or more; that delay is the pilot's tau_d,max. The
// session's tau_d,max is "the additional time delay that three of the six
// RPs gave a PIO rating of 5 or higher": the smallest delay at which
// pilots_needed pilots had reached the limit, i.e. the pilots_needed-th
// smallest of the pilots' tau_d,max (Table F.1's 166-266 ms give 200 ms).
#include <optional>
#include <vector>

#include "conduct/session_file.h"

namespace reckon::conduct {

struct BuildUpState {
  int next_step = 1;                 // the step to fly next (1-based)
  bool finished = false;             // the limit was reached, or the next step passes max_ms
  std::optional<double> tau_d_max_ms;  // the delay of the step that reached the limit
};

// From the PIO ratings of the steps flown so far, in order (step 1 first).
BuildUpState build_up_state(const BuildUpSpec& b, const std::vector<int>& pior_by_step);
// The delay of step k (1-based).
double build_up_delay_ms(const BuildUpSpec& b, int step);

struct SessionTauDMax {
  std::optional<double> tau_d_max_ms;  // empty: fewer than pilots_needed pilots reached the limit
  int pilots_reached = 0;              // pilots whose build-up reached the limit
  int pilots_needed = 3;
};

// The rule across pilots; `pilot_tau_d_max_ms` holds one entry per pilot
// who flew the build-up (empty: the limit was not reached within max_ms).
SessionTauDMax session_tau_d_max(const std::vector<std::optional<double>>& pilot_tau_d_max_ms, int pilots_needed);

}  // namespace reckon::conduct
