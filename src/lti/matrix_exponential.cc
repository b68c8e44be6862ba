#include "lti/matrix_exponential.h"
