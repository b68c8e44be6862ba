#pragma once
// Flags on a LOES fit: the mismatch limit (mismatch.h) and the
// MIL-STD-1797A equivalent-delay and short-period damping levels as
// SIDPAC's milstd.m applies them (reference/criteria.md 1.4):
//   tau_e:   Level 1 <= 0.10 s, Level 2 <= 0.20 s, Level 3 <= 0.25 s
//   zeta_sp: Level 1 0.35-1.30, Level 2 0.25-2.00, Level 3 >= 0.15
// Level 4 stands for "worse than Level 3".
#include "identify/loes.h"

namespace reckon::identify {

int equivalent_delay_level(double tau_e_s);
int short_period_damping_level(double zeta_sp);
// True when the LOES does not describe the system well enough to read its
// parameters as flying qualities (mismatch above kMismatchLimit).
inline bool mismatch_exceeds_limit(const LoesFit& fit) { return fit.mismatch > kMismatchLimit; }

}  // namespace reckon::identify
