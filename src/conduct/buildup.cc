#include "conduct/buildup.h"

#include <algorithm>

#include "common/error.h"

namespace reckon::conduct {

double build_up_delay_ms(const BuildUpSpec& b, int step) { return b.start_ms + (step - 1) * b.step_ms; }

BuildUpState build_up_state(const BuildUpSpec& b, const std::vector<int>& pior_by_step) {
  BuildUpState s;
  for (std::size_t i = 0; i < pior_by_step.size(); ++i) {
    const int step = static_cast<int>(i + 1);
    if (pior_by_step[i] < 1 || pior_by_step[i] > 6)
      throw InputError("buildup.pior", std::to_string(pior_by_step[i]), "must be a PIO rating 1-6");
    if (pior_by_step[i] >= b.pior_limit) {
      s.finished = true;
      s.tau_d_max_ms = build_up_delay_ms(b, step);
      s.next_step = step + 1;
      return s;
    }
  }
  s.next_step = static_cast<int>(pior_by_step.size()) + 1;
  // A little slack so that 33.33 ms steps land on max_ms despite rounding.
  s.finished = build_up_delay_ms(b, s.next_step) > b.max_ms + 1e-6;
  return s;
}

SessionTauDMax session_tau_d_max(const std::vector<std::optional<double>>& pilot_tau_d_max_ms, int pilots_needed) {
  SessionTauDMax r;
  r.pilots_needed = pilots_needed;
  std::vector<double> reached;
  for (const auto& t : pilot_tau_d_max_ms)
    if (t) reached.push_back(*t);
  std::sort(reached.begin(), reached.end());
  r.pilots_reached = static_cast<int>(reached.size());
  if (pilots_needed >= 1 && r.pilots_reached >= pilots_needed) r.tau_d_max_ms = reached[static_cast<std::size_t>(pilots_needed - 1)];
  return r;
}

}  // namespace reckon::conduct
