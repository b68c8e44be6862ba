#include "link/link_emulator.h"

#include "common/error.h"

namespace reckon::link {

void EmulationConfig::validate() const {
  auto probability = [](const char* field, double p) {
    if (!(p >= 0.0 && p <= 1.0)) throw InputError(field, format_number(p), "must be a probability in [0, 1]");
  };
  probability("loss", loss);
  probability("duplicate", duplicate);
  if (!(jitter_s >= 0.0) || !std::isfinite(jitter_s))
    throw InputError("jitter_s", format_number(jitter_s), "must be finite and >= 0");
  if (max_in_flight < 1) throw InputError("max_in_flight", std::to_string(max_in_flight), "must be >= 1");
  if (!(quantum_s >= 0.0) || !std::isfinite(quantum_s))
    throw InputError("quantum_s", format_number(quantum_s), "must be finite and >= 0");
}

}  // namespace reckon::link
