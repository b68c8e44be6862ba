#include "station/dialog_rater.h"

#include "common/error.h"
#include "station/rating_scales.h"

namespace reckon::station {

conduct::PassVerdict DialogRater::rate(const conduct::FlownPass& pass) {
  using Kind = conduct::PassVerdict::Kind;
  std::optional<RatingOutcome> o =
      handover_.ask(pass, [this] { return stop_.load() || (interrupted_ && interrupted_->load()); });
  if (!o) {
    conduct::PassVerdict end;
    end.kind = Kind::end_session;
    return end;
  }
  if (o->verdict.kind == Kind::rated) {
    RECKON_DEMAND(o->rating.has_value(), "a rated verdict carries the answers it came from");
    RECKON_DEMAND(o->rating->cooper_harper == o->verdict.cooper_harper && o->rating->pio_rating == o->verdict.pio,
                  "the verdict's ratings are the dialog's");
    // The dialog guarantees it; a rating that contradicts its own branch is never returned.
    check_cooper_harper(o->rating->ch, o->verdict.cooper_harper);
    check_pio(o->rating->pio, o->verdict.pio);
  }
  if (o->verdict.kind == Kind::void_and_refly && o->verdict.void_reason.empty())
    o->verdict.void_reason = "voided by the conductor";
  return std::move(o->verdict);
}

}  // namespace reckon::station
