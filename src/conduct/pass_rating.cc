#include "conduct/pass_rating.h"
