#include "lti/frequency_response.h"
