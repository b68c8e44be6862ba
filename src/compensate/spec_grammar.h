#pragma once
// The text form of a compensator spec (--compensator SPEC, an experiment's
// compensator.spec): text -> CompensatorSpec (compensator_spec.h) and back.
//
// Grammar
//   SPEC    := STAGE ( '+' 'washout:tau=' SECONDS )?  |  BLOCK
//   STAGE   := KIND ( ':' KEY '=' VALUE ( ',' KEY '=' VALUE )* )?
//   KIND    := none | leadlag | velocity | predictor | observer | kalman | washout
//   BLOCK   := 'tf:num=' B0,B1,.. ';den=' A0,A1,..  |  'ss:' FILE
// Keys (all optional; `delay` defaults to auto = the loop's additional delay):
//   leadlag:   method=crane|franklin-powell (fp), wc=RAD_S (3.5), delay=S|auto,
//              pole_limit=RAD_S (70), kd=GAIN (unit gain at wc)
//   velocity:  delay=S|auto, rate=HZ (30), tuning=HZ (2.5)
//   predictor: delay=S|auto, model=FILE (predictor's own model, e.g. a
//              perturbed one; aircraft TOML or state-space JSON), predict=theta|q,
//              deadband=on|off (off), limits=on|off (off), washout=TAU_S
//   observer:  as predictor, plus measure=STATE (theta; alpha, q or theta),
//              speed=X (4): Luenberger poles at speed x model poles
//   kalman:    measure=alpha-q|alpha-q-theta|theta|alpha-q-theta-kalman (theta),
//              delay, model, deadband, limits, washout as predictor;
//              q=X (0.01, both entries of eq. 5.10), r=A/B/C (1/30, 1/20, 1/30 deg^2)
//   washout:   tau=S (1). Alone: the display washout without a predictor,
//              which leaves the pilot's view unchanged (theta_pred = theta_D).
//   tf:        a delay-free transfer function in series in front of the plant,
//              coefficients in descending powers of s (series_block.h).
//   ss:        a delay-free state-space JSON block in series; FILE is the rest
//              of the text (relative: against SpecContext::base_dir).
// `+washout:tau=S` and `washout=S` are the same thing; a washout follows a
// predictor (predictor, observer, kalman) only. tf: and ss: take the rest of
// the text and no washout.
// Examples: predictor:delay=0.2   predictor:delay=0.2,model=perturbed.toml
//   leadlag:method=crane,wc=3.5,delay=0.2   kalman:measure=theta,delay=0.2
//   washout:tau=1   predictor+washout:tau=1   tf:num=0.5,1;den=0.1,1
//
// Errors: InputError in the scheme of compensator_spec.h ("compensator" for
// the text's shape, "compensator.KEY" for a key's value).
#include <string>

#include "compensate/compensator_spec.h"

namespace reckon::compensate {

// Text -> a validated spec. Reads no file (model=FILE, ss:FILE are loaded by
// the factory).
CompensatorSpec parse_spec(const std::string& text);

// The canonical text, every default filled in (numbers to 10 significant
// digits); to_text(parse_spec(to_text(s))) == to_text(s).
std::string to_text(const CompensatorSpec& spec);

}  // namespace reckon::compensate
