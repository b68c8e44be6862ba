#pragma once
// The station's session database (issue 13 item 6) over record's
// SessionRecorder: one file per session; a station restarted on the same
// file resumes the session (passes left open by a crash are marked
// incomplete) and appends. Each pass's test point and pilot are added when
// the file does not hold them yet.
#include <memory>
#include <string>

#include "record/session_recorder.h"
#include "station/display_frame.h"

namespace reckon::station {

struct RecordingPlan {
  std::string db;                    // the session database file
  record::Session session;           // written when the file holds none
  record::Pilot pilot;
  record::TestPoint test_point;
};

class StationRecording {
 public:
  // InputError("db", path, ...) when the file cannot be written.
  explicit StationRecording(RecordingPlan plan);
  // A session's recording (session_conduct.h): the recorder is set up by the
  // conduct, and each pass names its test point and pilot.
  explicit StationRecording(std::unique_ptr<record::SessionRecorder> recorder);
  record::PassId begin_pass(const std::string& test_point_label, int pilot_number);
  record::SessionRecorder& recorder() { return *recorder_; }
  const std::string& path() const { return recorder_->path(); }
  bool resumed() const { return resumed_; }
  int incomplete_marked() const { return incomplete_marked_; }
  record::PassId begin_pass();
  // The real-time side (one thread each): false when the ring was full.
  bool record_frame(const DisplayFrame& f, double render_us, bool missed);
  bool record_telemetry(double arrival_t_s, double sender_time_s, double alpha_rad, double q_rad_s, double theta_rad);
  void end_pass(const record::PassMetrics& m);
  // Ends the open pass as voided (a pass that diverged has no finite
  // metrics: it is thrown out, to be re-flown).
  void void_pass(const std::string& reason);
  // end_pass, or void_pass when the metrics are not finite.
  void finish_pass(const record::PassMetrics& m);
  // After a pass has ended (issue 14 item 3): its ratings stored with it
  // (record::SessionRecorder::add_rating: one per complete pass), or the
  // conductor's void of a pass already ended, with his reason.
  void add_rating(record::PassId pass, int cooper_harper, int pio, const std::string& comment);
  void void_pass(record::PassId pass, const std::string& reason);
  void note(const std::string& kind, const std::string& text);
  record::RecorderStatus status() const { return recorder_->status(); }
  record::PassId pass() const { return pass_; }
  const RecordingPlan& plan() const { return plan_; }

 private:
  RecordingPlan plan_;
  std::unique_ptr<record::SessionRecorder> recorder_;
  record::PassId pass_ = 0;
  bool resumed_ = false;
  int incomplete_marked_ = 0;
};

}  // namespace reckon::station
