#include "lti/connect.h"
