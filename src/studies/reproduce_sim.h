#pragma once
// `reckon reproduce sim` as a study: thesis Section 5.5 (sim/reproduce.h)
// with the pilot chosen by name, an analysis pilot resolved through hq
// (studies/sim_pilots.h), and the thesis data folder by default.
#include <filesystem>
#include <string>

#include "sim/reproduce.h"

namespace reckon::studies {

// pilot: "crossover" | "neal-smith" (hq's Neal-Smith pilot) | "ocm" (hq's
// OCM pilot), chosen on the 183 ms loop; InputError "reproduce.pilot"
// otherwise. An empty data_dir reads the data folder's thesis/.
sim::Reproduction reproduce_sim(sim::ReproduceOptions options, const std::string& pilot,
                                      const std::filesystem::path& data_dir = {});

}  // namespace reckon::studies
