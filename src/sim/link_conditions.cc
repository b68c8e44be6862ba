#include "sim/link_conditions.h"

#include "common/error.h"

namespace reckon::sim {

void LinkConditions::validate() const {
  for (const Interval& d : dropouts)
    if (!std::isfinite(d.start_s) || !std::isfinite(d.end_s) || !(d.end_s > d.start_s))
      throw InputError("link.dropouts", format_number(d.start_s) + ".." + format_number(d.end_s), "each dropout needs finite start < end");
  if (!(link_timeout_s > 0) || !std::isfinite(link_timeout_s))
    throw InputError("link.timeout_s", format_number(link_timeout_s), "must be finite and > 0");
  if (!std::isnan(fixed_horizon_s) && !(fixed_horizon_s >= 0 && fixed_horizon_s <= max_horizon_s))
    throw InputError("link.fixed_horizon_s", format_number(fixed_horizon_s), "must be in [0, max_horizon_s]");
  if (!(tracking_gain > 0 && tracking_gain <= 1)) throw InputError("link.tracking_gain", format_number(tracking_gain), "must be in (0, 1]");
  if (!(latency_noise_s >= 0) || !std::isfinite(latency_noise_s))
    throw InputError("link.latency_noise_s", format_number(latency_noise_s), "must be finite and >= 0");
  if (!(stamp_resolution_s >= 0) || !std::isfinite(stamp_resolution_s))
    throw InputError("link.stamp_resolution_s", format_number(stamp_resolution_s), "must be finite and >= 0");
  if (!std::isfinite(horizon_offset_s) || std::abs(horizon_offset_s) > max_horizon_s)
    throw InputError("link.horizon_offset_s", format_number(horizon_offset_s), "must be finite, |offset| <= max_horizon_s");
  if (!(max_horizon_s > 0 && max_horizon_s <= 10)) throw InputError("link.max_horizon_s", format_number(max_horizon_s), "must be in (0, 10] s");
  if (added_delay && added_delay->max_s() > max_horizon_s)
    throw InputError("link.delay", format_number(added_delay->max_s()) + " s peak", "exceeds link.max_horizon_s (" + format_number(max_horizon_s) + " s)");
}

}  // namespace reckon::sim
