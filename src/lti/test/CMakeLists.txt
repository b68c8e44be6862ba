reckon_test(lti_test
  SOURCES state_space_test.cc frequency_response_test.cc matrix_exponential_test.cc delayed_system_test.cc
          minimal_realisation_test.cc system_balancing_test.cc blas_threads_test.cc lyapunov_test.cc riccati_newton_test.cc
  DEPS reckon_lti)
# The Lyapunov solver is compared live with Octave's lyap/dlyap when the
# control package's Octave is installed (scripts/setup.sh installs it).
find_program(RECKON_OCTAVE_CLI octave-cli octave)
if(RECKON_BUILD_TESTS AND RECKON_OCTAVE_CLI)
  target_compile_definitions(lti_test PRIVATE RECKON_OCTAVE="${RECKON_OCTAVE_CLI}")
endif()
