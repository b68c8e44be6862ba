# conduct: the test conduct of an evaluation (issue 14): session files, the
# randomised test matrices with warm-up, worst-case and reset points, WXYZ
# numbering, the delay build-up and its tau_d,max rule, where a session
# stands in its database (resume), and the ratings a pilot model can give.
reckon_module(conduct
  SOURCES session_file.cc schedule.cc buildup.cc model_rating.cc progress.cc
  DEPS reckon_studies reckon_hq reckon_compensate reckon_sim reckon_record reckon_common nlohmann_json::nlohmann_json)
add_subdirectory(test)
