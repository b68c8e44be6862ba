#include "lti/time_response.h"
