#include "airframe/flying_qualities.h"

namespace reckon::airframe {

std::string to_string(Category c) {
  switch (c) {
    case Category::A: return "A";
    case Category::B: return "B";
    case Category::C: return "C";
  }
  return "?";
}

std::string to_string(NealSmithVariant v) { return v == NealSmithVariant::original ? "original" : "milstd"; }

}  // namespace reckon::airframe
