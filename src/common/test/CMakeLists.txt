reckon_test(common_test SOURCES number_test.cc progress_test.cc DEPS reckon_common)
