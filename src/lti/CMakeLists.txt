reckon_module(lti
  SOURCES state_space.cc transfer_function.cc connect.cc frequency_response.cc pade.cc
          matrix_exponential.cc discretise.cc time_response.cc analysis.cc riccati.cc lyapunov.cc slicot.cc minimal_realisation.cc system_balancing.cc blas_threads.cc
          model_json.cc delayed_system.cc
  DEPS reckon_common Eigen3::Eigen reckon_slicot nlohmann_json::nlohmann_json)
add_subdirectory(test)
