#pragma once
// Unit conversions used at the edges (aircraft files). Inside the library
// everything is SI and radians (DESIGN.md, Conventions).
#include <numbers>

namespace reckon::airframe::units {

inline constexpr double rad_per_deg = std::numbers::pi / 180.0;
inline constexpr double m_per_ft = 0.3048;                 // exact
inline constexpr double kg_per_slug = 14.593902937206364;  // lbf s^2/ft in kg
inline constexpr double pa_per_psf = 47.880258980335840;   // lbf/ft^2 in Pa
inline constexpr double kg_m2_per_slug_ft2 = kg_per_slug * m_per_ft * m_per_ft;
inline constexpr double kg_m3_per_slug_ft3 = kg_per_slug / (m_per_ft * m_per_ft * m_per_ft);
inline constexpr double m_s_per_kt = 1852.0 / 3600.0;  // international knot
// The thesis's navion.m converts knots with a 6080 ft nautical mile.
inline constexpr double ft_per_nmi_thesis = 6080.0;
// Standard gravity. The thesis uses g = 32.2 ft/s^2 (eq. A.12, navion.m).
inline constexpr double g_thesis_ft_s2 = 32.2;
inline constexpr double g_m_s2 = g_thesis_ft_s2 * m_per_ft;

}  // namespace reckon::airframe::units
