// Loads the utility UAV from the installed catalogue and prints its pitch
// Bandwidth (MIL-STD-1797A, thesis eq. 2.14) at the baseline delay, as one
// JSON line with the data folder it read.
#include <cstdio>
#include <exception>
#include <nlohmann/json.hpp>

#include "airframe/catalogue.h"
#include "common/data_dir.h"
#include "hq/bandwidth.h"
#include "lti/delayed_system.h"

int main() {
  try {
    const auto uav = reckon::airframe::load_catalogue_aircraft("utility-uav");
    // No additional delay: the aircraft's own baseline delay only.
    const reckon::hq::BandwidthResult bw = reckon::hq::bandwidth(reckon::lti::DelayedSystem(uav.pilot_model(), 0.0));
    nlohmann::json out{{"data_dir", reckon::data_dir().string()},
                       {"omega_bw_rad_s", bw.omega_bw_rad_s ? nlohmann::json(*bw.omega_bw_rad_s) : nullptr},
                       {"tau_p_s", bw.tau_p_s ? nlohmann::json(*bw.tau_p_s) : nullptr}};
    std::puts(out.dump().c_str());
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "bandwidth_of_uav: %s\n", e.what());
    return 1;
  }
}
