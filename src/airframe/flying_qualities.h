#pragma once
// The flying-qualities vocabulary the criteria (hq) and the experiments that
// ask for them (sim's PilotRequest) share, so that neither holds it as text:
// the MIL-STD-1797A flight-phase category (thesis 2.4.1, Table 2.1) and the
// variant of the Neal-Smith criterion (thesis 2.4.2). Their text forms are
// parsed at the edges (hq/category.h, hq/neal_smith.h, sim's experiment
// reader).
#include <string>

namespace reckon::airframe {

enum class Category { A, B, C };
std::string to_string(Category c);  // "A", "B", "C"

enum class NealSmithVariant {
  original,  // Neal & Smith 1970: pilot delay 0.3 s
  milstd,    // MIL-STD-1797A: 0.25 s, and (5s+1)/s when the plant has no free s
};
std::string to_string(NealSmithVariant v);  // "original", "milstd"

}  // namespace reckon::airframe
