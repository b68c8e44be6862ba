#include "identify/identified_aircraft.h"

#include <sstream>
#include <toml++/toml.h>

#include "common/error.h"

namespace reckon::identify {

std::string identified_aircraft_toml(const std::filesystem::path& source_toml, const OutputErrorResult& result,
                                     const std::string& name, const std::string& data_source) {
  toml::table root;
  try {
    root = toml::parse_file(source_toml.string());
  } catch (const toml::parse_error& e) {
    throw InputError("model", source_toml.string(), std::string("cannot be parsed: ") + std::string(e.description()));
  }
  const airframe::NondimensionalDerivatives& c = result.derivatives;
  toml::table sd;
  sd.insert("CL_alpha_per_rad", c.CL_alpha);
  sd.insert("CL_delta_e_per_rad", c.CL_delta_e);
  sd.insert("Cm_alpha_per_rad", c.Cm_alpha);
  sd.insert("Cm_q_per_rad", c.Cm_q);
  sd.insert("Cm_delta_e_per_rad", c.Cm_delta_e);
  sd.insert("Cm_alpha_dot_per_rad", c.Cm_alpha_dot);
  sd.insert("CD0", c.CD0);
  root.insert_or_assign("stability_derivatives", std::move(sd));
  root.insert_or_assign("sign", "body");  // the estimates are body-axis derivatives
  root.insert_or_assign("name", name);

  toml::table meta;
  meta.insert("identified_from", data_source);
  meta.insert("method", "output error (reckon identify derivatives)");
  for (const auto& p : result.parameters)
    if (p.estimated) meta.insert(parameter_name(p.parameter) + "_cramer_rao_sd", p.cramer_rao_sd);
  root.insert_or_assign("meta", std::move(meta));

  std::ostringstream out;
  out << "# Identified by reckon identify derivatives from " << data_source << "\n" << root << "\n";
  return out.str();
}

}  // namespace reckon::identify
