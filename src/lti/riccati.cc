#include "lti/riccati.h"
