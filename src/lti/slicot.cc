#include "lti/slicot.h"
