#pragma once
// Diagonal scaling of a state-space model (SLICOT TB01ID, the balancing
// behind Octave's prescale): A := D^{-1} A D, B := D^{-1} B, C := C D with D
// chosen to equalise the row and column norms of [A B; C 0]. The transfer
// function is unchanged; eigenvector matrices of the scaled A are typically
// far better conditioned, which is what an eigen-decomposition of the model
// (a partial-fraction frequency response) needs.
#include "lti/state_space.h"

namespace reckon::lti {

// Scales A (n x n), B (n x m) and C (p x n) in place; returns D's diagonal
// (powers of ten, TB01ID's scaling factor).
Vector balance_system(Matrix& A, Matrix& B, Matrix& C);

}  // namespace reckon::lti
