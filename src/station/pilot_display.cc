#include "station/pilot_display.h"

#include "link/clock.h"

namespace reckon::station {

HudState hud_state_for(const DisplayFrame& f) {
  HudState h;
  h.theta_D_rad = f.theta_D_rad;
  h.theta_T_rad = f.theta_T_rad;
  h.theta_pred_display_rad = f.theta_shown_rad;
  h.show_predicted_bar = f.show_predicted_bar && !f.link_lost;
  const TrackingScore score = score_tracking_error(f.theta_T_rad - f.theta_D_rad, h.bands);
  h.inside_desired = score == TrackingScore::desired;
  h.inside_adequate = score != TrackingScore::outside;
  h.link_lost = f.link_lost;
  if (f.t_s < 1.0) h.message = "trim shot";
  return h;
}

PilotDisplay::PilotDisplay(const PilotDisplayOptions& o, StationRecording* recording) : o_(o), recording_(recording) {
  renderer_ = std::make_unique<HudRenderer>(o_.window);
  if (!o_.video.empty()) {
    video_ = std::make_unique<VideoSource>(o_.video);
  }
  render_us_.reserve(1 << 16);
  stick_ms_.reserve(1 << 16);
}

std::int64_t PilotDisplay::missed(int pass) const {
  const auto it = missed_.find(pass);
  return it == missed_.end() ? 0 : it->second;
}

std::string PilotDisplay::video_status() const { return video_ ? video_->status() : std::string(); }

double PilotDisplay::draw(const DisplayFrame& f) {
  const RgbImage* picture = nullptr;
  if (video_) {
    // The newest camera frame enters the buffer with this frame's data; the
    // one N frames old comes out (Appendix C.4.1: picture and data delayed
    // together).
    if (video_->try_pull(incoming_, link::monotonic_s())) {
      if (!video_delay_ || incoming_.image.width != video_w_ || incoming_.image.height != video_h_) {
        video_w_ = incoming_.image.width;  // a new stream size starts a new buffer
        video_h_ = incoming_.image.height;
        video_delay_ = std::make_unique<FrameDelayBuffer<double>>(o_.delay_frames, video_w_, video_h_);
      }
      have_video_ = true;
    }
    if (have_video_) {
      const auto* out = video_delay_->push(incoming_, f.theta_D_rad);
      if (out) picture = &out->video.image;
    }
  }
  const double t0 = link::monotonic_s();
  renderer_->draw(hud_state_for(f), picture);
  return link::monotonic_s() - t0;
}

void PilotDisplay::run(FramePipe& pipe, std::atomic<bool>& stop) {
  struct Gone {
    FramePipe& p;
    ~Gone() { p.consumer_gone(); }
  } gone{pipe};
  DisplayFrame f;
  for (;;) {
    if (!renderer_->poll_events()) stop = true;  // the pilot closed the window: end the run
    if (!pipe.take(f, 0.01)) {
      if (pipe.closed()) break;
      continue;
    }
    const double render_s = draw(f);
    const double shown = link::monotonic_s();
    bool missed = f.due_wall_s > 0 && shown > f.due_wall_s + o_.frame_s;
    if (f.pass == last_pass_ && f.index > last_index_ + 1) missed_[f.pass] += f.index - last_index_ - 1;  // skipped frames
    if (missed) ++missed_[f.pass];
    last_pass_ = f.pass;
    last_index_ = f.index;
    render_us_.add(render_s * 1e6);
    if (f.stick_wall_s > 0) stick_ms_.add((shown - f.stick_wall_s) * 1e3);
    if (recording_) (void)recording_->record_frame(f, render_s * 1e6, missed);
    pipe.done();
  }
}

}  // namespace reckon::station
