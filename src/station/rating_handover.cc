#include "station/rating_handover.h"

#include <chrono>

#include "common/error.h"

namespace reckon::station {

std::optional<RatingOutcome> RatingHandover::ask(const conduct::FlownPass& pass, const std::function<bool()>& give_up,
                                                 double poll_s) {
  RECKON_DEMAND(poll_s > 0, "the hand-over polls its stop condition at a positive interval");
  std::unique_lock lock(m_);
  RECKON_DEMAND(waiting_id_ == 0, "one rating is asked at a time");
  if (cancelled_) return std::nullopt;
  const std::uint64_t id = ++next_id_;
  posted_ = RatingRequest{id, pass};
  waiting_id_ = id;
  answer_.reset();
  const auto poll = std::chrono::duration<double>(poll_s);
  while (!answer_ && !cancelled_) {
    if (give_up && give_up()) break;
    cv_.wait_for(lock, poll);
  }
  std::optional<RatingOutcome> out = std::move(answer_);
  answer_.reset();
  posted_.reset();
  waiting_id_ = 0;
  return out;
}

std::optional<RatingRequest> RatingHandover::take() {
  std::lock_guard lock(m_);
  std::optional<RatingRequest> r = std::move(posted_);
  posted_.reset();
  return r;
}

bool RatingHandover::answer(std::uint64_t id, RatingOutcome outcome) {
  {
    std::lock_guard lock(m_);
    if (id == 0 || id != waiting_id_ || answer_) return false;
    answer_ = std::move(outcome);
  }
  cv_.notify_all();
  return true;
}

void RatingHandover::cancel() {
  {
    std::lock_guard lock(m_);
    cancelled_ = true;
  }
  cv_.notify_all();
}

bool RatingHandover::waiting() const {
  std::lock_guard lock(m_);
  return waiting_id_ != 0;
}

}  // namespace reckon::station
