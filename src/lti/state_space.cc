#include "lti/state_space.h"
