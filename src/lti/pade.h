#pragma once
// Pade approximant of e^{-s tau} of any order (thesis eq. 2.10-2.11).
#include "lti/transfer_function.h"

namespace reckon::lti {
// Diagonal (order, order) approximant. tau = 0 gives 1. Throws InputError for
// negative tau or order < 1.
TransferFunction pade(double delay_s, int order);
}  // namespace reckon::lti
