#include "fw_check.h"

int fw_check_failures = 0;
