# airframe: stability derivatives -> dimensional derivatives -> short-period
# models, literal factors, the Nelder-Mead fit, control-system blocks and the
# built-in aircraft catalogue (thesis Appendix A and G).
reckon_module(airframe
  SOURCES validate.cc derivatives.cc literal_factors.cc short_period.cc blocks.cc
          input_sign.cc aircraft.cc aircraft_toml.cc catalogue.cc literal_factor_fit.cc fmins.cc
          turbulence.cc gust.cc flying_qualities.cc
  DEPS reckon_lti reckon_common tomlplusplus::tomlplusplus NLopt::nlopt)
add_subdirectory(test)
