// Intentionally empty: slicot.h only declares the Fortran symbols.
#include "lti/slicot.h"
