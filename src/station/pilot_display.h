#pragma once
// The pilot's window on the main thread (issue 13 items 3, 4, 8): takes the
// loop's newest frame, draws it as the HUD (with the delayed out-front video
// when there is one), records it with its render time, and keeps the frame
// timing: render time, missed deadlines (a frame on screen after the next
// one was due, or skipped), and the stick-to-display latency (the stick
// sample's time stamp to the end of the frame's draw, after glFinish and
// the swap).
#include <atomic>
#include <map>
#include <memory>
#include <mutex>
#include <optional>

#include "station/display_frame.h"
#include "station/frame_pipe.h"
#include "station/frame_timing.h"
#include "station/conductor_panel.h"
#include "station/event_pump.h"
#include "station/rating_conversation.h"
#include "station/rating_handover.h"
#include "station/hud_renderer.h"
#include "station/station_recording.h"
#include "station/video_source.h"
#include "station/frame_delay_buffer.h"

namespace reckon::station {

struct PilotDisplayOptions {
  HudWindowOptions window;
  bool conductor_panel = true;           // the conductor's window beside the pilot's
  ConductorPanelOptions panel;
  ConductorConfiguration configuration;  // what the panel shows of the setup
  std::string stick_source, stick_device, stick_status;  // as the run started
  std::string video;      // empty: the synthetic scene
  int delay_frames = 0;   // the added delay in frames: the video goes through the same buffer
  double frame_s = 1.0 / 30;
};

// The HUD for a frame (score_tracking_error on theta_T - theta_D).
HudState hud_state_for(const DisplayFrame& f);

class PilotDisplay {
 public:
  // DisplayUnavailable without a display; VideoUnavailable for a bad --video.
  PilotDisplay(const PilotDisplayOptions& o, StationRecording* recording);
  // Until the pipe is closed and drained, or the window is closed (which
  // sets `stop` for the loop). The conductor's Esc sets `abort_pass` (the
  // pass ends, the run goes on), Space toggles `paused`, T asks for a trim
  // shot; closing the pilot's window ends the run.
  void run(FramePipe& pipe, StationControls& controls);
  // The rating dialog between passes (issue 14 item 3): run() takes the
  // requests a DialogRater posts to `h`, shows the RatingConversation (the
  // pilot's card in the pilot's window in place of the HUD, the result on
  // the conductor's panel), routes the keys and typed text to it (SDL text
  // input on while a comment or reason is typed) and answers. When run()
  // ends the hand-over is cancelled, so no rater waits on a display gone.
  void rate_with(RatingHandover* h) { rating_ = h; }
  // A session's next point (any thread): the panel shows it from its next draw.
  void set_configuration(const ConductorConfiguration& c) {
    std::lock_guard g(configuration_mutex_);
    pending_configuration_ = c;
  }
  // Draws one frame (also used headless for --screenshot).
  double draw(const DisplayFrame& f);
  void screenshot(const std::string& path) const { renderer_->screenshot(path); }
  // The conductor's panel's last frame; InputError without a panel.
  void panel_screenshot(const std::string& path) const;
  std::string gl_renderer() const { return renderer_->gl_renderer(); }
  const TimingSeries& render_us() const { return render_us_; }
  const TimingSeries& stick_to_display_ms() const { return stick_ms_; }
  std::int64_t missed(int pass) const;
  std::string video_status() const;

 private:
  PilotDisplayOptions o_;
  StationRecording* recording_;
  // `missed`: frames missed up to this one (skipped ones and this one if late).
  void show_conductor(const DisplayFrame& f, double render_us, std::int64_t missed);
  void serve_rating(EventPump& pump);
  void end_rating();

  std::mutex configuration_mutex_;
  std::optional<ConductorConfiguration> pending_configuration_;
  std::unique_ptr<HudRenderer> renderer_;
  std::unique_ptr<ConductorPanel> panel_;
  ConductorView view_;
  TimingSeries estimator_all_;
  double err2_sum_ = 0;
  double last_panel_s_ = 0, panel_draw_s_ = 0;
  int score_pass_ = 0;
  std::int64_t scored_ = 0, desired_ = 0, adequate_ = 0, frames_ = 0, missed_all_ = 0;
  std::unique_ptr<VideoSource> video_;
  std::unique_ptr<FrameDelayBuffer<double>> video_delay_;
  VideoFrame incoming_;
  bool have_video_ = false;
  int video_w_ = 0, video_h_ = 0;
  TimingSeries render_us_, stick_ms_;
  std::map<int, std::int64_t> missed_;
  int last_pass_ = 0;
  std::int64_t last_index_ = -1;
  RatingHandover* rating_ = nullptr;
  std::optional<RatingConversation> conversation_;
  std::uint64_t request_id_ = 0;
  double last_card_s_ = 0;
  bool text_input_ = false, text_input_before_ = false;
};

}  // namespace reckon::station
