#include "studies/reproduce_sim.h"

#include "common/data_dir.h"
#include "common/error.h"
#include "studies/sim_pilots.h"

namespace reckon::studies {

namespace sm = reckon::sim;

sm::Reproduction reproduce_sim(sm::ReproduceOptions o, const std::string& pilot, const std::filesystem::path& data_dir) {
  if (pilot == "neal-smith") o.pilot_request.kind = sm::PilotRequestKind::neal_smith_analysis;
  else if (pilot == "ocm") o.pilot_request.kind = sm::PilotRequestKind::ocm;
  else if (pilot != "crossover") throw InputError("reproduce.pilot", pilot, "must be crossover, neal-smith or ocm");
  o.pilot_resolver = sim_pilot_resolver();
  const std::filesystem::path dir = data_dir.empty() ? reckon::data_dir() / "thesis" : data_dir;
  return sm::reproduce_section55(o, dir);
}

}  // namespace reckon::studies
