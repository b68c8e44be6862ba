reckon_test(lti_test
  SOURCES state_space_test.cc frequency_response_test.cc matrix_exponential_test.cc delayed_system_test.cc
          minimal_realisation_test.cc blas_threads_test.cc
  DEPS reckon_lti)
