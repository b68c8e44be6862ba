reckon_test(link_test
  SOURCES codec_test.cc transport_test.cc emulation_test.cc
  DEPS reckon_link)
