#include "parse_test_util.h"
