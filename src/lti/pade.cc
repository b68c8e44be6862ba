#include "lti/pade.h"
