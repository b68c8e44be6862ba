// Time per discrete step of the compensators through the spec (the station
// and batch-simulation path): compensate_bench [frames]
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "airframe/catalogue.h"
#include "compensate/spec.h"

int main(int argc, char** argv) {
  using namespace reckon;
  const int frames = argc > 1 ? std::atoi(argv[1]) : 2000000;
  const auto ac = airframe::load_catalogue_aircraft("utility-uav");
  const compensate::SpecContext ctx{ac.pilot_model(), ac, {}};
  for (const char* spec : {"leadlag:delay=0.2", "velocity:delay=0.2", "predictor:delay=0.2", "predictor:delay=0.2,deadband=on+washout:tau=1",
                           "observer:delay=0.2", "kalman:measure=theta,delay=0.2", "kalman:measure=alpha-q-theta-kalman,delay=0.2"}) {
    auto d = compensate::parse_compensator_spec(spec, ctx)->discretise(1.0 / 30, 0.2);
    compensate::StationFrame f;
    double sink = 0;
    const auto t0 = std::chrono::steady_clock::now();
    for (int k = 0; k < frames; ++k) {
      f.stick = static_cast<double>(k % 97) * 1e-3;
      f.theta_delayed_rad = sink * 1e-9;
      f.q_delayed_rad_s = f.alpha_delayed_rad = static_cast<double>(k % 13) * 1e-4;
      sink += d->step(f).theta_shown_rad;
    }
    const double ns = std::chrono::duration<double, std::nano>(std::chrono::steady_clock::now() - t0).count() / static_cast<double>(frames);
    std::printf("%-50s %8.1f ns/step  (checksum %.3g)\n", spec, ns, sink);
  }
}
