#include "lti/discretise.h"
