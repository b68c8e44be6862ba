#pragma once
// Minimal realisation: remove the uncontrollable and unobservable states of
// a state-space model (SLICOT TB01PD, the routine behind Octave's minreal).
// A compensated loop assembled from parallel paths (a predictor's delayed and
// undelayed terms, a Kalman filter beside the plant) carries duplicated or
// hidden modes; control and estimation problems posed on such a model
// (Riccati equations) need them removed.
#include "lti/state_space.h"

namespace reckon::lti {

// The same transfer function (D and the delay unchanged) with only the
// controllable and observable part of the states, found by orthogonal
// staircase reductions with rank tolerance `tol` (0: SLICOT's default,
// n^2 eps times the norm of [A B; C 0]). Without equilibration (scaling) of
// the matrices first when scale = false. The states are no longer the
// original ones, so they are renamed x1..; inputs and outputs keep their
// names.
StateSpace minimal_realisation(const StateSpace& sys, double tol = 0.0, bool scale = true);

}  // namespace reckon::lti
