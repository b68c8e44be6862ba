#include "lti/state_space.h"

#include <gtest/gtest.h>
