#include "station/pilot_display.h"

#include <SDL.h>

#include <cmath>

#include "common/error.h"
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
  if (o_.conductor_panel) panel_ = std::make_unique<ConductorPanel>(o_.panel);
  view_.configuration = o_.configuration;
  view_.stick.source = o_.stick_source;
  view_.stick.device_name = o_.stick_device;
  view_.stick.status = o_.stick_status;
  estimator_all_.reserve(1 << 16);
  if (!o_.video.empty()) {
    video_ = std::make_unique<VideoSource>(o_.video);
  }
  render_us_.reserve(1 << 16);
  stick_ms_.reserve(1 << 16);
}

void PilotDisplay::panel_screenshot(const std::string& path) const {
  if (!panel_) throw InputError("--panel-screenshot", path, "there is no conductor's panel (--headless or --no-conductor)");
  panel_->screenshot(path);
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

// The conductor's view of a frame: configuration, pass, link, timing,
// stick, recorder, the live score (RMS of theta_T - theta_D so far, as the
// pilot sees it, and the time inside the bands), warnings.
void PilotDisplay::show_conductor(const DisplayFrame& f, double render_us, std::int64_t missed) {
  if (!panel_) return;
  {
    std::lock_guard g(configuration_mutex_);
    if (pending_configuration_) {
      view_.configuration = *pending_configuration_;
      pending_configuration_.reset();
    }
  }
  if (f.pass != score_pass_) {  // the live score is the pass's own
    score_pass_ = f.pass;
    err2_sum_ = 0;
    scored_ = desired_ = adequate_ = 0;
  }
  ++frames_;
  missed_all_ += missed;
  estimator_all_.add(f.estimator_us);
  const double e = f.theta_T_rad - f.theta_D_rad;
  err2_sum_ += e * e;
  ++scored_;
  const TrackingScore sc = score_tracking_error(e, TaskBands{});
  if (sc == TrackingScore::desired) ++desired_;
  if (sc != TrackingScore::outside) ++adequate_;
  ConductorView& v = view_;
  v.pass.pass_number = f.pass;
  v.pass.t_s = f.t_s;
  v.pass.duration_s = f.pass_duration_s;
  v.pass.phase = PassPhase::running;
  if (f.remote) {
    v.link.state = f.link_lost ? (f.telemetry_received > 0 ? link::LinkState::lost : link::LinkState::waiting)
                               : link::LinkState::alive;
    v.link.latency_s = f.latency_s;
    if (std::isfinite(f.clock_offset_s)) v.link.clock_offset_s = f.clock_offset_s;
    if (std::isfinite(f.round_trip_s)) v.link.round_trip_s = f.round_trip_s;
    v.link.packets_received = static_cast<std::uint64_t>(f.telemetry_received);
    v.link.garbage_dropped = static_cast<std::uint64_t>(f.garbage_dropped);
    v.link.losses = f.link_losses;
  }
  v.link.horizon_s = f.horizon_s;
  v.timing.frames = frames_;
  v.timing.missed_frames = missed_all_;
  v.timing.estimator_predictor.last_us = f.estimator_us;
  v.timing.render.last_us = render_us;
  v.stick.x_s = f.stick;
  v.score.rmste_deg = std::sqrt(err2_sum_ / static_cast<double>(scored_)) * 180.0 / M_PI;
  v.score.desired_percent = 100.0 * static_cast<double>(desired_) / static_cast<double>(scored_);
  v.score.adequate_percent = 100.0 * static_cast<double>(adequate_) / static_cast<double>(scored_);
  // The panel is drawn at its refresh rate, in the slack before the pilot's
  // next frame is due: a panel frame costs about as much as a HUD frame in
  // software GL, and the pilot's deadline comes first. Starved for a second,
  // it is drawn anyway. Summaries (sorted copies), the recorder's status and
  // the warnings are made only when it draws.
  const double now = link::monotonic_s();
  const bool due = panel_->frames_drawn() == 0 || now - last_panel_s_ >= 1.0 / o_.panel.refresh_hz;
  const bool slack = f.due_wall_s <= 0 || f.due_wall_s + o_.frame_s - now > 1.2 * panel_draw_s_;
  if (due && (slack || now - last_panel_s_ > 1.0)) {
    // The recorder's status takes the database lock, which a commit holds
    // through its fsync: asked only when the panel draws, not per frame.
    if (recording_) {
      const record::RecorderStatus st = recording_->status();
      v.recorder.path = recording_->path();
      v.recorder.committed_samples = st.committed_samples;
      v.recorder.queued_samples = static_cast<std::int64_t>(st.queued_samples);
      v.recorder.dropped_samples = st.dropped_samples;
      v.recorder.writing = st.writing;
      v.recorder.last_error = st.last_error;
    }
    v.warnings.clear();
    if (!o_.stick_status.empty() && o_.stick_source != "game controller" && o_.stick_source != "joystick")
      v.warnings.push_back("stick: " + o_.stick_status);
    if (f.remote && f.telemetry_received == 0 && f.t_s > 2.0) v.warnings.push_back("no telemetry from the vehicle yet");
    if (recording_ && !v.recorder.writing) v.warnings.push_back("database not writing: " + v.recorder.last_error);
    if (video_ && !video_->status().empty()) v.warnings.push_back("video: " + video_->status());
    const TimingSummary es = estimator_all_.summary(), rs = render_us_.summary();
    v.timing.estimator_predictor.median_us = es.median;
    v.timing.estimator_predictor.max_us = es.max;
    v.timing.render.median_us = rs.median;
    v.timing.render.max_us = rs.max;
    last_panel_s_ = now;
    panel_->draw(v);
    panel_draw_s_ = link::monotonic_s() - now;
  }
}

void PilotDisplay::end_rating() {
  conversation_.reset();
  view_.rating.reset();
  if (text_input_ != text_input_before_) text_input_before_ ? SDL_StartTextInput() : SDL_StopTextInput();
  text_input_ = text_input_before_;
}

// Between passes: the loop thread waits in DialogRater::rate() for this.
void PilotDisplay::serve_rating(EventPump& pump) {
  bool changed = false;
  if (!conversation_) {
    std::optional<RatingRequest> request = rating_->take();
    if (!request) return;
    conversation_.emplace(request->pass);
    request_id_ = request->id;
    pump.capture_typing(true);
    text_input_before_ = text_input_ = SDL_IsTextInputActive() == SDL_TRUE;
    changed = true;
  } else {
    conversation_->set_panel_shown(panel_ && panel_->visible());
    for (const TypedInput& t : pump.typed()) {
      const Seat seat = t.from_panel ? Seat::conductor_panel : Seat::pilot_window;
      changed = (t.is_text ? conversation_->text(t.text, seat) : conversation_->key(t.keycode, t.keymod, seat)) || changed;
    }
  }
  // Text input (SDL_TEXTINPUT) only while a comment or a reason is typed.
  if (conversation_->wants_text() != text_input_) {
    text_input_ = !text_input_;
    text_input_ ? SDL_StartTextInput() : SDL_StopTextInput();
  }
  // Redrawn when something changed, and a few times a second (an exposed
  // window is repainted from the last frame only when drawn).
  const double now = link::monotonic_s();
  if (changed || now - last_card_s_ > 0.25) {
    renderer_->draw_card(conversation_->pilot_card());
    if (panel_) {
      view_.rating = conversation_->conductor_rating();
      view_.pass.phase = PassPhase::finished;
      panel_->draw(view_);
    }
    last_card_s_ = now;
  }
  if (conversation_->phase() == RatingConversation::Phase::finished) {
    rating_->answer(request_id_, *conversation_->outcome());
    pump.capture_typing(false);
    end_rating();
  }
}

void PilotDisplay::run(FramePipe& pipe, StationControls& controls) {
  struct Gone {
    FramePipe& p;
    RatingHandover* rating;
    ~Gone() {
      if (rating) rating->cancel();
      p.consumer_gone();
    }
  } gone{pipe, rating_};
  EventPump pump(*renderer_, panel_.get());
  DisplayFrame f;
  for (;;) {
    for (const ConductorCommand c : pump.pump()) {
      if (c == ConductorCommand::abort) controls.abort_pass = true;  // Esc: this pass ends, the run goes on
      if (c == ConductorCommand::end_run) controls.stop = true;      // the pilot's window was closed
      if (c == ConductorCommand::start_pause) controls.paused = !controls.paused;
      if (c == ConductorCommand::trim_shot) controls.trim_request = true;
    }
    if (rating_) {
      if (controls.stop) rating_->cancel();  // the window was closed: a rating asked now or later ends the session
      else serve_rating(pump);
    }
    if (!pipe.take(f, 0.01)) {
      if (pipe.closed()) break;
      if (panel_ && controls.paused) {  // no frames while held: the panel says so
        view_.pass.phase = PassPhase::paused;
        panel_->draw_if_due(view_, link::monotonic_s());
      }
      continue;
    }
    const double render_s = draw(f);
    const double shown = link::monotonic_s();
    bool missed = f.due_wall_s > 0 && shown > f.due_wall_s + o_.frame_s;
    const std::int64_t skipped = f.pass == last_pass_ && f.index > last_index_ + 1 ? f.index - last_index_ - 1 : 0;
    missed_[f.pass] += skipped + (missed ? 1 : 0);
    last_pass_ = f.pass;
    last_index_ = f.index;
    render_us_.add(render_s * 1e6);
    if (f.stick_wall_s > 0) stick_ms_.add((shown - f.stick_wall_s) * 1e3);
    if (recording_) (void)recording_->record_frame(f, render_s * 1e6, missed);
    show_conductor(f, render_s * 1e6, skipped + (missed ? 1 : 0));
    pipe.done();
  }
  if (conversation_) end_rating();  // the run ended during a rating (stopped, interrupted)
}

}  // namespace reckon::station
