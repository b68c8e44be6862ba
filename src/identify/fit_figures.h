#pragma once
// The figures a flight-test engineer checks an identification by, drawn
// through plot::Figure (gnuplot; SVG and PNG):
// - identification.{svg,png}: measured and identified-model time histories
//   of alpha, q, theta and n_z (those measured), the elevator below (thesis
//   Figure G.1's model-response overlays);
// - loes.{svg,png}: the higher-order system's gain and phase on the fit grid
//   against the fitted LOES's (Bode magnitude and phase, MIL-STD-1797A's
//   equivalent-system match).
#include <filesystem>
#include <string>
#include <vector>

#include "identify/flight_data.h"
#include "identify/loes.h"
#include "identify/model_response.h"

namespace reckon::identify {

// The files written (svg, png); InputError "plot.dir" when the folder
// cannot be made, NumericalError when gnuplot fails (plot/chart.h).
std::vector<std::filesystem::path> write_identification_figure(const std::filesystem::path& dir,
                                                               const std::string& title, const FlightData& measured,
                                                               const ModelResponse& model);
std::vector<std::filesystem::path> write_loes_figure(const std::filesystem::path& dir, const std::string& title,
                                                     const LoesFit& fit);

}  // namespace reckon::identify
