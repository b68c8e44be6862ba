#include "lti/transfer_function.h"
