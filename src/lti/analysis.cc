#include "lti/analysis.h"
