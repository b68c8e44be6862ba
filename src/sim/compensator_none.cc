// Built when the compensate module is not part of the build.
#include "common/error.h"
#include "sim/experiment.h"

namespace reckon::sim {

bool compensators_available() { return false; }

CompensatorHook make_compensator_hook(const std::string& spec, const airframe::Aircraft&,
                                      const std::filesystem::path&) {
  throw InputError("compensator.spec", spec, "this build has no compensate module");
}

}  // namespace reckon::sim
