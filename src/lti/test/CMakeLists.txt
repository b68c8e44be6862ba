reckon_test(lti_test
  SOURCES state_space_test.cc
  DEPS reckon_lti)
