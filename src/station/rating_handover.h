#pragma once
// The hand-over of a pass's rating between the station's two threads (issue
// 14 item 3): the loop thread, between passes, posts the pass and waits; the
// display thread takes the request, runs the rating dialog in the windows
// and answers. A mutex and a condition variable; the loop's wait gives up
// when its stop condition holds (checked every poll_s, so a flag set by
// another thread without the mutex is seen) or when the display cancels
// (its window is gone): no hang either way.
#include <condition_variable>
#include <cstdint>
#include <functional>
#include <mutex>
#include <optional>

#include "conduct/pass_rating.h"
#include "station/rating_dialog.h"

namespace reckon::station {

// What the display thread hands back: the verdict, and for a rated pass the
// answers the dialog walked (so the loop can check the rating against its
// own branch before it is returned).
struct RatingOutcome {
  conduct::PassVerdict verdict;
  std::optional<RatingResult> rating;  // with verdict.kind == rated
};

struct RatingRequest {
  std::uint64_t id = 0;  // answer() must name it: a late answer to a request given up is ignored
  conduct::FlownPass pass;
};

class RatingHandover {
 public:
  // Loop thread. Posts `pass` and waits for the answer; nullopt when
  // give_up() turns true or cancel() has been called (now or before).
  std::optional<RatingOutcome> ask(const conduct::FlownPass& pass, const std::function<bool()>& give_up,
                                   double poll_s = 0.05);

  // Display thread. The request posted and not yet taken (each once).
  std::optional<RatingRequest> take();
  // The answer to request `id`; false (and ignored) when that request is no
  // longer waited for.
  bool answer(std::uint64_t id, RatingOutcome outcome);
  // The display is closing: every wait, now or later, returns nullopt.
  void cancel();

  bool waiting() const;  // a request is posted (taken or not) and not answered

 private:
  mutable std::mutex m_;
  std::condition_variable cv_;
  std::uint64_t next_id_ = 0;
  std::optional<RatingRequest> posted_;  // not yet taken
  std::uint64_t waiting_id_ = 0;         // 0: nobody waits
  std::optional<RatingOutcome> answer_;
  bool cancelled_ = false;
};

}  // namespace reckon::station
